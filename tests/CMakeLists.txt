find_package(GTest REQUIRED)
# Debian's python3 (with python3-h5py), not another interpreter that happens to be first on PATH.
find_program(AUVNET_PYTHON python3 PATHS /usr/bin NO_DEFAULT_PATH)
find_program(AUVNET_PYTHON python3)
include(GoogleTest)

add_executable(learn_tests
  learn/align2d_error_test.cpp
  learn/align2d_frequency_test.cpp
  learn/align2d_trainer_test.cpp
  learn/batch_test.cpp
  learn/chart_usage_test.cpp
  learn/data_parallel_test.cpp
  learn/fast_path_test.cpp
  learn/losses_test.cpp
  learn/model_test.cpp
  learn/schedule_test.cpp
  learn/synthetic_shapes.cpp
  learn/trainer_test.cpp
)
target_include_directories(learn_tests PRIVATE learn)
target_link_libraries(learn_tests PRIVATE auvnet::learn GTest::gtest GTest::gtest_main)
# One rank of the data-parallel test, which starts two of them as real processes.
add_executable(data_parallel_rank learn/data_parallel_rank.cpp learn/synthetic_shapes.cpp)
target_include_directories(data_parallel_rank PRIVATE learn)
target_link_libraries(data_parallel_rank PRIVATE auvnet::learn)
add_dependencies(learn_tests data_parallel_rank)
target_compile_definitions(learn_tests PRIVATE AUVNET_DATA_PARALLEL_RANK="$<TARGET_FILE:data_parallel_rank>")
gtest_discover_tests(learn_tests DISCOVERY_TIMEOUT 120)

if(AUVNET_LEARN_ONLY)
  return()
endif()

# Real data shared beside the project (../shared/data); tests that need it skip when it is absent
# (GTEST_SKIP with the reason, so ctest lists them as skipped). The README's sample data (data/samples)
# is in the repository, so the tests that can use it always run.
set(AUVNET_SHARED_DATA_DIR "${PROJECT_SOURCE_DIR}/../shared/data")
set(AUVNET_SAMPLE_DATA_DIR "${PROJECT_SOURCE_DIR}/data/samples")

add_executable(geometry_tests
  geometry/dataset_test.cpp
  geometry/frame_test.cpp
  geometry/hdf5_file_test.cpp
  geometry/import_test.cpp
  geometry/isosurface_test.cpp
  geometry/neighbours_test.cpp
  geometry/preprocess_test.cpp
  geometry/prior_cars_test.cpp
  geometry/prior_chairs_test.cpp
  geometry/prior_test.cpp
  geometry/sample_test.cpp
  geometry/simplify_test.cpp
  geometry/test_meshes.cpp
  geometry/texture_fill_test.cpp
  geometry/texture_lookup_test.cpp
  geometry/untangle_test.cpp
  geometry/uv_cuts_test.cpp
  geometry/voxelize_test.cpp
)
# src/: the tests of internal helpers (the chair seat height) include their private headers.
target_include_directories(geometry_tests PRIVATE geometry ${PROJECT_SOURCE_DIR}/lib/geometry/src)
target_compile_definitions(geometry_tests PRIVATE AUVNET_SHARED_DATA_DIR="${AUVNET_SHARED_DATA_DIR}"
  AUVNET_SAMPLE_DATA_DIR="${AUVNET_SAMPLE_DATA_DIR}")
find_package(nlohmann_json CONFIG REQUIRED)
find_package(OpenCV REQUIRED COMPONENTS imgcodecs)
find_package(HDF5 REQUIRED COMPONENTS C)
target_link_libraries(geometry_tests PRIVATE auvnet::geometry opencv_imgcodecs nlohmann_json::nlohmann_json
  HDF5::HDF5 GTest::gtest GTest::gtest_main)
gtest_discover_tests(geometry_tests WORKING_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR} DISCOVERY_TIMEOUT 60)

# The reference PyTorch code reads datasets with h5py: check that it reads ours unchanged.
if(AUVNET_PYTHON)
  add_test(NAME reference_reader_reads_our_files
    COMMAND ${CMAKE_COMMAND} -E env AUVNET_PREPROCESS=$<TARGET_FILE:auv-preprocess>
            ${AUVNET_PYTHON} ${CMAKE_CURRENT_SOURCE_DIR}/interop/read_with_h5py.py
            ${CMAKE_CURRENT_BINARY_DIR}/interop/h5py ${AUVNET_SAMPLE_DATA_DIR})
endif()

# The library is meant to be linked into other mesh tools: install it, then build and run two
# separate projects that find it, one with find_package(auvnet COMPONENTS geometry) and no Torch,
# one with every component.
add_test(NAME installed_package_links_into_a_consumer
  COMMAND ${CMAKE_COMMAND} -DBUILD_DIR=${PROJECT_BINARY_DIR} -DSOURCE_DIR=${CMAKE_CURRENT_SOURCE_DIR}/consumer
          -DWORK_DIR=${CMAKE_CURRENT_BINARY_DIR}/consumer -P ${CMAKE_CURRENT_SOURCE_DIR}/consumer/run_consumer.cmake)

# Mesh to and from OpenMesh and CGAL::Surface_mesh, and the OpenMesh example (tests/interop).
add_subdirectory(interop)

# Every command of the README, in order, on the bundled samples at small settings (a few minutes):
# the README cannot drift from the tools. Alone: ctest --test-dir build -L readme --output-on-failure
add_test(NAME readme_commands_run
  COMMAND ${PROJECT_SOURCE_DIR}/scripts/readme_check.sh --quick --build ${PROJECT_BINARY_DIR}
          --work ${CMAKE_CURRENT_BINARY_DIR}/readme_check)
set_tests_properties(readme_commands_run PROPERTIES LABELS readme TIMEOUT 1200)

# The learner's files (presets, datasets, run folders): needs the geometry layer too.
add_executable(learn_io_tests
  learn/align2d_faces_test.cpp
  learn/align2d_warp_test.cpp
  learn/fit_new_shapes_test.cpp
  learn/fit_test.cpp
  learn/preset_file_test.cpp
  geometry/test_meshes.cpp
)
target_include_directories(learn_io_tests PRIVATE geometry learn)
target_compile_definitions(learn_io_tests PRIVATE
  AUVNET_SHARED_DATA_DIR="${AUVNET_SHARED_DATA_DIR}" AUVNET_SAMPLE_DATA_DIR="${AUVNET_SAMPLE_DATA_DIR}"
  AUVNET_SOURCE_CONFIG_DIR="${AUVNET_SOURCE_CONFIG_DIR}")
target_link_libraries(learn_io_tests PRIVATE auvnet::learn_io auvnet::geometry opencv_core opencv_imgcodecs GTest::gtest GTest::gtest_main)
gtest_discover_tests(learn_io_tests DISCOVERY_TIMEOUT 120)

# Post-processing: seams, atlas, chart textures, textured OBJ/GLB files.
add_executable(texture_tests
  texture/atlas_grid_test.cpp
  texture/camera_test.cpp
  texture/chart_texture_test.cpp
  texture/export_run_test.cpp
  texture/export_test.cpp
  texture/fold_free_test.cpp
  texture/new_shapes_test.cpp
  texture/render_test.cpp
  texture/render_view_test.cpp
  texture/results_page_test.cpp
  texture/seams_test.cpp
  texture/surface_mapper_test.cpp
  texture/transfer_test.cpp
  geometry/test_meshes.cpp
)
# learn/: the tiny preset, and learn_io to train the tiny run the new-shape tests fit to.
target_include_directories(texture_tests PRIVATE geometry learn)
target_compile_definitions(texture_tests PRIVATE AUVNET_SHARED_DATA_DIR="${AUVNET_SHARED_DATA_DIR}")
target_link_libraries(texture_tests PRIVATE auvnet::eval auvnet::texture auvnet::learn_io auvnet::geometry opencv_core GTest::gtest
  GTest::gtest_main)
gtest_discover_tests(texture_tests WORKING_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR} DISCOVERY_TIMEOUT 60)
# auv-svr render as a user runs it, on two sample cars: its files and cameras, bad arguments, a
# failing shape (some 5 s).
add_test(NAME svr_render_cli
  COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/texture/svr_render_cli.sh ${PROJECT_BINARY_DIR}/apps
          ${AUVNET_SAMPLE_DATA_DIR}/cars ${CMAKE_CURRENT_BINARY_DIR}/svr_render_cli)
set_tests_properties(svr_render_cli PROPERTIES TIMEOUT 120)

# Evaluation: IoU, label transfer (images, nearest points, every one-shot method), UV distortion and
# overlap with known answers.
add_executable(eval_tests
  eval/chair_prior_test.cpp
  eval/eval_run_test.cpp
  eval/iou_test.cpp
  eval/labels_test.cpp
  eval/one_shot_test.cpp
  eval/point_transfer_test.cpp
  eval/uv_distortion_test.cpp
  eval/uv_overlap_test.cpp
  eval/view_metrics_test.cpp
  geometry/test_meshes.cpp
)
# learn/: the tiny preset, and learn_io to train the tiny run that eval_run_test evaluates.
target_include_directories(eval_tests PRIVATE geometry learn)
target_compile_definitions(eval_tests PRIVATE AUVNET_SHARED_DATA_DIR="${AUVNET_SHARED_DATA_DIR}"
  AUVNET_SAMPLE_DATA_DIR="${AUVNET_SAMPLE_DATA_DIR}")
target_link_libraries(eval_tests PRIVATE auvnet::eval auvnet::learn_io auvnet::geometry opencv_core opencv_imgproc
  nlohmann_json::nlohmann_json GTest::gtest GTest::gtest_main)
gtest_discover_tests(eval_tests DISCOVERY_TIMEOUT 60)

add_executable(synth_tests
  synth/generator_test.cpp
  synth/metrics_test.cpp
  synth/morphable_model_test.cpp
  synth/synth_job_test.cpp
  synth/texture_set_test.cpp
  geometry/test_meshes.cpp
)
target_include_directories(synth_tests PRIVATE geometry ${PROJECT_SOURCE_DIR}/lib/synth/src)
target_compile_definitions(synth_tests PRIVATE AUVNET_SHARED_DATA_DIR="${AUVNET_SHARED_DATA_DIR}"
  AUVNET_SAMPLE_DATA_DIR="${AUVNET_SAMPLE_DATA_DIR}")
target_link_libraries(synth_tests PRIVATE auvnet::synth auvnet::texture opencv_core opencv_imgcodecs
  GTest::gtest GTest::gtest_main)
gtest_discover_tests(synth_tests DISCOVERY_TIMEOUT 60)

# Single-view reconstruction: the networks' shapes, input images, a tiny model overfitting two shapes.
add_executable(svr_tests
  svr/input_image_test.cpp
  svr/networks_test.cpp
  svr/svr_model_test.cpp
)
target_link_libraries(svr_tests PRIVATE auvnet::svr opencv_core opencv_imgcodecs GTest::gtest GTest::gtest_main)
gtest_discover_tests(svr_tests DISCOVERY_TIMEOUT 60)

# Reliability (issue 21): bad inputs, damaged and interrupted runs, valid output files.
add_subdirectory(reliability)

# The results pages (issue 24) in headless Chromium, on the tiny run that reliability_cli_setup fits
# (tests/viewer/page_in_browser.sh); skipped where chromium or node is missing.
add_test(NAME results_page_in_browser
  COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/viewer/page_in_browser.sh ${PROJECT_BINARY_DIR}/apps
          ${CMAKE_CURRENT_BINARY_DIR}/reliability/cli/run ${CMAKE_CURRENT_BINARY_DIR}/viewer)
set_tests_properties(results_page_in_browser PROPERTIES FIXTURES_REQUIRED reliability_cli SKIP_RETURN_CODE 77
  TIMEOUT 300)
