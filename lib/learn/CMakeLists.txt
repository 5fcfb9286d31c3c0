# auvnet::learn — the LibTorch learner: the boxes of the paper's Fig. 4, losses, schedule, trainer.
# Needs only LibTorch (and auvnet::common), so it builds alone on a machine with a CUDA LibTorch:
# cmake -DAUVNET_LEARN_ONLY=ON -DTorch_DIR=... (see CONTRIBUTING.md).
add_library(auvnet_learn SHARED
  src/auv_net.cpp
  src/basis_generator.cpp
  src/batch.cpp
  src/chart_usage.cpp
  src/cpu_allocator.cpp
  src/data_parallel.cpp
  src/encoder.cpp
  src/frequency_encoding.cpp
  src/linear.cpp
  src/losses.cpp
  src/masker.cpp
  src/mlp.cpp
  src/model_options.cpp
  src/precision.cpp
  src/schedule.cpp
  src/trainer.cpp
  src/archive_file.cpp
  src/zip_checksums.cpp
  src/training_shape.cpp
  src/uv_mapper.cpp
  # The 2D texture alignment module of Sec. 3.1 (auv-align2d).
  src/align2d/align_net.cpp
  src/align2d/align_trainer.cpp
  src/align2d/alignment_error.cpp
  src/align2d/image_encoder.cpp
)
add_library(auvnet::learn ALIAS auvnet_learn)
set_target_properties(auvnet_learn PROPERTIES EXPORT_NAME learn
  VERSION ${PROJECT_VERSION} SOVERSION ${PROJECT_VERSION_MAJOR}.${PROJECT_VERSION_MINOR})
target_include_directories(auvnet_learn PUBLIC
  $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>
  $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
target_compile_options(auvnet_learn PRIVATE -Wall -Wextra)
target_link_libraries(auvnet_learn PUBLIC torch auvnet::common)
# oneDNN's matmul and sgemm for the fp32 CPU layers (src/linear.cpp): the library LibTorch loads.
find_path(ONEDNN_INCLUDE_DIR oneapi/dnnl/dnnl.h)
find_library(ONEDNN_LIBRARY dnnl)
if(ONEDNN_INCLUDE_DIR AND ONEDNN_LIBRARY)
  target_include_directories(auvnet_learn PRIVATE ${ONEDNN_INCLUDE_DIR})
  target_link_libraries(auvnet_learn PRIVATE ${ONEDNN_LIBRARY})
  target_compile_definitions(auvnet_learn PRIVATE AUVNET_HAVE_ONEDNN)
elseif(AUVNET_LEARN_ONLY)
  message(STATUS "oneDNN headers not found: fp32 CPU layers go through torch::linear")
else()
  message(FATAL_ERROR "oneDNN not found (Debian 12: apt-get install libdnnl-dev)")
endif()
install(TARGETS auvnet_learn EXPORT auvnet_learnTargets
  LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR} ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR})
install(DIRECTORY include/ DESTINATION ${CMAKE_INSTALL_INCLUDEDIR})

# auvnet::learn_io — the learner's files: presets, datasets (through the geometry layer), run
# folders and preview images. Not built with AUVNET_LEARN_ONLY.
if(NOT AUVNET_LEARN_ONLY)
  find_package(tomlplusplus CONFIG REQUIRED)
  find_package(nlohmann_json CONFIG REQUIRED)
  find_package(OpenCV REQUIRED COMPONENTS core imgproc imgcodecs photo)
  add_library(auvnet_learn_io SHARED
    io/src/align2d_experiment.cpp
    io/src/align2d_faces.cpp
    io/src/align2d_figure.cpp
    io/src/align2d_warp.cpp
    io/src/fit.cpp
    io/src/run_files.cpp
    io/src/run_lock.cpp
    io/src/fit_new_shapes.cpp
    io/src/preset_file.cpp
    io/src/preview.cpp
    io/src/run_training.cpp
    io/src/text_file.cpp
    io/src/trained_model.cpp
    io/src/training_set_file.cpp
  )
  add_library(auvnet::learn_io ALIAS auvnet_learn_io)
  set_target_properties(auvnet_learn_io PROPERTIES EXPORT_NAME learn_io
    VERSION ${PROJECT_VERSION} SOVERSION ${PROJECT_VERSION_MAJOR}.${PROJECT_VERSION_MINOR})
  target_include_directories(auvnet_learn_io PUBLIC
    $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/io/include>
    $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
  target_compile_options(auvnet_learn_io PRIVATE -Wall -Wextra)
  target_link_libraries(auvnet_learn_io PUBLIC auvnet::learn opencv_core  # the align2d headers use cv:: types
    PRIVATE auvnet::geometry tomlplusplus::tomlplusplus nlohmann_json::nlohmann_json opencv_imgproc opencv_imgcodecs opencv_photo)
  install(TARGETS auvnet_learn_io EXPORT auvnet_learn_ioTargets
    LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR} ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR})
  install(DIRECTORY io/include/ DESTINATION ${CMAKE_INSTALL_INCLUDEDIR})
endif()
