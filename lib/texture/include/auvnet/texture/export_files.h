#pragma once
// The files of an exported shape, in one folder:
//   model.obj, model.mtl, chart-K.png    one material and image per chart
//   model_atlas.obj, .mtl, atlas.png     the charts packed into one image (atlas_grid.h)
//   model.glb                            binary glTF, the chart images embedded
// The folder is written whole under a temporary name beside it (.NAME.tmpPID-N) and renamed into
// place, replacing an earlier export of the shape: an interrupted export never leaves a folder
// that lacks some of its files under the shape's name (its temporary one is removed by the next
// export into the same place, geometry::remove_stale_temporaries).
#include <Eigen/Core>
#include <filesystem>

#include "auvnet/texture/aligned_shape.h"

namespace auvnet::texture {

enum class ExportFrame { normalised, source };

// Writes the shape's files into `folder`. With ExportFrame::source the positions and normals are
// first mapped back by the inverse of `transform` (the dataset's source -> normalised similarity),
// so the files line up with the mesh they came from. Throws TextureError naming the file; the
// earlier export in `folder`, if any, is then left as it was.
void write_aligned_shape(const std::filesystem::path& folder, const AlignedShape& shape, ExportFrame frame,
                         const Eigen::Matrix4d& transform);

// The mesh of `shape` with the charts packed into one atlas material ("atlas.png").
geometry::Mesh atlas_mesh(const AlignedShape& shape);

}  // namespace auvnet::texture
