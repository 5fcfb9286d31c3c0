# The `auvnet` Python package (pybind11): build/bindings/python/auvnet is importable with
# PYTHONPATH=build/bindings/python, and `cmake --install` puts it into the interpreter's
# site-packages. Built where pybind11 and the Python headers are found (AUVNET_BUILD_PYTHON, on
# by default), skipped with a note otherwise.

# Debian's python3 (it has python3-numpy), not another interpreter that happens to be first on PATH;
# -DPython3_EXECUTABLE=... chooses another. Cached, so that scripts/readme_check.sh runs the
# README's Python with the same interpreter.
if(NOT Python3_EXECUTABLE AND EXISTS /usr/bin/python3)
  set(Python3_EXECUTABLE /usr/bin/python3 CACHE FILEPATH "The Python interpreter the bindings are built for")
endif()
find_package(Python3 COMPONENTS Interpreter Development.Module)
if(Python3_FOUND)
  find_package(pybind11 2.10 CONFIG QUIET)
endif()
if(NOT Python3_FOUND OR NOT pybind11_FOUND)
  message(STATUS "Python bindings skipped: needs pybind11 (pybind11-dev) and the Python headers (python3-dev)")
  return()
endif()

# Three translation units, so that an edit to the geometry bindings does not recompile the one
# that includes LibTorch's headers (fit.cpp); not batched for the same reason. NO_EXTRAS: no
# link-time optimisation of a module that mostly calls into the shared libraries.
pybind11_add_module(auvnet_python MODULE NO_EXTRAS src/module.cpp src/run.cpp src/fit.cpp)
set_target_properties(auvnet_python PROPERTIES
  OUTPUT_NAME _auvnet
  LIBRARY_OUTPUT_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR}/auvnet
  UNITY_BUILD OFF
  CXX_VISIBILITY_PRESET hidden
  VISIBILITY_INLINES_HIDDEN ON)
target_link_libraries(auvnet_python PRIVATE auvnet::eval auvnet::texture auvnet::learn_io auvnet::learn
  auvnet::geometry auvnet::common opencv_core opencv_imgproc)

# The pure-Python part of the package, beside the module (copied again whenever it changes).
configure_file(auvnet/__init__.py ${CMAKE_CURRENT_BINARY_DIR}/auvnet/__init__.py COPYONLY)

# Into the interpreter's site-packages, where pip would install it: its default scheme's platlib
# (Debian: /usr/local/lib/python3.11/dist-packages; FindPython's Python3_SITEARCH is Debian's own
# /usr/lib/python3/dist-packages, meant for its packages). Relative to the install prefix where it
# lies under it, so that `cmake --install --prefix P` puts it into P's; else that folder itself.
execute_process(COMMAND ${Python3_EXECUTABLE} -c "import sysconfig; print(sysconfig.get_path('platlib'))"
                OUTPUT_VARIABLE platlib OUTPUT_STRIP_TRAILING_WHITESPACE RESULT_VARIABLE platlib_status)
if(NOT platlib_status EQUAL 0 OR platlib STREQUAL "")
  set(platlib "${Python3_SITEARCH}")
endif()
string(FIND "${platlib}/" "${CMAKE_INSTALL_PREFIX}/" prefix_at)
if(prefix_at EQUAL 0)
  file(RELATIVE_PATH site_packages "${CMAKE_INSTALL_PREFIX}" "${platlib}")
else()
  set(site_packages "${platlib}")
endif()
set(AUVNET_PYTHON_INSTALL_DIR "${site_packages}" CACHE PATH "Where cmake --install puts the auvnet package")
if(IS_ABSOLUTE "${AUVNET_PYTHON_INSTALL_DIR}")
  set(package_dir "${AUVNET_PYTHON_INSTALL_DIR}/auvnet")
else()
  set(package_dir "${CMAKE_INSTALL_PREFIX}/${AUVNET_PYTHON_INSTALL_DIR}/auvnet")
endif()
# The installed module finds the installed libraries relative to itself.
file(RELATIVE_PATH module_to_libraries "${package_dir}" "${CMAKE_INSTALL_FULL_LIBDIR}")
set_target_properties(auvnet_python PROPERTIES INSTALL_RPATH "$ORIGIN/${module_to_libraries}")
install(TARGETS auvnet_python LIBRARY DESTINATION ${AUVNET_PYTHON_INSTALL_DIR}/auvnet)
install(FILES auvnet/__init__.py DESTINATION ${AUVNET_PYTHON_INSTALL_DIR}/auvnet)

if(AUVNET_BUILD_TESTS)
  add_subdirectory(tests)
endif()
