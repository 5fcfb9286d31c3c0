// Aligned texture export over the shared cars (issue 5): per car the time of auv-export's work
// and how faithfully the chart images reproduce the original texture, with the alternative of
// splatting sampled surface points into the charts side by side (same UVs, same hole filling).
#include <CLI/CLI.hpp>

#include <algorithm>
#include <cstdio>
#include <map>

#include "auvnet/common/stopwatch.h"
#include "auvnet/geometry/dataset.h"
#include "auvnet/geometry/sample.h"
#include "auvnet/geometry/shape_mesh.h"
#include "auvnet/geometry/surface_point.h"
#include "auvnet/geometry/texture_fill.h"
#include "auvnet/texture/aligned_shape.h"
#include "auvnet/texture/round_trip.h"
#include "median.h"

namespace fs = std::filesystem;
namespace geo = auvnet::geometry;
namespace tex = auvnet::texture;

namespace {

using auvnet::bench::median;

// The splatting alternative: `count` area-uniform coloured points, each added to the texel its
// interpolated UV falls in (the mean where several land), then the same gutter and inpainting.
std::vector<tex::ChartTexture> splat_charts(const geo::Mesh& original, const geo::Mesh& aligned, int charts,
                                            int count, const tex::TextureOptions& options) {
  const int size = options.size;
  std::vector<cv::Mat> sum(charts), hits(charts);
  std::vector<tex::ChartTexture> result(charts);
  for (int k = 0; k < charts; ++k) {
    sum[k] = cv::Mat(size, size, CV_32FC4, cv::Scalar::all(0));
    hits[k] = cv::Mat(size, size, CV_32S, cv::Scalar(0));
    result[k].face = cv::Mat(size, size, CV_32S, cv::Scalar(-1));
  }
  const geo::PointCloud cloud = geo::sample_surface(original, count, 11);
  for (Eigen::Index i = 0; i < cloud.size(); ++i) {
    const int f = cloud.face[i];
    const Eigen::Vector3d b = geo::barycentric(original, f, cloud.points.row(i).cast<double>().transpose());
    Eigen::Vector2d uv = Eigen::Vector2d::Zero();
    for (int c = 0; c < 3; ++c) uv += b[c] * aligned.UV.row(aligned.FUV(f, c)).transpose();
    const int k = aligned.FM[f];
    const int col = std::clamp(static_cast<int>(uv.x() * size), 0, size - 1);
    const int row = std::clamp(static_cast<int>((1.0 - uv.y()) * size), 0, size - 1);
    const Eigen::Vector4f c = cloud.colors.row(i);
    sum[k].at<cv::Vec4f>(row, col) += cv::Vec4f(c[0], c[1], c[2], c[3]);
    ++hits[k].at<int>(row, col);
    result[k].face.at<int>(row, col) = f;
  }
  for (int k = 0; k < charts; ++k) {
    result[k].rgba = cv::Mat(size, size, CV_8UC4, cv::Scalar::all(0));
    const cv::Mat covered = hits[k] > 0;
    for (int r = 0; r < size; ++r) {
      for (int c = 0; c < size; ++c) {
        const int n = hits[k].at<int>(r, c);
        if (n == 0) continue;
        const cv::Vec4f mean = sum[k].at<cv::Vec4f>(r, c) / static_cast<float>(n);
        result[k].rgba.at<cv::Vec4b>(r, c) = geo::to_texel(Eigen::Vector4f(mean[0], mean[1], mean[2], mean[3]));
      }
    }
    tex::fill_uncovered(result[k].rgba, covered, options);
  }
  return result;
}

double rgb_mean(const Eigen::Vector4d& e) { return e.head<3>().mean(); }

}  // namespace

int main(int argc, char** argv) {
  CLI::App app{"Export timing and texture fidelity over a run's cars; rasterised charts against splatted points"};
  fs::path run, dataset;
  int limit = 47, splat_points = 2000000, samples = 200000, threads = 2;
  tex::TextureOptions options;
  app.add_option("--run", run, "Run folder (auv-fit --out)")->required();
  app.add_option("--dataset", dataset, "Dataset; default: the run's");
  app.add_option("--shapes", limit, "At most this many shapes")->capture_default_str();
  app.add_option("--size", options.size, "Chart image size")->capture_default_str();
  app.add_option("--splat-points", splat_points, "Points splatted per shape by the alternative")->capture_default_str();
  app.add_option("--samples", samples, "Points per shape for the round-trip error")->capture_default_str();
  app.add_option("--threads", threads, "LibTorch threads")->capture_default_str();
  bool raw_uv = false;
  app.add_flag("--raw-uv", raw_uv, "The raw learned UVs (auv-export --raw-uv), not the fold-free charts");
  app.add_option("--fidelity", options.untangle.fidelity, "Fold-free step: weight holding the learned UVs")
      ->capture_default_str();
  bool per_component = false;
  app.add_flag("--per-component", per_component, "Fold-free step: orientation per connected component, not per chart");
  CLI11_PARSE(app, argc, argv);
  options.fold_free = !raw_uv;
  if (per_component) options.untangle.orientation = auvnet::geometry::UntangleOrientation::component;

  const tex::SurfaceMapper mapper(run, threads);
  if (dataset.empty()) dataset = mapper.dataset();
  const tex::ChartFrames frames = tex::run_chart_frames(mapper, run);
  std::vector<geo::ManifestEntry> entries = geo::read_manifest(dataset);
  if (static_cast<int>(entries.size()) > limit) entries.resize(limit);

  std::printf("%-8s %7s %5s | %7s %7s %7s | %8s %8s %8s %8s | %6s %6s | %6s %6s\n", "shape", "faces", "uv/v",
              "export", "raster", "splat", "own MAE", "splat", "all MAE", "splat", "cover", "own", "fill", "full");
  std::map<std::string, std::vector<double>> column;
  for (const geo::ManifestEntry& entry : entries) {
    const geo::ShapeRecord record = geo::read_shape(dataset / entry.file);
    const geo::Mesh mesh = geo::load_shape_mesh(record, [](const std::string&) {});
    auvnet::Stopwatch clock;
    const tex::AlignedShape shape = tex::align_shape(mapper, frames, record.voxels, mesh, options);
    const double export_seconds = clock.lap();
    // The two resamplings alone, one thread each, from the same UVs.
    for (int k = 0; k < frames.charts(); ++k) tex::chart_texture(mesh, shape.mesh.UV, shape.mesh.FUV, shape.mesh.FM, k, options);
    const double raster_seconds = clock.lap();
    tex::AlignedShape splatted = shape;
    splatted.charts = splat_charts(mesh, shape.mesh, frames.charts(), splat_points, options);
    const double splat_seconds = clock.lap();
    // Hole filling alone, on the raster charts again: as exported (Telea on the reduced image)
    // and with Telea at full resolution.
    double fill_seconds[2] = {0, 0};
    for (int full = 0; full < 2; ++full) {
      tex::TextureOptions fill = options;
      if (full) fill.inpaint_reduction = 1;
      for (const tex::ChartTexture& chart : shape.charts) {
        cv::Mat rgba = chart.rgba.clone();
        tex::fill_uncovered(rgba, chart.face >= 0, fill);
      }
      fill_seconds[full] = clock.lap();
    }

    const tex::RoundTripError raster = tex::round_trip_error(mesh, shape, samples, 5);
    const tex::RoundTripError splat = tex::round_trip_error(mesh, splatted, samples, 5);
    const double uv_per_vertex = static_cast<double>(shape.mesh.UV.rows()) / static_cast<double>(mesh.V.rows());
    std::printf("%-8s %7ld %5.2f | %7.2f %7.2f %7.2f | %8.2f %8.2f %8.2f %8.2f | %5.1f%% %5.1f%% | %6.2f %6.2f\n",
                entry.name.c_str(), static_cast<long>(mesh.F.rows()), uv_per_vertex, export_seconds, raster_seconds,
                splat_seconds, rgb_mean(raster.own), rgb_mean(splat.own), rgb_mean(raster.all), rgb_mean(splat.all),
                100 * raster.covered_share, 100 * raster.own_share, fill_seconds[0], fill_seconds[1]);
    std::fflush(stdout);
    column["export"].push_back(export_seconds);
    column["raster"].push_back(raster_seconds);
    column["splat"].push_back(splat_seconds);
    column["ratio"].push_back(splat_seconds / raster_seconds);
    column["raster_own"].push_back(rgb_mean(raster.own));
    column["splat_own"].push_back(rgb_mean(splat.own));
    column["raster_all"].push_back(rgb_mean(raster.all));
    column["splat_all"].push_back(rgb_mean(splat.all));
    column["own_share"].push_back(raster.own_share);
    column["fill"].push_back(fill_seconds[0]);
    column["fill_full"].push_back(fill_seconds[1]);
    column["fill_ratio"].push_back(fill_seconds[1] / fill_seconds[0]);
  }
  std::printf("\nmedians over %zu shapes at %d^2, %d splatted points:\n", entries.size(), options.size, splat_points);
  std::printf("  export %.2f s per shape (mapping, seams, %d chart images, one thread per chart)\n",
              median(column["export"]), frames.charts());
  std::printf("  resampling: raster %.2f s, splat %.2f s, splat/raster time %.2fx\n", median(column["raster"]),
              median(column["splat"]), median(column["ratio"]));
  std::printf("  RGB mean abs error (0-255) where a point's texel is its own face's: raster %.2f, splat %.2f; at all "
              "points: raster %.2f, splat %.2f\n", median(column["raster_own"]), median(column["splat_own"]),
              median(column["raster_all"]), median(column["splat_all"]));
  std::printf("  points whose texel their own face owns (no overlap): %.1f%%\n", 100 * median(column["own_share"]));
  std::printf("  hole filling: %.2f s (Telea on the image reduced %dx), %.2f s at full resolution: %.1fx\n",
              median(column["fill"]), options.inpaint_reduction, median(column["fill_full"]),
              median(column["fill_ratio"]));
  return 0;
}
