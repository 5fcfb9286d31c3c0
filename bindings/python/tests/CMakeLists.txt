# The Python package's unittest suites, one ctest test per module so that ctest -j runs them side
# by side. Their figures are checked against the C++ tools' own results: auv-preprocess is run by
# the geometry test; the run, dataset and export of the tools' tiny run (two sample cars; the
# reliability_cli fixture of tests/reliability, which makes them in some 15 s) are read by the rest.
set(python_env PYTHONPATH=${PROJECT_BINARY_DIR}/bindings/python
  AUVNET_SOURCE_DIR=${PROJECT_SOURCE_DIR}
  AUVNET_APPS_DIR=${PROJECT_BINARY_DIR}/apps
  AUVNET_TINY_RUN_DIR=${PROJECT_BINARY_DIR}/tests/reliability/cli
  AUVNET_SCRATCH_DIR=${CMAKE_CURRENT_BINARY_DIR}/scratch)
foreach(suite geometry datasets run fit readme)
  add_test(NAME python_${suite}
    COMMAND ${CMAKE_COMMAND} -E env ${python_env}
            ${Python3_EXECUTABLE} -m unittest -v test_${suite}
    WORKING_DIRECTORY ${CMAKE_CURRENT_SOURCE_DIR})
  set_tests_properties(python_${suite} PROPERTIES LABELS python TIMEOUT 300)
endforeach()
set_tests_properties(python_run python_fit python_readme PROPERTIES FIXTURES_REQUIRED reliability_cli)

# cmake --install into a scratch prefix, then the package imported from that prefix's
# site-packages by a fresh interpreter that cannot see the build tree.
add_test(NAME python_package_installs
  COMMAND ${CMAKE_COMMAND} -DBUILD_DIR=${PROJECT_BINARY_DIR} -DPREFIX=${CMAKE_CURRENT_BINARY_DIR}/install
          -DPYTHON=${Python3_EXECUTABLE} -DPACKAGE_DIR=${AUVNET_PYTHON_INSTALL_DIR}
          -DSAMPLE=${PROJECT_SOURCE_DIR}/data/samples/cars/M8/model.obj
          -P ${CMAKE_CURRENT_SOURCE_DIR}/install_check.cmake)
set_tests_properties(python_package_installs PROPERTIES LABELS python TIMEOUT 300)
