# auvnet::geometry — meshes, sampling, voxels, neighbours, priors, the dataset store. No Torch.
find_package(Eigen3 3.3 REQUIRED NO_MODULE)
find_package(OpenCV REQUIRED COMPONENTS core imgproc imgcodecs)
find_package(assimp CONFIG REQUIRED)
find_package(nanoflann CONFIG REQUIRED)
find_package(HDF5 REQUIRED COMPONENTS C)
find_package(tomlplusplus CONFIG REQUIRED)
find_package(nlohmann_json CONFIG REQUIRED)
find_package(Threads REQUIRED)

add_library(auvnet_geometry SHARED
  src/atomic_file.cpp
  src/dataset.cpp
  src/dataset_preset.cpp
  src/frame.cpp
  src/hdf5_file.cpp
  src/import.cpp
  src/mesh.cpp
  src/neighbours.cpp
  src/preprocess.cpp
  src/preprocess_batch.cpp
  src/prior.cpp
  src/prior_chairs.cpp
  src/sample.cpp
  src/shape_sources.cpp
  src/texture_lookup.cpp
  src/voxelize.cpp
)
add_library(auvnet::geometry ALIAS auvnet_geometry)
set_target_properties(auvnet_geometry PROPERTIES OUTPUT_NAME auvnet_geometry EXPORT_NAME geometry
  VERSION ${PROJECT_VERSION} SOVERSION ${PROJECT_VERSION_MAJOR}.${PROJECT_VERSION_MINOR})
target_include_directories(auvnet_geometry PUBLIC
  $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>
  $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
target_compile_options(auvnet_geometry PRIVATE -Wall -Wextra)
target_compile_definitions(auvnet_geometry PRIVATE
  AUVNET_SOURCE_CONFIG_DIR="${AUVNET_SOURCE_CONFIG_DIR}"
  AUVNET_INSTALL_CONFIG_DIR="${AUVNET_INSTALL_CONFIG_DIR}")
# Public: the types in the headers. Private: everything only the implementation sees.
target_link_libraries(auvnet_geometry
  PUBLIC Eigen3::Eigen opencv_core
  PRIVATE opencv_imgproc opencv_imgcodecs assimp::assimp nanoflann::nanoflann HDF5::HDF5
          tomlplusplus::tomlplusplus nlohmann_json::nlohmann_json Threads::Threads)

install(TARGETS auvnet_geometry EXPORT auvnetTargets
  LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR}
  ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR}
  RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
install(DIRECTORY include/ DESTINATION ${CMAKE_INSTALL_INCLUDEDIR})
