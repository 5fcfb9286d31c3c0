cmake_minimum_required(VERSION 3.25)
project(auvnet VERSION 0.1.0 LANGUAGES C CXX)  # C: FindHDF5 probes with a C compiler

set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_POSITION_INDEPENDENT_CODE ON)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

include(GNUInstallDirs)
include(CMakePackageConfigHelpers)

option(AUVNET_BUILD_TESTS "Build the GoogleTest suite" ON)
option(AUVNET_BUILD_APPS "Build the command-line tools" ON)
# Only the learner, its tests and its step benchmark, needing nothing but LibTorch (and GoogleTest
# for the tests): for machines with a CUDA LibTorch and none of the Debian packages.
option(AUVNET_LEARN_ONLY "Build only lib/learn (LibTorch alone)" OFF)
# The libFuzzer targets of fuzz/ (issue 21), in a tree of their own configured with clang-16
# (fuzz/README.md): the geometry layer and the parsers of the later layers, instrumented; no
# apps, tests or benchmarks.
option(AUVNET_FUZZ "Build the fuzzers of fuzz/ instead of the product (clang-16)" OFF)

# Build time (issue 23, docs/results.md): most of a translation unit's compile time is the LibTorch
# (and OpenCV, Eigen, GoogleTest) headers, so sources are compiled in unity batches of 8 files
# each: the headers are parsed and their templates instantiated once per batch, not once per file.
# -DCMAKE_UNITY_BUILD=OFF builds file by file.
if(NOT DEFINED CMAKE_UNITY_BUILD)
  set(CMAKE_UNITY_BUILD ON)
endif()
if(CMAKE_UNITY_BUILD AND CMAKE_CXX_COMPILER_ID STREQUAL "GNU")
  # A .cpp included into a batch is no longer the main file, so GCC would warn about its
  # anonymous-namespace types held by named ones; the batch is still one translation unit.
  add_compile_options(-Wno-subobject-linkage)
endif()

# Installed libraries find their siblings; installed apps find the libraries.
set(CMAKE_INSTALL_RPATH "$ORIGIN/../${CMAKE_INSTALL_LIBDIR}")

# Presets ship in data/configs. The tools built here read the source tree's; installed ones read
# those installed beside their libraries (lib/geometry/src/dataset_preset.cpp).
set(AUVNET_SOURCE_CONFIG_DIR "${PROJECT_SOURCE_DIR}/data/configs")
set(AUVNET_INSTALL_CONFIG_DIR "${CMAKE_INSTALL_FULL_DATADIR}/auvnet/configs")
file(RELATIVE_PATH AUVNET_CONFIG_DIR_FROM_LIBRARY "${CMAKE_INSTALL_FULL_LIBDIR}" "${AUVNET_INSTALL_CONFIG_DIR}")

if(AUVNET_FUZZ)
  include(fuzz/sanitize.cmake)
endif()

# Found here, not in lib/learn: Torch's imported targets are visible only below where it is found.
# The fuzz tree links it only into the fuzzers of parsers whose headers use Torch's types.
if(AUVNET_FUZZ)
  find_package(Torch QUIET)
else()
  find_package(Torch REQUIRED)
endif()

add_subdirectory(lib)
if(AUVNET_FUZZ)
  add_subdirectory(fuzz)
  return()
endif()
if(AUVNET_BUILD_APPS AND NOT AUVNET_LEARN_ONLY)
  add_subdirectory(apps)
endif()
if(AUVNET_BUILD_TESTS)
  enable_testing()
  add_subdirectory(tests)
  add_subdirectory(fuzz)  # the fuzzers' inputs replayed, and a short run of each built fuzzer
endif()

install(DIRECTORY data/configs/ DESTINATION ${CMAKE_INSTALL_DATADIR}/auvnet/configs)
# One targets file per library, so that find_package(auvnet COMPONENTS geometry) loads only what
# the geometry layer needs (no Torch); cmake/auvnetConfig.cmake.in loads them in layer order.
foreach(component common geometry learn learn_io texture eval synth svr)
  if(TARGET auvnet_${component})
    install(EXPORT auvnet_${component}Targets NAMESPACE auvnet:: DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/auvnet)
  endif()
endforeach()
configure_package_config_file(cmake/auvnetConfig.cmake.in
  ${PROJECT_BINARY_DIR}/auvnetConfig.cmake
  INSTALL_DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/auvnet)
write_basic_package_version_file(${PROJECT_BINARY_DIR}/auvnetConfigVersion.cmake
  COMPATIBILITY SameMinorVersion)
install(FILES ${PROJECT_BINARY_DIR}/auvnetConfig.cmake ${PROJECT_BINARY_DIR}/auvnetConfigVersion.cmake
  DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/auvnet)
add_subdirectory(bench)  # benchmarks (option AUVNET_BUILD_BENCH, default ON, in bench/CMakeLists.txt)
# The Python package (pybind11; bindings/python/README.md), where pybind11 and Python's headers are found.
option(AUVNET_BUILD_PYTHON "Build the auvnet Python package where pybind11 is found" ON)
if(AUVNET_BUILD_PYTHON AND NOT AUVNET_LEARN_ONLY)
  add_subdirectory(bindings/python)
endif()
