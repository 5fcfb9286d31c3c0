// The fold-free step over a run's cars (issue 17): per car the faces, the flipped area and the
// texel overlap of the aligned mesh before and after untangling its charts, how far the UVs moved,
// the distortion and the seconds the step takes.
#include <CLI/CLI.hpp>

#include <algorithm>
#include <cstdio>
#include <map>

#include "auvnet/eval/uv_distortion.h"
#include "auvnet/eval/uv_overlap.h"
#include "auvnet/geometry/dataset.h"
#include "auvnet/geometry/shape_mesh.h"
#include "auvnet/texture/aligned_shape.h"
#include "auvnet/texture/fold_free.h"
#include "median.h"

namespace fs = std::filesystem;
namespace geo = auvnet::geometry;
namespace tex = auvnet::texture;
namespace ev = auvnet::eval;

namespace {

using auvnet::bench::median;

struct Quality {
  double flipped = 0, collapsed = 0, overlap = 0, area = 0, angle = 0;
};

Quality quality(const geo::Mesh& aligned, const geo::ShapeRecord& record, int charts, int resolution) {
  const ev::FaceDistortion d = ev::face_distortion(aligned.V, aligned.F, aligned.UV, aligned.FUV, aligned.FM);
  const ev::FlipShare flips = ev::flip_share(d);
  const ev::OverlapResult overlap =
      ev::mesh_overlap(aligned, record.cloud.points.cast<double>(), record.cloud.face, charts, resolution);
  return {flips.flipped, flips.collapsed, overlap.total, ev::weighted_summary(d.area, d.weight).mean,
          ev::weighted_summary(d.angle, d.weight).mean};
}

}  // namespace

int main(int argc, char** argv) {
  CLI::App app{"The fold-free step over a run's cars: flipped area, overlap, UV displacement and time"};
  fs::path run, dataset;
  int limit = 47, threads = 1, resolution = 128;
  std::vector<std::string> names;
  tex::TextureOptions options;
  options.size = 256;  // the images are not measured here
  app.add_option("--run", run, "Run folder (auv-fit --out)")->required();
  app.add_option("--dataset", dataset, "Dataset; default: the run's");
  app.add_option("--shapes", limit, "At most this many shapes")->capture_default_str();
  app.add_option("--names", names, "Only these shapes")->delimiter(',');
  app.add_option("--threads", threads, "Threads for LibTorch and for the fold-free step")->capture_default_str();
  app.add_option("--fidelity", options.untangle.fidelity, "UntangleOptions::fidelity")->capture_default_str();
  app.add_option("--rings", options.untangle.rings, "UntangleOptions::rings")->capture_default_str();
  app.add_option("--overlap-resolution", resolution, "Texels per side for the overlap measure")->capture_default_str();
  bool per_component = false;
  app.add_flag("--per-component", per_component, "Orientation per connected component, not per chart");
  CLI11_PARSE(app, argc, argv);
  if (per_component) options.untangle.orientation = geo::UntangleOrientation::component;

  const tex::SurfaceMapper mapper(run, threads);
  if (dataset.empty()) dataset = mapper.dataset();
  const tex::ChartFrames frames = tex::run_chart_frames(mapper, run);
  std::vector<geo::ManifestEntry> entries = geo::read_manifest(dataset);
  if (!names.empty()) {
    std::vector<geo::ManifestEntry> chosen;
    for (const auto& e : entries) {
      if (std::find(names.begin(), names.end(), e.name) != names.end()) chosen.push_back(e);
    }
    entries = chosen;
  }
  if (static_cast<int>(entries.size()) > limit) entries.resize(static_cast<size_t>(limit));
  options.fold_free = false;  // the raw learned UVs first; the step is run and timed here

  std::printf("%-10s %7s | %7s %7s | %7s %7s | %8s %8s | %6s %6s | %5s %5s | %6s %5s\n", "shape", "faces", "flip%",
              "after", "ovl%", "after", "max disp", "mean", "area", "after", "angle", "after", "sec", "left");
  std::map<std::string, std::vector<double>> column;
  for (const geo::ManifestEntry& entry : entries) {
    const geo::ShapeRecord record = geo::read_shape(dataset / entry.file);
    const geo::Mesh mesh = geo::load_shape_mesh(record, [](const std::string&) {});
    tex::AlignedShape shape = tex::align_shape(mapper, frames, record.voxels, mesh, options);
    const Quality before = quality(shape.mesh, record, frames.charts(), resolution);
    tex::FoldFreeReport report;
    const Eigen::MatrixXd raw = shape.mesh.UV;
    const Eigen::MatrixXi raw_fuv = shape.mesh.FUV;
    const tex::ChartUvs untangled = tex::fold_free_charts(shape.mesh.V, shape.mesh.F, raw, shape.mesh.FUV,
                                                          shape.mesh.FM, frames.charts(), options.untangle, threads,
                                                          &report);
    shape.mesh.UV = untangled.UV;
    shape.mesh.FUV = untangled.FUV;
    const Quality after = quality(shape.mesh, record, frames.charts(), resolution);
    double max_move = 0, mean_move = 0;
    long left = 0;
    for (const geo::UntangleReport& r : report.charts) left += r.bad_after;
    column["cut_edges"].push_back(static_cast<double>(report.cut_edges));
    column["opened"].push_back(static_cast<double>(report.opened));
    // Displacement of every face corner from its raw UV (rows the cuts added included).
    Eigen::VectorXd moved(3 * shape.mesh.F.rows());
    for (Eigen::Index f = 0; f < shape.mesh.F.rows(); ++f) {
      for (int c = 0; c < 3; ++c) moved[3 * f + c] = (untangled.UV.row(untangled.FUV(f, c)) - raw.row(raw_fuv(f, c))).norm();
    }
    max_move = moved.maxCoeff();
    mean_move = moved.mean();
    std::printf("%-10s %7ld | %7.2f %7.3f | %7.2f %7.2f | %8.4f %8.5f | %6.3f %6.3f | %5.2f %5.2f | %6.2f %5ld\n",
                entry.name.c_str(), static_cast<long>(mesh.F.rows()), 100 * before.flipped, 100 * after.flipped,
                100 * before.overlap, 100 * after.overlap, max_move, mean_move, before.area, after.area, before.angle,
                after.angle, report.seconds, left);
    std::fflush(stdout);
    column["flip_before"].push_back(before.flipped);
    column["flip_after"].push_back(after.flipped);
    column["collapsed_after"].push_back(after.collapsed);
    column["overlap_before"].push_back(before.overlap);
    column["overlap_after"].push_back(after.overlap);
    column["max_move"].push_back(max_move);
    column["mean_move"].push_back(mean_move);
    column["area_before"].push_back(before.area);
    column["area_after"].push_back(after.area);
    column["angle_before"].push_back(before.angle);
    column["angle_after"].push_back(after.angle);
    column["seconds"].push_back(report.seconds);
  }
  const std::vector<double>& seconds = column["seconds"];
  std::printf("\nmedians over %zu shapes (%d thread%s for the step):\n", entries.size(), threads, threads == 1 ? "" : "s");
  std::printf("  flipped area %.2f%% -> %.3f%% (collapsed after %.3f%%), overlap %.2f%% -> %.2f%% of occupied texels\n",
              100 * median(column["flip_before"]), 100 * median(column["flip_after"]),
              100 * median(column["collapsed_after"]), 100 * median(column["overlap_before"]),
              100 * median(column["overlap_after"]));
  std::printf("  UV displacement (chart image units, 1 = the image's side): max %.4f, mean %.5f\n",
              median(column["max_move"]), median(column["mean_move"]));
  std::printf("  distortion area %.3f -> %.3f, angle %.3f -> %.3f\n", median(column["area_before"]),
              median(column["area_after"]), median(column["angle_before"]), median(column["angle_after"]));
  std::printf("  cuts: %.0f edges, %.0f closed components opened per shape\n", median(column["cut_edges"]),
              median(column["opened"]));
  std::printf("  step %.2f s per shape (slowest %.2f s)\n", median(seconds),
              seconds.empty() ? 0.0 : *std::max_element(seconds.begin(), seconds.end()));
  return 0;
}
