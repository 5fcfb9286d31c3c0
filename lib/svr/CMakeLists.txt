# auvnet::svr — textured single-view reconstruction (paper Sec. 4.4, supplementary Sec. 1.4): the
# networks of Fig. 5, their training against a trained run's codes, chart images and shapes, and
# auv-svr predict's image -> textured mesh. Above texture, beside eval and synth.
find_package(OpenCV REQUIRED COMPONENTS core imgproc imgcodecs)
add_library(auvnet_svr SHARED
  src/input_image.cpp
  src/networks.cpp
  src/predicted_shape.cpp
  src/reconstruct.cpp
  src/svr_eval.cpp
  src/svr_model.cpp
  src/training_set.cpp
)
add_library(auvnet::svr ALIAS auvnet_svr)
set_target_properties(auvnet_svr PROPERTIES EXPORT_NAME svr
  VERSION ${PROJECT_VERSION} SOVERSION ${PROJECT_VERSION_MAJOR}.${PROJECT_VERSION_MINOR})
target_include_directories(auvnet_svr PUBLIC
  $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>
  $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
target_compile_options(auvnet_svr PRIVATE -Wall -Wextra)
target_link_libraries(auvnet_svr PUBLIC torch auvnet::texture auvnet::geometry opencv_core
  PRIVATE auvnet::common auvnet::learn auvnet::eval auvnet::synth opencv_imgproc opencv_imgcodecs)
install(TARGETS auvnet_svr EXPORT auvnet_svrTargets
  LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR} ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR})
install(DIRECTORY include/ DESTINATION ${CMAKE_INSTALL_INCLUDEDIR})
