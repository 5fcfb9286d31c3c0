// The SVR network learns what it is trained on: a tiny model overfits two synthetic shapes (their
// codes, chart images and occupancy from their views), is saved and read back bit for bit, and a
// damaged or foreign file is refused.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>

#include "auvnet/svr/error.h"
#include "auvnet/svr/svr_model.h"

namespace fs = std::filesystem;
namespace svr = auvnet::svr;

namespace {

// 64 px views: at 32 px the last stage's batch norm sees 1 x 1 maps, four values a batch, and its
// running variance (unbiased, 4/3 of what training normalised with) would skew the eval-mode
// predictions.
constexpr int kImage = 64, kChart = 8, kGrid = 12, kCode = 6;

svr::SvrLayout tiny_layout() {
  svr::SvrLayout l;
  l.image_size = kImage;
  l.encoder_widths = {8, 8, 16, 16};
  l.texture_code = 16;
  l.chart_size = kChart;
  l.decoder_channels = 32;
  l.implicit_widths = {64, 64};
  return l;
}

// Shape 0: a ball, seen as a red disc, red charts; shape 1: a flat box, seen as a blue bar,
// blue and green charts. Two views each (the second shifted a little).
svr::SvrTrainingSet two_shapes() {
  svr::SvrTrainingSet set;
  set.names = {"ball", "box"};
  set.charts = 2;
  set.views = 2;
  set.images = torch::full({2, 2, 3, kImage, kImage}, 255, torch::kUInt8);
  for (int v = 0; v < 2; ++v) {
    for (int y = 0; y < kImage; ++y) {
      for (int x = 0; x < kImage; ++x) {
        const int dx = x - 32 - 4 * v, dy = y - 32;
        if (dx * dx + dy * dy < 320) set.images[0][v].select(1, y).select(1, x).copy_(torch::tensor({200, 30, 30}, torch::kUInt8));
        if (std::abs(dy) < 8 && std::abs(dx) < 24) set.images[1][v].select(1, y).select(1, x).copy_(torch::tensor({30, 30, 200}, torch::kUInt8));
      }
    }
  }
  set.codes = torch::tensor({{0.2f, 0.8f, 0.3f, 0.7f, 0.4f, 0.6f}, {0.8f, 0.2f, 0.7f, 0.3f, 0.6f, 0.4f}});
  set.textures = torch::zeros({2, 8, kChart, kChart});
  set.textures[0].slice(0, 0, 1).fill_(0.9);  // chart 0 red
  set.textures[0].slice(0, 4, 5).fill_(0.9);  // chart 1 red
  set.textures[1].slice(0, 2, 3).fill_(0.9);  // chart 0 blue
  set.textures[1].slice(0, 5, 6).fill_(0.9);  // chart 1 green
  set.textures.slice(1, 3, 4).fill_(1.0);     // alpha
  set.textures.slice(1, 7, 8).fill_(1.0);
  set.solids = torch::zeros({2, kGrid, kGrid, kGrid}, torch::kUInt8);
  set.surface = torch::zeros({2, kGrid, kGrid, kGrid}, torch::kUInt8);
  for (int x = 0; x < kGrid; ++x) {
    for (int y = 0; y < kGrid; ++y) {
      for (int z = 0; z < kGrid; ++z) {
        const double px = (x + 0.5) / kGrid - 0.5, py = (y + 0.5) / kGrid - 0.5, pz = (z + 0.5) / kGrid - 0.5;
        const bool ball = px * px + py * py + pz * pz < 0.3 * 0.3;
        const bool box = std::abs(px) < 0.4 && std::abs(py) < 0.12 && std::abs(pz) < 0.2;
        set.solids[0][x][y][z] = ball;
        set.solids[1][x][y][z] = box;
        set.surface[0][x][y][z] = ball && px * px + py * py + pz * pz > 0.2 * 0.2;
        set.surface[1][x][y][z] = box && (std::abs(px) > 0.3 || std::abs(py) > 0.04 || std::abs(pz) > 0.12);
      }
    }
  }
  return set;
}

svr::SvrModel trained(const svr::SvrTrainingSet& set, int epochs,
                      const std::function<void(const svr::SvrEpochReport&)>& on_epoch = {}) {
  svr::SvrTrainOptions options;
  options.epochs = epochs;
  options.batch = 4;
  options.learning_rate = 3e-3;
  options.points = 512;
  options.seed = 7;
  return svr::SvrModel::train(set, tiny_layout(), options, on_epoch);
}

torch::Tensor view(const svr::SvrTrainingSet& set, int shape, int v) { return set.images[shape][v].to(torch::kFloat32) / 255.0; }

double occupancy_iou(const svr::SvrModel& model, const svr::SvrTrainingSet& set, int shape) {
  const torch::Tensor code = set.codes[shape].contiguous();
  const std::vector<float> values =
      model.occupancy(Eigen::Map<const Eigen::VectorXf>(code.data_ptr<float>(), kCode), kGrid);
  const torch::Tensor predicted = torch::from_blob(const_cast<float*>(values.data()), {kGrid, kGrid, kGrid}) > 0.5;
  const torch::Tensor truth = set.solids[shape] > 0;
  return (predicted & truth).sum().item<double>() / (predicted | truth).sum().item<double>();
}

}  // namespace

TEST(SvrModel, ATinyModelOverfitsTwoShapes) {
  const svr::SvrTrainingSet set = two_shapes();
  std::vector<svr::SvrEpochReport> reports;
  const svr::SvrModel model = trained(set, 250, [&](const svr::SvrEpochReport& r) { reports.push_back(r); });
  ASSERT_EQ(reports.size(), 250u);
  EXPECT_LT(reports.back().code_loss, 0.1 * reports.front().code_loss);
  EXPECT_LT(reports.back().texture_loss, 0.1 * reports.front().texture_loss);
  EXPECT_LT(reports.back().occupancy_loss, 0.5 * reports.front().occupancy_loss);
  for (int shape = 0; shape < 2; ++shape) {
    for (int v = 0; v < 2; ++v) {
      const svr::SvrPrediction p = model.predict(view(set, shape, v));
      const torch::Tensor code = torch::from_blob(const_cast<float*>(p.code.data()), {kCode});
      EXPECT_LT((code - set.codes[shape]).abs().max().item<float>(), 0.08f) << shape << " " << v;
      ASSERT_EQ(p.charts.size(), 2u);
      ASSERT_EQ(p.charts[0].type(), CV_8UC4);
      ASSERT_EQ(p.charts[0].rows, kChart);
      // The middle texel of chart 0: red for the ball, blue for the box (RGBA order), opaque.
      const cv::Vec4b texel = p.charts[0].at<cv::Vec4b>(4, 4);
      EXPECT_GT(texel[shape == 0 ? 0 : 2], 180) << shape;
      EXPECT_LT(texel[shape == 0 ? 2 : 0], 60) << shape;
      EXPECT_GT(texel[3], 200);
    }
    EXPECT_GT(occupancy_iou(model, set, shape), 0.8) << set.names[shape];
  }
  EXPECT_EQ(model.shapes(), set.names);
}

TEST(SvrModel, TheSameSeedGivesTheSameModel) {
  const svr::SvrTrainingSet set = two_shapes();
  const svr::SvrModel a = trained(set, 3), b = trained(set, 3);
  EXPECT_EQ(a.predict(view(set, 0, 0)).code, b.predict(view(set, 0, 0)).code);
}

TEST(SvrModel, SavedAndReadBackItPredictsTheSame) {
  const svr::SvrTrainingSet set = two_shapes();
  const svr::SvrModel model = trained(set, 3);
  const fs::path dir = fs::temp_directory_path() / "svr_model_test";
  fs::create_directories(dir);
  model.save(dir / "model.pt");
  const svr::SvrModel back = svr::SvrModel::load(dir / "model.pt");
  EXPECT_EQ(back.layout().chart_size, kChart);
  EXPECT_EQ(back.layout().shape_code, kCode);
  EXPECT_EQ(back.shapes(), set.names);
  const svr::SvrPrediction p = model.predict(view(set, 1, 0)), q = back.predict(view(set, 1, 0));
  EXPECT_EQ(p.code, q.code);
  EXPECT_EQ(cv::norm(p.charts[1], q.charts[1], cv::NORM_INF), 0.0);
  EXPECT_EQ(model.occupancy(p.code, 6), back.occupancy(p.code, 6));
  EXPECT_TRUE(fs::is_empty(dir) || std::distance(fs::directory_iterator(dir), fs::directory_iterator()) == 1)
      << "a temporary file was left beside the model";
}

TEST(SvrModel, DamagedMissingAndForeignFilesAreRefusedNamingThem) {
  const svr::SvrTrainingSet set = two_shapes();
  const fs::path dir = fs::temp_directory_path() / "svr_model_damage_test";
  fs::create_directories(dir);
  trained(set, 1).save(dir / "model.pt");
  {  // one byte in the middle of the weights changed
    std::fstream f(dir / "model.pt", std::ios::in | std::ios::out | std::ios::binary);
    f.seekp(static_cast<std::streamoff>(fs::file_size(dir / "model.pt") / 2));
    f.put('\x5a');
  }
  EXPECT_THROW(svr::SvrModel::load(dir / "model.pt"), svr::SvrError);
  EXPECT_THROW(svr::SvrModel::load(dir / "none.pt"), svr::SvrError);
  torch::serialize::OutputArchive other;
  other.write("kind", c10::IValue(std::string("linear")));
  other.save_to((dir / "other.pt").string());
  try {
    svr::SvrModel::load(dir / "other.pt");
    FAIL() << "no error";
  } catch (const svr::SvrError& e) {
    EXPECT_NE(std::string(e.what()).find("other.pt: not an SVR model"), std::string::npos) << e.what();
  }
}

TEST(SvrModel, BadOptionsAndInputsAreRefused) {
  const svr::SvrTrainingSet set = two_shapes();
  svr::SvrTrainOptions options;
  options.epochs = 0;
  EXPECT_THROW(svr::SvrModel::train(set, tiny_layout(), options), svr::SvrError);
  svr::SvrLayout wrong = tiny_layout();
  wrong.image_size = 96;  // not the set's views
  EXPECT_THROW(svr::SvrModel::train(set, wrong, svr::SvrTrainOptions{}), svr::SvrError);
  const svr::SvrModel model = trained(set, 1);
  EXPECT_THROW(model.predict(torch::rand({3, 16, 16})), svr::SvrError);
  EXPECT_THROW(model.occupancy(Eigen::VectorXf::Zero(3), 8), svr::SvrError);
}
