# auvnet::texture — aligned textures from a run: charts and seams, texture images, atlas, OBJ/GLB
# files, transfer between shapes, preview renders. Above the learner (it runs the trained model).
find_package(OpenCV REQUIRED COMPONENTS core imgproc imgcodecs)
find_package(nlohmann_json CONFIG REQUIRED)
add_library(auvnet_texture SHARED
  src/aligned_shape.cpp
  src/atlas_grid.cpp
  src/chart_frames.cpp
  src/chart_frames_file.cpp
  src/chart_texture.cpp
  src/export_files.cpp
  src/export_run.cpp
  src/fold_free.cpp
  src/new_shapes.cpp
  src/render.cpp
  src/round_trip.cpp
  src/seams.cpp
  src/surface_mapper.cpp
  src/transfer.cpp
)
add_library(auvnet::texture ALIAS auvnet_texture)
set_target_properties(auvnet_texture PROPERTIES EXPORT_NAME texture
  VERSION ${PROJECT_VERSION} SOVERSION ${PROJECT_VERSION_MAJOR}.${PROJECT_VERSION_MINOR})
target_include_directories(auvnet_texture PUBLIC
  $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>
  $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
target_compile_options(auvnet_texture PRIVATE -Wall -Wextra)
# Public: geometry's types in the headers. Private: the learner runs behind SurfaceMapper.
target_link_libraries(auvnet_texture PUBLIC auvnet::geometry opencv_core
  PRIVATE auvnet::learn_io auvnet::common nlohmann_json::nlohmann_json opencv_imgproc opencv_imgcodecs)
install(TARGETS auvnet_texture EXPORT auvnet_textureTargets
  LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR} ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR})
install(DIRECTORY include/ DESTINATION ${CMAKE_INSTALL_INCLUDEDIR})
