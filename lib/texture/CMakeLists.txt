# auvnet::texture — aligned textures from a run: charts and seams, texture images, atlas, OBJ/GLB
# files, transfer between shapes, preview renders, training views through known cameras. Above
# the learner (it runs the trained model).
find_package(OpenCV REQUIRED COMPONENTS core imgproc imgcodecs)
find_package(nlohmann_json CONFIG REQUIRED)
add_library(auvnet_texture SHARED
  src/aligned_shape.cpp
  src/atlas_grid.cpp
  src/camera.cpp
  src/chart_frames.cpp
  src/chart_frames_file.cpp
  src/chart_texture.cpp
  src/dataset_shapes.cpp
  src/export_files.cpp
  src/export_run.cpp
  src/fold_free.cpp
  src/new_shapes.cpp
  src/page_assets.cpp
  src/render.cpp
  src/results_page.cpp
  src/round_trip.cpp
  src/seams.cpp
  src/surface_mapper.cpp
  src/training_views.cpp
  src/transfer.cpp
)
add_library(auvnet::texture ALIAS auvnet_texture)
# The results page's viewer and script are assembled into the library (page_assets.cpp, .incbin):
# the file is rebuilt when they change, and kept out of the unity batches so only it is.
set(AUVNET_MODEL_VIEWER_JS ${PROJECT_SOURCE_DIR}/third_party/model-viewer/model-viewer-umd.min.js)
set(AUVNET_RESULTS_PAGE_JS ${CMAKE_CURRENT_SOURCE_DIR}/src/results_page.js)
set_source_files_properties(src/page_assets.cpp PROPERTIES SKIP_UNITY_BUILD_INCLUSION ON
  OBJECT_DEPENDS "${AUVNET_MODEL_VIEWER_JS};${AUVNET_RESULTS_PAGE_JS}"
  COMPILE_DEFINITIONS "AUVNET_MODEL_VIEWER_JS=\"${AUVNET_MODEL_VIEWER_JS}\";AUVNET_RESULTS_PAGE_JS=\"${AUVNET_RESULTS_PAGE_JS}\"")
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
