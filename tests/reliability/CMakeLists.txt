# Issue 21's tests: bad input where it enters each layer, and what a killed or starved run leaves.
# Each would pass no more if the check it names were removed.
add_executable(reliability_learn_tests checkpoint_test.cpp ${PROJECT_SOURCE_DIR}/tests/learn/synthetic_shapes.cpp)
target_include_directories(reliability_learn_tests PRIVATE ${PROJECT_SOURCE_DIR}/tests/learn
  ${PROJECT_SOURCE_DIR}/tests/geometry)
target_link_libraries(reliability_learn_tests PRIVATE auvnet::learn GTest::gtest GTest::gtest_main)
gtest_discover_tests(reliability_learn_tests DISCOVERY_TIMEOUT 120)

add_executable(reliability_tests
  geometry_inputs_test.cpp
  fit_recovery_test.cpp
  texture_outputs_test.cpp
  ${PROJECT_SOURCE_DIR}/tests/geometry/test_meshes.cpp
)
target_include_directories(reliability_tests PRIVATE ${PROJECT_SOURCE_DIR}/tests/geometry
  ${PROJECT_SOURCE_DIR}/tests/learn)
target_compile_definitions(reliability_tests PRIVATE AUVNET_SHARED_DATA_DIR="${AUVNET_SHARED_DATA_DIR}")
target_link_libraries(reliability_tests PRIVATE auvnet::texture auvnet::learn_io auvnet::geometry auvnet::common
  nlohmann_json::nlohmann_json opencv_core GTest::gtest GTest::gtest_main)
gtest_discover_tests(reliability_tests DISCOVERY_TIMEOUT 120)

# Reads back every file the tools left under a final name (the kill and full-disk cases below).
add_executable(reliability_check_outputs check_outputs.cpp)
target_link_libraries(reliability_check_outputs PRIVATE auvnet::learn_io auvnet::geometry nlohmann_json::nlohmann_json
  opencv_core opencv_imgcodecs)

# What the fuzzers of fuzz/ found, on their kept inputs (fuzz/regressions) and hand-written ones.
add_executable(reliability_fuzz_findings_tests fuzz_findings_test.cpp ${PROJECT_SOURCE_DIR}/tests/geometry/test_meshes.cpp)
# run_files.h is private to learn_io: included from its src folder, like the checksum reader above.
target_include_directories(reliability_fuzz_findings_tests PRIVATE ${PROJECT_SOURCE_DIR}/tests/geometry
  ${PROJECT_SOURCE_DIR}/lib/learn/io/src)
target_compile_definitions(reliability_fuzz_findings_tests PRIVATE
  AUVNET_FUZZ_REGRESSIONS_DIR="${PROJECT_SOURCE_DIR}/fuzz/regressions" AUVNET_SHARED_DATA_DIR="${AUVNET_SHARED_DATA_DIR}")
target_link_libraries(reliability_fuzz_findings_tests PRIVATE auvnet::eval auvnet::learn_io auvnet::geometry
  GTest::gtest GTest::gtest_main)
gtest_discover_tests(reliability_fuzz_findings_tests DISCOVERY_TIMEOUT 120)

# The tools themselves on bad input (cli_cases.sh): the setup preprocesses two sample cars, fits
# a tiny run and exports it (some 5 s); each case then works in a folder of its own. The killed-*
# cases kill each tool at seeded moments (AUVNET_KILL_SEED) and compare the finished result with
# an uninterrupted run's.
set(AUVNET_CLI_WORK ${CMAKE_CURRENT_BINARY_DIR}/cli)
set(AUVNET_CLI_CASES export-sizes export-failure-counted export-killed damaged-checkpoint full-disk fit-twice
    transfer-cell preprocess-counts valid-glb svr killed-preprocess killed-fit killed-export)
foreach(name setup ${AUVNET_CLI_CASES})
  add_test(NAME reliability_cli_${name}
    COMMAND ${CMAKE_COMMAND} -E env GLTF_VALIDATOR=${PROJECT_BINARY_DIR}/tools/node_modules/gltf-validator
            PYTHON=${AUVNET_PYTHON} CHECK_OUTPUTS=$<TARGET_FILE:reliability_check_outputs>
            bash ${CMAKE_CURRENT_SOURCE_DIR}/cli_cases.sh ${PROJECT_BINARY_DIR}/apps ${PROJECT_SOURCE_DIR}
            ${AUVNET_CLI_WORK} ${name})
  if(name STREQUAL "setup")
    set_tests_properties(reliability_cli_setup PROPERTIES FIXTURES_SETUP reliability_cli)
  else()
    set_tests_properties(reliability_cli_${name} PROPERTIES FIXTURES_REQUIRED reliability_cli SKIP_RETURN_CODE 77)
  endif()
endforeach()
