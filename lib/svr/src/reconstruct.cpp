#include "auvnet/svr/reconstruct.h"

#include "auvnet/common/stopwatch.h"
#include "auvnet/geometry/dataset.h"
#include "auvnet/geometry/preprocess.h"
#include "auvnet/geometry/shape_mesh.h"
#include "auvnet/svr/error.h"
#include "auvnet/svr/input_image.h"
#include "auvnet/svr/svr_model.h"
#include "auvnet/texture/aligned_shape.h"
#include "auvnet/texture/chart_frames.h"
#include "auvnet/texture/export_files.h"
#include "auvnet/texture/surface_mapper.h"
#include "lower_errors.h"
#include "predicted_shape.h"

namespace fs = std::filesystem;

namespace auvnet::svr {
namespace {

// The user's mesh in the run's normalised frame, and the transform that put it there.
std::pair<geometry::Mesh, Eigen::Matrix4d> normalised_mesh(const ReconstructOptions& o, const fs::path& dataset,
                                                           const std::function<void(const std::string&)>& say) {
  const std::vector<geometry::ManifestEntry> entries = geometry::read_manifest(dataset);
  if (entries.empty()) throw SvrError(dataset.string() + ": holds no shapes");
  const geometry::PreprocessSettings settings =
      geometry::PreprocessSettings::from_json(geometry::read_shape(dataset / entries.front().file).settings);
  geometry::Mesh mesh = geometry::load_source_mesh(o.mesh, {}, [&](const std::string& w) { say(o.mesh.string() + ": " + w); });
  const Eigen::Matrix4d transform = geometry::unit_cube_transform(mesh, o.source ? *o.source : settings.source, settings.target);
  geometry::transform_mesh(mesh, transform);
  return {mesh, transform};
}

}  // namespace

ReconstructReport reconstruct(const ReconstructOptions& o, const std::function<void(const std::string&)>& message) {
  auto say = [&](const std::string& text) {
    if (message) message(text);
  };
  check_occupancy_resolution(o.resolution);
  return rethrown_as_svr_error([&] {
    ReconstructReport report;
    Stopwatch clock;
    const SvrModel model = SvrModel::load(o.model);
    const texture::SurfaceMapper mapper(o.run, o.threads);
    check_model_fits_run(model, o.model, mapper, o.run);
    const SvrPrediction prediction = model.predict(read_input_image(o.image, model.layout().image_size));
    report.predict_seconds = clock.lap();

    geometry::Mesh mesh;
    Eigen::Matrix4d transform = Eigen::Matrix4d::Identity();
    if (o.mesh.empty()) {
      mesh = predicted_mesh(model, prediction.code, o.resolution);
      if (mesh.F.rows() == 0) throw SvrError(o.image.string() + ": the predicted shape is empty (no occupancy above 0.5)");
    } else {
      std::tie(mesh, transform) = normalised_mesh(o, mapper.dataset(), say);
    }
    report.vertices = static_cast<long>(mesh.V.rows());
    report.faces = static_cast<long>(mesh.F.rows());
    report.mesh_seconds = clock.lap();

    // The run's chart frames, so that UVs land where the run's (and so the predicted) images have them.
    const texture::ChartFrames frames = texture::run_chart_frames(mapper, o.run);
    const texture::AlignedShape shape =
        dressed_shape(mesh, texture::align_uvs(mapper, frames, prediction.code, mesh, o.texture), prediction.charts);
    report.map_seconds = clock.lap();
    texture::write_aligned_shape(o.out, shape, o.mesh.empty() ? texture::ExportFrame::normalised : texture::ExportFrame::source,
                                 transform);
    report.write_seconds = clock.lap();
    return report;
  });
}

}  // namespace auvnet::svr
