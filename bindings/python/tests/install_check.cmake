# cmake --install BUILD_DIR into PREFIX, then a fresh interpreter imports auvnet from PREFIX's
# site-packages (PACKAGE_DIR, relative to the prefix) with no path into the build tree: the
# installed module must load the installed libraries (its install RPATH), and those must read
# the installed presets.
#   cmake -DBUILD_DIR=... -DPREFIX=... -DPYTHON=... -DPACKAGE_DIR=... -DSAMPLE=mesh -P install_check.cmake
if(IS_ABSOLUTE "${PACKAGE_DIR}")
  message(FATAL_ERROR "AUVNET_PYTHON_INSTALL_DIR is absolute (${PACKAGE_DIR}): an install into a scratch prefix "
                      "cannot be checked")
endif()
file(REMOVE_RECURSE "${PREFIX}")
execute_process(COMMAND ${CMAKE_COMMAND} --install "${BUILD_DIR}" --prefix "${PREFIX}"
                RESULT_VARIABLE status OUTPUT_QUIET)
if(NOT status EQUAL 0)
  message(FATAL_ERROR "cmake --install ${BUILD_DIR} --prefix ${PREFIX} failed (${status})")
endif()

set(site "${PREFIX}/${PACKAGE_DIR}")
file(WRITE "${PREFIX}/check.py" [=[
import os, sys
import auvnet
site, prefix, sample = sys.argv[1:4]
assert os.path.realpath(auvnet.__file__).startswith(os.path.realpath(site)), auvnet.__file__
libraries = {line.split()[-1] for line in open("/proc/self/maps") if "libauvnet_" in line}
assert libraries and all(os.path.realpath(l).startswith(os.path.realpath(prefix)) for l in libraries), libraries
mesh = auvnet.load_mesh(sample)
results = auvnet.preprocess(sample, os.path.join(prefix, "dataset"), preset="cpu-cars", points=500,
                            voxel_resolution=8, up="z", front="y")
assert [r["outcome"] for r in results] == ["processed"], results
print("installed package in", os.path.dirname(auvnet.__file__), "loads", sorted(libraries)[0], "and", mesh)
]=])
execute_process(COMMAND ${CMAKE_COMMAND} -E env --unset=PYTHONPATH --unset=AUVNET_CONFIG_DIR PYTHONPATH=${site}
                        ${PYTHON} "${PREFIX}/check.py" "${site}" "${PREFIX}" "${SAMPLE}"
                WORKING_DIRECTORY "${PREFIX}" RESULT_VARIABLE status)
if(NOT status EQUAL 0)
  message(FATAL_ERROR "the installed auvnet package failed its check (${status})")
endif()
