#pragma once
// The dataset store: one HDF5 file per shape, in the reference implementation's layout, so its
// PyTorch reader opens our files unchanged:
//   DATASET/manifest.json                                   every complete shape, for our tools
//   DATASET/shapes/NAME/vertices_normals_colors_voxels.hdf5 one shape
// (point the reference reader at DATASET/shapes). Datasets in each file:
//   vertices [P,3] f32, normals [P,3] f32, colors [P,4] f32 in [0,1], voxel_color [R,R,R,5] f32
// (the reference's), and our own: faces [P] i32 (source face of each point), neighbours [P,K]
// i32 (-1 padded), neighbour_counts [P] i32, transform [4,4] f64 (source -> normalised frame),
// prior_masks [P,C] f32 and prior_uv [P,2] f32 when a prior is set; attributes name, source,
// prior, settings (fixed-length UTF-8 strings: h5py gives bytes) and material_count.
#include <filesystem>
#include <string>
#include <vector>

#include "auvnet/geometry/neighbours.h"
#include "auvnet/geometry/point_cloud.h"
#include "auvnet/geometry/prior.h"
#include "auvnet/geometry/voxelize.h"

namespace auvnet::geometry {

struct ShapeRecord {
  std::string name;
  std::filesystem::path source;       // the mesh file it was made from
  int material_count = 0;
  Eigen::Matrix4d transform = Eigen::Matrix4d::Identity();  // source frame -> normalised frame
  PointCloud cloud;
  VoxelGrid voxels;
  NeighbourLists neighbours;
  std::string prior;                  // prior name, empty when none
  PriorTargets prior_targets;         // empty when no prior
  std::string settings;               // the settings it was made with (JSON), for resuming
};

// DATASET/shapes/NAME/vertices_normals_colors_voxels.hdf5
std::filesystem::path shape_file(const std::filesystem::path& dataset, const std::string& name);

// Writes the record to `file` through a temporary file renamed into place, so a crash or a full
// disk never leaves a partial file under the final name. Throws GeometryError naming the file.
void write_shape(const std::filesystem::path& file, const ShapeRecord& record);

// Reads a whole record back. Throws GeometryError naming the file and what is missing.
ShapeRecord read_shape(const std::filesystem::path& file);

// Throws GeometryError naming `file` when the record's values cannot be trained on or exported:
// NaN or infinite numbers, neighbour indices outside the cloud. read_shape calls it.
void check_record(const std::filesystem::path& file, const ShapeRecord& r);

// Reads only the `settings` attribute ("" when the file is absent or unreadable).
std::string read_shape_settings(const std::filesystem::path& file);

struct ManifestEntry {
  std::string name;
  std::filesystem::path file;    // relative to the dataset folder
  std::filesystem::path source;
  long points = 0;
};

// Lists every complete shape file under DATASET/shapes (sorted by name).
std::vector<ManifestEntry> scan_dataset(const std::filesystem::path& dataset);

// Writes DATASET/manifest.json atomically from scan_dataset, so shards that share a folder each
// leave a manifest of all shapes present when they finish.
void write_manifest(const std::filesystem::path& dataset, const std::string& settings);

// Reads DATASET/manifest.json. Throws GeometryError naming the file when absent or malformed.
std::vector<ManifestEntry> read_manifest(const std::filesystem::path& dataset);

}  // namespace auvnet::geometry
