# auvnet Mesh to and from other mesh libraries (lib/geometry/include/auvnet/geometry/interop):
# round trips through CGAL::Surface_mesh (CGAL is always there) and OpenMesh (where it is found),
# and the OpenMesh example on a real export.
find_package(CGAL CONFIG REQUIRED)
# CONFIG: CGAL ships a FindOpenMesh module that would shadow OpenMesh's own package file.
find_package(OpenMesh CONFIG QUIET)

add_executable(interop_tests cgal_test.cpp round_trip_meshes.cpp ${PROJECT_SOURCE_DIR}/tests/geometry/test_meshes.cpp)
target_include_directories(interop_tests PRIVATE ${PROJECT_SOURCE_DIR}/tests/geometry)
# test_meshes.cpp names the shared data folder (unused by these tests).
target_compile_definitions(interop_tests PRIVATE AUVNET_SHARED_DATA_DIR="${AUVNET_SHARED_DATA_DIR}")
target_link_libraries(interop_tests PRIVATE auvnet::geometry CGAL::CGAL GTest::gtest GTest::gtest_main)
if(TARGET OpenMeshCore)
  target_sources(interop_tests PRIVATE openmesh_test.cpp)
  target_link_libraries(interop_tests PRIVATE OpenMeshCore)
else()
  message(STATUS "OpenMesh not found (Debian 12: libopenmesh-dev): its interop tests are not built")
endif()
gtest_discover_tests(interop_tests DISCOVERY_TIMEOUT 60)

if(TARGET openmesh_aligned_uvs)
  add_test(NAME openmesh_example_takes_exported_uvs
    COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/openmesh_example.sh ${PROJECT_BINARY_DIR} ${PROJECT_SOURCE_DIR}
            ${CMAKE_CURRENT_BINARY_DIR}/openmesh_example)
endif()
