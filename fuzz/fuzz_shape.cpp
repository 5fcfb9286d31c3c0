// A dataset shape file (HDF5) through read_shape (dataset.cpp, hdf5_file.cpp): ranks, shapes and
// types of every array, attributes, finiteness and neighbour indices (check_record). The HDF5
// library itself is Debian's, uninstrumented.
#include "auvnet/geometry/dataset.h"
#include "auvnet/geometry/error.h"
#include "fuzz_support.h"

using namespace auvnet;

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, size_t size) {
  try {
    const geometry::ShapeRecord r = geometry::read_shape(fuzz::write_scratch("shape.hdf5", fuzz::as_text(data, size)));
    const Eigen::Index p = r.cloud.size();
    if (r.cloud.normals.rows() != p || r.cloud.colors.rows() != p || r.cloud.face.size() != p ||
        r.neighbours.indices.rows() != p || r.neighbours.counts.size() != p) {
      fuzz::broken_contract("per-point arrays of different lengths");
    }
    const size_t r3 = static_cast<size_t>(r.voxels.resolution) * r.voxels.resolution * r.voxels.resolution;
    if (r.voxels.values.size() != r3 * geometry::VoxelGrid::kChannels) fuzz::broken_contract("a voxel grid of the wrong size");
  } catch (const geometry::GeometryError&) {
  }
  return 0;
}
