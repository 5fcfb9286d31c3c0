// The seat prior (supplementary Sec. 2.6) on real chairs, held against their ground-truth parts:
// the bundled samples (data/samples/chairs, always) and the 40 shared Sweet Home 3D chairs
// (../shared/data/chairs-sh3d, skipped when absent). Each chair is loaded and normalised as
// auv-preprocess does with the cpu-chairs preset, and its area-weighted points labelled by the
// source faces they lie on. What the heuristics must get right on furniture as it comes: the seat
// and the back in the upper band (charts a, b), most of what holds the seat up below it (c, d),
// the seat's top facing the view point above the chair (chart a), and every chair computed, also
// the stools and the chairs with a gap where the seat column stands.
#include <gtest/gtest.h>

#include <algorithm>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <string>
#include <vector>

#include "auvnet/eval/part_labels.h"
#include "auvnet/geometry/dataset_preset.h"
#include "auvnet/geometry/frame.h"
#include "auvnet/geometry/prior.h"
#include "auvnet/geometry/sample.h"
#include "auvnet/geometry/shape_mesh.h"

namespace fs = std::filesystem;
namespace geo = auvnet::geometry;

namespace auvnet::eval {
namespace {

enum Part { kBack = 0, kSeat = 1, kLeg = 2, kArm = 3 };  // parts.json's part_names

struct ChairFigures {
  std::string name;
  long points[4] = {0, 0, 0, 0};    // per part
  long upper[4] = {0, 0, 0, 0};     // per part, in charts a or b (above the seat band's bottom)
  long seat_facing = 0;             // seat points in chart a
  long per_chart[4] = {0, 0, 0, 0};
  std::string note;
  // The share of the lower band's labelled points (charts c, d) that are legs.
  double lower_legs() const {
    const long lower = points[kBack] + points[kSeat] + points[kLeg] + points[kArm] -
                       (upper[kBack] + upper[kSeat] + upper[kLeg] + upper[kArm]);
    return lower ? double(points[kLeg] - upper[kLeg]) / double(lower) : 1.0;
  }
  double share(const long* of, Part part) const { return points[part] ? double(of[part]) / double(points[part]) : 1.0; }
};

ChairFigures chair_figures(const fs::path& folder) {
  ChairFigures figures;
  figures.name = folder.filename().string();
  const fs::path obj = folder / "model.obj";
  const PartLabels labels = read_part_labels(folder / "parts.json");
  EXPECT_EQ(labels.part_names, (std::vector<std::string>{"back", "seat", "leg", "arm"})) << folder;
  geo::Mesh mesh = geo::load_source_mesh(obj, {}, [](const std::string&) {});
  const FaceLabelMatch match = match_face_labels(obj_face_centroids(obj), labels.face_labels, mesh, 1e-5);
  EXPECT_GE(match.rate(), 0.995) << folder;  // a few duplicated faces share a centroid
  const geo::DatasetPreset preset = geo::load_dataset_preset("cpu-chairs");
  geo::transform_mesh(mesh, geo::unit_cube_transform(mesh, *preset.source, preset.target));
  const geo::PointCloud cloud = geo::sample_surface(mesh, 20000, 7);
  const geo::PriorTargets prior = geo::find_prior(preset.prior).compute(cloud, figures.name);
  figures.note = prior.note;
  for (Eigen::Index i = 0; i < cloud.size(); ++i) {
    Eigen::Index chart = 0;
    prior.masks.row(i).maxCoeff(&chart);
    ++figures.per_chart[chart];
    const int label = match.labels[cloud.face[i]];
    if (label < 0) continue;
    ++figures.points[label];
    figures.upper[label] += chart < 2;
    if (label == kSeat) figures.seat_facing += chart == 0;
  }
  return figures;
}

std::vector<fs::path> chair_folders(const fs::path& collection) {
  std::vector<fs::path> folders;
  std::ifstream index(collection / "index.txt");
  for (std::string name; std::getline(index, name);)
    if (!name.empty()) folders.push_back(collection / name);
  return folders;
}

double median(std::vector<double> values) {
  std::sort(values.begin(), values.end());
  const size_t n = values.size();
  return n % 2 ? values[n / 2] : 0.5 * (values[n / 2 - 1] + values[n / 2]);
}

// Per chair: the figures printed, every chart holding points. Over the collection, the median
// chair has all its seat and back in the upper band, and legs below it (where the band's 0.2 ends,
// legs may go on above: not checked). (Known misses,
// printed: upholstered armchairs whose seat box reaches more than 0.2 below the cushion's top, and
// the class seat, whose writing tablet over the seat column is taken for the seat.)
void expect_seat_prior_fits(const fs::path& collection) {
  const std::vector<fs::path> folders = chair_folders(collection);
  ASSERT_FALSE(folders.empty()) << collection / "index.txt";
  std::vector<double> seat_up, back_up, lower_legs;
  for (const fs::path& folder : folders) {
    const ChairFigures f = chair_figures(folder);
    std::printf("%-26s lower legs %5.1f %%  seat up %5.1f %%  facing %5.1f %%  back up %5.1f %%  leg up %5.1f %%  arm up %5.1f %%  charts %ld %ld %ld %ld%s%s\n",
                f.name.c_str(), 100 * f.lower_legs(), 100 * f.share(f.upper, kSeat), 100 * (f.points[kSeat] ? double(f.seat_facing) / f.points[kSeat] : 1.0),
                100 * f.share(f.upper, kBack), 100 * f.share(f.upper, kLeg), 100 * f.share(f.upper, kArm), f.per_chart[0],
                f.per_chart[1], f.per_chart[2], f.per_chart[3], f.note.empty() ? "" : "  note: ", f.note.c_str());
    for (int k = 0; k < 4; ++k) EXPECT_GT(f.per_chart[k], 0) << f.name << ": chart " << k << " holds no point";
    if (f.points[kSeat]) seat_up.push_back(f.share(f.upper, kSeat));
    if (f.points[kBack]) back_up.push_back(f.share(f.upper, kBack));
    if (f.points[kLeg]) lower_legs.push_back(f.lower_legs());
  }
  ASSERT_FALSE(seat_up.empty());
  EXPECT_GE(median(seat_up), 0.99);
  if (!back_up.empty()) EXPECT_GE(median(back_up), 0.99);
  if (!lower_legs.empty()) EXPECT_GE(median(lower_legs), 0.9);
}

TEST(ChairPrior, TheSampleChairs) { expect_seat_prior_fits(fs::path(AUVNET_SAMPLE_DATA_DIR) / "chairs"); }

TEST(ChairPrior, TheFortySharedChairs) {
  const fs::path collection = fs::path(AUVNET_SHARED_DATA_DIR) / "chairs-sh3d";
  if (!fs::exists(collection / "index.txt")) GTEST_SKIP() << "no shared data at " << collection;
  expect_seat_prior_fits(collection);
}

}  // namespace
}  // namespace auvnet::eval
