# auvnet::synth — generative models of aligned textures (paper Sec. 4.3): a linear morphable model
# and a StyleGAN2-style generator behind one interface, the offline metrics that judge their
# samples, and auv-synth's job (samples put on exported shapes). Above texture, beside eval.
find_package(OpenCV REQUIRED COMPONENTS core imgproc imgcodecs)
find_package(nlohmann_json CONFIG REQUIRED)
add_library(auvnet_synth SHARED
  src/diff_augment.cpp
  src/features.cpp
  src/generator_model.cpp
  src/generator_network.cpp
  src/kid.cpp
  src/morphable_model.cpp
  src/synth_job.cpp
  src/texture_model.cpp
  src/texture_set.cpp
)
add_library(auvnet::synth ALIAS auvnet_synth)
set_target_properties(auvnet_synth PROPERTIES EXPORT_NAME synth
  VERSION ${PROJECT_VERSION} SOVERSION ${PROJECT_VERSION_MAJOR}.${PROJECT_VERSION_MINOR})
target_include_directories(auvnet_synth PUBLIC
  $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>
  $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
target_compile_options(auvnet_synth PRIVATE -Wall -Wextra)
target_link_libraries(auvnet_synth PUBLIC torch auvnet::texture auvnet::geometry opencv_core
  PRIVATE auvnet::common auvnet::learn nlohmann_json::nlohmann_json opencv_imgproc opencv_imgcodecs)
install(TARGETS auvnet_synth EXPORT auvnet_synthTargets
  LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR} ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR})
install(DIRECTORY include/ DESTINATION ${CMAKE_INSTALL_INCLUDEDIR})
