# Examples of the library inside other mesh tools, each built where its tool's package is found.
# CONFIG: CGAL ships a FindOpenMesh module that would shadow OpenMesh's own package file.
find_package(OpenMesh CONFIG QUIET)
if(TARGET OpenMeshCore)
  add_subdirectory(openmesh_aligned_uvs)
else()
  message(STATUS "OpenMesh not found (Debian 12: libopenmesh-dev): examples/openmesh_aligned_uvs not built")
endif()
