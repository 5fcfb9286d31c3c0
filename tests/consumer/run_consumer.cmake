# ctest script: install the build into a scratch prefix, then configure, build and run two separate
# projects against it: geometry/ (COMPONENTS geometry, with Torch hidden from find_package) and
# full/ (every component). Variables: BUILD_DIR, SOURCE_DIR, WORK_DIR.
file(REMOVE_RECURSE ${WORK_DIR})
file(MAKE_DIRECTORY ${WORK_DIR})
function(run)
  execute_process(COMMAND ${ARGN} WORKING_DIRECTORY ${WORK_DIR} RESULT_VARIABLE result)
  if(NOT result EQUAL 0)
    message(FATAL_ERROR "failed (${result}): ${ARGN}")
  endif()
endfunction()
set(prefix ${WORK_DIR}/prefix)
run(${CMAKE_COMMAND} --install ${BUILD_DIR} --prefix ${prefix})

run(${CMAKE_COMMAND} -S ${SOURCE_DIR}/geometry -B ${WORK_DIR}/geometry -DCMAKE_PREFIX_PATH=${prefix}
    -DCMAKE_BUILD_TYPE=Release -DCMAKE_DISABLE_FIND_PACKAGE_Torch=ON)
run(${CMAKE_COMMAND} --build ${WORK_DIR}/geometry)
# A mesh of its own, so the test needs nothing but the install.
file(WRITE ${WORK_DIR}/tetrahedron.off "OFF\n4 4 0\n0 0 0\n1 0 0\n0 1 0\n0 0 1\n3 0 2 1\n3 0 1 3\n3 0 3 2\n3 1 2 3\n")
run(${WORK_DIR}/geometry/consumer ${WORK_DIR}/tetrahedron.off)

run(${CMAKE_COMMAND} -S ${SOURCE_DIR}/full -B ${WORK_DIR}/full -DCMAKE_PREFIX_PATH=${prefix}
    -DCMAKE_BUILD_TYPE=Release)
run(${CMAKE_COMMAND} --build ${WORK_DIR}/full)
# It must find the presets installed in the prefix, not those of the source tree it was built from.
run(${WORK_DIR}/full/consumer ${prefix})
