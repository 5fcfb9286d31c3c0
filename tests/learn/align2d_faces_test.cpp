#include "auvnet/learn/io/align2d_faces.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <fstream>
#include <opencv2/imgcodecs.hpp>

#include "auvnet/learn/align2d/align_trainer.h"
#include "auvnet/learn/align2d/alignment_error.h"
#include "auvnet/learn/error.h"
#include "auvnet/learn/io/align2d_experiment.h"
#include "auvnet/learn/io/align2d_figure.h"

namespace align2d = auvnet::learn::align2d;
namespace fs = std::filesystem;

namespace {

// The bundled ORL database: ten photographs of each of 40 subjects (data/samples/faces-orl).
const fs::path kFaces = fs::path(AUVNET_SAMPLE_DATA_DIR) / "faces-orl";

align2d::FaceSetOptions few(double jitter) {
  align2d::FaceSetOptions o;
  o.limit = 12;
  o.jitter = jitter;
  o.seed = 4;
  return o;
}

// Bilinear sample of image [1, S, S] at pixel coordinates p.
float sample(const torch::Tensor& image, const cv::Point2d& p) {
  const auto a = image.accessor<float, 3>();
  const int x = static_cast<int>(std::floor(p.x)), y = static_cast<int>(std::floor(p.y));
  const float fx = static_cast<float>(p.x - x), fy = static_cast<float>(p.y - y);
  return (1 - fy) * ((1 - fx) * a[0][y][x] + fx * a[0][y][x + 1]) + fy * ((1 - fx) * a[0][y + 1][x] + fx * a[0][y + 1][x + 1]);
}

}  // namespace

TEST(Align2dFaces, ListsTheOrlFilesInNumericOrder) {
  const std::vector<fs::path> files = align2d::face_files(kFaces);
  ASSERT_EQ(files.size(), 400u);
  EXPECT_EQ(files[0].parent_path().filename(), "s1");
  EXPECT_EQ(files[0].filename(), "1.pgm");
  // Numeric, not lexical: 2.pgm follows 1.pgm (lexically 10.pgm would), s2 follows s1 (lexically
  // s10 would), s10 comes tenth.
  EXPECT_EQ(files[1].filename(), "2.pgm");
  EXPECT_EQ(files[9].filename(), "10.pgm");
  EXPECT_EQ(files[10].parent_path().filename(), "s2");
  EXPECT_EQ(files[90].parent_path().filename(), "s10");
  EXPECT_THROW(align2d::face_files(kFaces / "no-such-folder"), auvnet::learn::LearnError);
}

TEST(Align2dFaces, EachImageShowsTheCanvasThroughItsOwnKeptWarp) {
  const align2d::FaceSet flat = align2d::load_faces(kFaces, few(0)), warped = align2d::load_faces(kFaces, few(0.12));
  ASSERT_EQ(warped.images.sizes(), (std::vector<int64_t>{12, 1, 128, 128}));
  EXPECT_GE(warped.images.min().item<float>(), 0);
  EXPECT_LE(warped.images.max().item<float>(), 1);
  EXPECT_EQ(warped.names[11], "s2/2");
  // Image i at H_i(c) shows what the unwarped canvas shows at c.
  double error = 0;
  int count = 0;
  const auto c = warped.canonical.accessor<float, 2>();
  for (size_t i = 0; i < warped.warps.size(); ++i) {
    for (int64_t k = 0; k < warped.canonical.size(0); k += 7) {
      const cv::Point2d at = align2d::to_pixel({c[k][0], c[k][1]}, 128);
      const auto idx = static_cast<int64_t>(i);
      error += std::abs(sample(warped.images[idx], warped.warps[i].apply(at)) - sample(flat.images[idx], at));
      ++count;
    }
  }
  EXPECT_LT(error / count, 0.03);
  // The warps differ, so the unaligned images disagree there.
  const double e0 = align2d::alignment_error(warped.warped_canonical);
  EXPECT_GT(e0, 0.05);
}

TEST(Align2dFaces, AMapThatUndoesTheKnownWarpsHasZeroErrorAndTheIdentityMapHasE0) {
  const align2d::FaceSet faces = align2d::load_faces(kFaces, few(0.12));
  const auto w = faces.warped_canonical.accessor<float, 3>();
  torch::Tensor undone = torch::empty_like(faces.warped_canonical);
  auto u = undone.accessor<float, 3>();
  for (int64_t i = 0; i < undone.size(0); ++i) {
    const align2d::Warp back = faces.warps[static_cast<size_t>(i)].inverse();
    for (int64_t k = 0; k < undone.size(1); ++k) {
      const cv::Point2d p = align2d::to_normalised(back.apply(align2d::to_pixel({w[i][k][0], w[i][k][1]}, 128)), 128);
      u[i][k][0] = static_cast<float>(p.x), u[i][k][1] = static_cast<float>(p.y);
    }
  }
  EXPECT_LT(align2d::alignment_error(undone), 1e-4);
  // The identity map uv = H_i(c), by hand: mean over c of the RMS deviation over i, over the
  // spread of the means.
  const int64_t images = faces.warped_canonical.size(0), points = faces.warped_canonical.size(1);
  std::vector<double> mx(points, 0), my(points, 0);
  for (int64_t k = 0; k < points; ++k) {
    for (int64_t i = 0; i < images; ++i) mx[k] += w[i][k][0] / images, my[k] += w[i][k][1] / images;
  }
  double numerator = 0, cx = 0, cy = 0, spread = 0;
  for (int64_t k = 0; k < points; ++k) {
    double d = 0;
    for (int64_t i = 0; i < images; ++i) d += (std::pow(w[i][k][0] - mx[k], 2) + std::pow(w[i][k][1] - my[k], 2)) / images;
    numerator += std::sqrt(d) / points;
    cx += mx[k] / points, cy += my[k] / points;
  }
  for (int64_t k = 0; k < points; ++k) spread += (std::pow(mx[k] - cx, 2) + std::pow(my[k] - cy, 2)) / points;
  EXPECT_NEAR(align2d::alignment_error(faces.warped_canonical), numerator / std::sqrt(spread), 1e-5);
}

TEST(Align2dFigure, TheWindowPutsTheCanonicalPointsBackWhereTheyLieOnTheCanvas) {
  const torch::Tensor c = torch::rand({30, 2}, torch::kFloat32) * 2 - 1;
  const torch::Tensor uv = torch::stack({2 * c - 0.3, 2 * c - 0.2});  // two images, both aligned
  const align2d::UvWindow window = align2d::fit_window(uv, c);
  EXPECT_NEAR(window.scale.x, 2, 1e-5);
  EXPECT_NEAR(window.scale.y, 2, 1e-5);
  EXPECT_NEAR(window.offset.x, -0.25, 1e-5);
  EXPECT_NEAR(window.offset.y, -0.25, 1e-5);
}

TEST(Align2dFigure, DrawsFiveRowsOfOneCellPerShownImage) {
  constexpr int kSide = 32;
  align2d::FaceSetOptions data = few(0.12);
  data.side = kSide;
  data.limit = 6;
  const align2d::FaceSet faces = align2d::load_faces(kFaces, data);
  align2d::AlignNetOptions net;
  net.encoder = {kSide, {8, 16}, 16, 8};
  net.uv_mapper_width = 16;
  net.generator = {16, 4};
  align2d::TrainOptions train;
  train.epochs = 2;
  train.images_per_step = 3;
  train.pixels_per_image = 64;
  align2d::Trainer trainer(net, train, faces.images);
  while (!trainer.finished()) trainer.train_epoch();

  const fs::path file = fs::path(testing::TempDir()) / "align2d-figure.png";
  align2d::write_figure(trainer.model(), faces, {0, 2, 5}, file);
  const cv::Mat sheet = cv::imread(file.string(), cv::IMREAD_GRAYSCALE);
  ASSERT_FALSE(sheet.empty());
  EXPECT_EQ(sheet.rows, 5 * (kSide + 2) + 2);
  EXPECT_EQ(sheet.cols, 34 + 3 * (kSide + 2) + 2);
  // Row (a), column 2 is input image 5 as it is.
  const cv::Mat cell = sheet(cv::Rect(34 + 2 + 2 * (kSide + 2), 2, kSide, kSide));
  const torch::Tensor expected = (faces.images[5][0] * 255).round().to(torch::kUInt8).contiguous();
  const cv::Mat input(kSide, kSide, CV_8U, expected.data_ptr());
  EXPECT_LE(cv::norm(cell, input, cv::NORM_INF), 1);
  // Row (e) was splatted and inpainted: not an empty cell.
  const cv::Mat splat = sheet(cv::Rect(34 + 2, 2 + 4 * (kSide + 2), kSide, kSide));
  EXPECT_GT(cv::mean(splat)[0], 5);
  fs::remove(file);
}

TEST(Align2dExperiment, WritesEveryInputsAlignedTextureAsInTheFiguresRowE) {
  // A tiny experiment on 6 faces at 32 x 32 (too short to align well: this checks the files, the
  // alignment itself is E's business).
  constexpr int kSide = 32;
  align2d::ExperimentOptions o;
  o.faces = kFaces;
  o.out = fs::path(testing::TempDir()) / "align2d-experiment";
  fs::remove_all(o.out);
  o.data = few(0.12);
  o.data.side = kSide;
  o.data.limit = 6;
  o.net.encoder = {kSide, {8, 16}, 16, 8};
  o.net.uv_mapper_width = 32;
  o.net.generator = {32, 8};
  o.train.epochs = 2;
  o.train.prior_epochs = 1;
  o.train.images_per_step = 3;
  o.train.pixels_per_image = 64;
  o.figure_columns = 3;
  o.psnr_pixels = 64;
  // An image of an earlier run must not survive in aligned/.
  fs::create_directories(o.out / "aligned");
  std::ofstream(o.out / "aligned" / "stale.png") << "x";
  const align2d::ExperimentResult r = align2d::run_experiment(o, {});

  ASSERT_EQ(r.aligned, o.out / "aligned");
  ASSERT_EQ(r.aligned_files.size(), 6u);
  std::vector<fs::path> listed;
  for (const auto& entry : fs::directory_iterator(r.aligned)) listed.push_back(entry.path().filename());
  std::sort(listed.begin(), listed.end());
  EXPECT_EQ(listed, (std::vector<fs::path>{"s1-1.png", "s1-2.png", "s1-3.png", "s1-4.png", "s1-5.png", "s1-6.png"}));
  EXPECT_EQ(r.aligned_files[1], r.aligned / "s1-2.png");
  std::vector<cv::Mat> aligned;
  for (const fs::path& file : r.aligned_files) {
    aligned.push_back(cv::imread(file.string(), cv::IMREAD_UNCHANGED));
    ASSERT_FALSE(aligned.back().empty()) << file;
    EXPECT_EQ(aligned.back().type(), CV_8UC1) << file;
    EXPECT_EQ(aligned.back().size(), cv::Size(kSide, kSide)) << file;
  }
  // The figure's row (e) shows the same textures: its column k is image 2 k.
  const cv::Mat sheet = cv::imread(r.figure.string(), cv::IMREAD_GRAYSCALE);
  ASSERT_FALSE(sheet.empty());
  for (int k = 0; k < 3; ++k) {
    const cv::Mat cell = sheet(cv::Rect(34 + 2 + k * (kSide + 2), 2 + 4 * (kSide + 2), kSide, kSide));
    EXPECT_EQ(cv::norm(cell, aligned[static_cast<size_t>(2 * k)], cv::NORM_INF), 0) << "column " << k;
  }
  // Each aligned texture is its input moved by the learned map, not the warped input again (here
  // 72-82 grey levels apart on average; the input itself would give 0).
  const align2d::FaceSet faces = align2d::load_faces(kFaces, o.data);
  for (int64_t i = 0; i < 6; ++i) {
    const torch::Tensor input = (faces.images[i][0] * 255).round().to(torch::kUInt8).contiguous();
    const cv::Mat warped(kSide, kSide, CV_8U, input.data_ptr());
    EXPECT_GT(cv::norm(aligned[static_cast<size_t>(i)], warped, cv::NORM_L1) / (kSide * kSide), 10.0) << "image " << i;
  }
  fs::remove_all(o.out);
}
