#include "auvnet/texture/export_files.h"

#include <Eigen/LU>

#include "auvnet/geometry/atomic_file.h"
#include "auvnet/geometry/error.h"
#include "auvnet/geometry/export.h"
#include "auvnet/geometry/frame.h"
#include "auvnet/texture/atlas_grid.h"
#include "auvnet/texture/error.h"

namespace fs = std::filesystem;

namespace auvnet::texture {

geometry::Mesh atlas_mesh(const AlignedShape& shape) {
  const AtlasGrid grid = atlas_grid(static_cast<int>(shape.charts.size()));
  std::vector<cv::Mat> images;
  for (const ChartTexture& chart : shape.charts) images.push_back(chart.rgba);
  geometry::Mesh mesh = shape.mesh;
  mesh.UV = atlas_uvs(shape.mesh.UV, shape.mesh.FUV, shape.mesh.FM, grid);
  mesh.FM.setZero();
  geometry::Material material;
  material.name = "atlas";
  material.texture = compose_atlas(images, grid);
  material.texture_path = "atlas.png";
  mesh.materials = {material};
  return mesh;
}

void write_aligned_shape(const fs::path& folder, const AlignedShape& shape, ExportFrame frame,
                         const Eigen::Matrix4d& transform) {
  geometry::Mesh charts = shape.mesh, atlas = atlas_mesh(shape);
  if (frame == ExportFrame::source) {
    const Eigen::Matrix4d back = transform.inverse();
    geometry::transform_mesh(charts, back);
    geometry::transform_mesh(atlas, back);
  }
  try {
    geometry::write_atomically(folder, [&](const fs::path& partial) {
      fs::create_directories(partial);
      geometry::write_obj(partial / "model.obj", charts);
      geometry::write_obj(partial / "model_atlas.obj", atlas);
      geometry::write_glb(partial / "model.glb", charts);
    });
  } catch (const geometry::GeometryError& e) {
    throw TextureError(e.what());
  } catch (const fs::filesystem_error& e) {
    throw TextureError(folder.string() + ": cannot write (" + e.code().message() + ")");
  }
}

}  // namespace auvnet::texture
