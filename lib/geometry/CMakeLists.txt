# auvnet::geometry — meshes, sampling, voxels, neighbours, priors, the dataset store. No Torch.
find_package(Eigen3 3.3 REQUIRED NO_MODULE)
find_package(OpenCV REQUIRED COMPONENTS core imgproc imgcodecs photo)
find_package(CGAL CONFIG REQUIRED)  # alpha wrap, edge collapse, AABB trees, Hausdorff: private
find_package(assimp CONFIG REQUIRED)
find_package(nanoflann CONFIG REQUIRED)
find_package(HDF5 REQUIRED COMPONENTS C)
find_package(tomlplusplus CONFIG REQUIRED)
find_package(nlohmann_json CONFIG REQUIRED)
find_package(fmt CONFIG REQUIRED)
find_package(Threads REQUIRED)

add_library(auvnet_geometry SHARED
  src/assimp_asserts.cpp
  src/atlas.cpp
  src/atomic_file.cpp
  src/bake.cpp
  src/cgal_mesh.cpp
  src/dataset.cpp
  src/dataset_preset.cpp
  src/export_glb.cpp
  src/export_obj.cpp
  src/frame.cpp
  src/gltf_checks.cpp
  src/hdf5_file.cpp
  src/import.cpp
  src/isosurface.cpp
  src/library_folder.cpp
  src/obj_checks.cpp
  src/ply_checks.cpp
  src/mesh.cpp
  src/neighbours.cpp
  src/preprocess.cpp
  src/preprocess_batch.cpp
  src/prior.cpp
  src/prior_chairs.cpp
  src/prior_cars.cpp
  src/sample.cpp
  src/shape_mesh.cpp
  src/shape_sources.cpp
  src/simplify.cpp
  src/simplify_and_bake.cpp
  src/surface_distance.cpp
  src/surface_point.cpp
  src/texture_fill.cpp
  src/texture_lookup.cpp
  src/topology.cpp
  src/triangle_tree.cpp
  src/untangle.cpp
  src/uv_cuts.cpp
  src/uv_raster.cpp
  src/voxelize.cpp
  src/wrap.cpp
)
add_library(auvnet::geometry ALIAS auvnet_geometry)
set_target_properties(auvnet_geometry PROPERTIES OUTPUT_NAME auvnet_geometry EXPORT_NAME geometry
  VERSION ${PROJECT_VERSION} SOVERSION ${PROJECT_VERSION_MAJOR}.${PROJECT_VERSION_MINOR})
target_include_directories(auvnet_geometry PUBLIC
  $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>
  $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
target_compile_options(auvnet_geometry PRIVATE -Wall -Wextra)
# The preset search (dataset_preset.cpp): the build tree's library reads the source tree's presets,
# an installed one those of its own prefix, found relative to the library (library_folder.cpp).
target_compile_definitions(auvnet_geometry PRIVATE
  AUVNET_SOURCE_CONFIG_DIR="${AUVNET_SOURCE_CONFIG_DIR}"
  AUVNET_INSTALL_CONFIG_DIR="${AUVNET_INSTALL_CONFIG_DIR}"
  AUVNET_CONFIG_DIR_FROM_LIBRARY="${AUVNET_CONFIG_DIR_FROM_LIBRARY}"
  AUVNET_BUILD_LIBRARY_DIR="$<TARGET_FILE_DIR:auvnet_geometry>")
# Public: the types in the headers. Private: everything only the implementation sees.
target_link_libraries(auvnet_geometry
  PUBLIC Eigen3::Eigen opencv_core
  PRIVATE auvnet::common CGAL::CGAL opencv_imgproc opencv_imgcodecs opencv_photo assimp::assimp nanoflann::nanoflann HDF5::HDF5
          tomlplusplus::tomlplusplus nlohmann_json::nlohmann_json fmt::fmt Threads::Threads ${CMAKE_DL_LIBS})

install(TARGETS auvnet_geometry EXPORT auvnet_geometryTargets
  LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR}
  ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR}
  RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
install(DIRECTORY include/ DESTINATION ${CMAKE_INSTALL_INCLUDEDIR})
