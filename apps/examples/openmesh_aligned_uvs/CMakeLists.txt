# Copy this folder into an OpenMesh tool: it needs auvnet::geometry and OpenMeshCore.
add_executable(openmesh_aligned_uvs main.cpp)
target_link_libraries(openmesh_aligned_uvs PRIVATE auvnet::geometry OpenMeshCore)
target_compile_options(openmesh_aligned_uvs PRIVATE -Wall -Wextra)
