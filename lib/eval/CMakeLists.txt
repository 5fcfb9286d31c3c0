# auvnet::eval — measuring a trained run: one-shot part segmentation against baselines, and the
# UV quality (distortion, overlap, utilisation) of its aligned meshes. Above the texture layer.
find_package(OpenCV REQUIRED COMPONENTS core imgproc imgcodecs quality)
find_package(nlohmann_json CONFIG REQUIRED)
find_package(nanoflann CONFIG REQUIRED)
add_library(auvnet_eval SHARED
  src/diagnosis.cpp
  src/eval_run.cpp
  src/iou.cpp
  src/label_images.cpp
  src/nearest.cpp
  src/one_shot.cpp
  src/part_labels.cpp
  src/point_transfer.cpp
  src/point_views.cpp
  src/shape_eval.cpp
  src/uv_distortion.cpp
  src/uv_overlap.cpp
  src/view_metrics.cpp
)
add_library(auvnet::eval ALIAS auvnet_eval)
set_target_properties(auvnet_eval PROPERTIES EXPORT_NAME eval
  VERSION ${PROJECT_VERSION} SOVERSION ${PROJECT_VERSION_MAJOR}.${PROJECT_VERSION_MINOR})
target_include_directories(auvnet_eval PUBLIC
  $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>
  $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
target_compile_options(auvnet_eval PRIVATE -Wall -Wextra)
target_link_libraries(auvnet_eval PUBLIC auvnet::texture auvnet::geometry opencv_core
  PRIVATE auvnet::common nlohmann_json::nlohmann_json nanoflann::nanoflann opencv_imgproc opencv_imgcodecs opencv_quality)
install(TARGETS auvnet_eval EXPORT auvnet_evalTargets
  LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR} ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR})
install(DIRECTORY include/ DESTINATION ${CMAKE_INSTALL_INCLUDEDIR})
