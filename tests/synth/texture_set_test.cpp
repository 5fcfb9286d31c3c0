// Aligned textures read from hand-made auv-export folders (chart-K.png beside a model.obj) and
// image folders, stitched along the atlas grid and split back.
#include "auvnet/synth/texture_set.h"

#include <gtest/gtest.h>

#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>

#include "auvnet/synth/error.h"
#include "test_meshes.h"

namespace fs = std::filesystem;

namespace auvnet::synth {
namespace {

// Chart `chart` of shape `shape`: a BGRA pattern that differs in every pixel, channel, chart and
// shape, with an alpha that varies too (the reader must drop it, not blend with it).
cv::Mat texture_set_test_chart(int shape, int chart, int size) {
  cv::Mat image(size, size, CV_8UC4);
  for (int y = 0; y < size; ++y) {
    for (int x = 0; x < size; ++x) {
      const int base = 13 * x + 7 * y + 31 * shape + 59 * chart;
      image.at<cv::Vec4b>(y, x) = cv::Vec4b(base % 256, (base * 3 + 40) % 256, (base * 5 + 90) % 256, (x * 16) % 256);
    }
  }
  return image;
}

// An export folder of shapes "shape-0", "shape-1", ... with charts[i] charts each.
void texture_set_test_export(const fs::path& exports, const std::vector<int>& charts, int size) {
  for (size_t i = 0; i < charts.size(); ++i) {
    const fs::path folder = exports / ("shape-" + std::to_string(i));
    test::write_file(folder / "model.obj", "v 0 0 0\n");
    for (int k = 0; k < charts[i]; ++k) {
      cv::imwrite((folder / ("chart-" + std::to_string(k) + ".png")).string(),
                  texture_set_test_chart(static_cast<int>(i), k, size));
    }
  }
}

std::string texture_set_test_error(const std::function<void()>& call) {
  try {
    call();
  } catch (const SynthError& e) {
    return e.what();
  }
  return "(no SynthError)";
}

TEST(TextureSet, ExportStitchesAndSplitsBackExactly) {
  for (const int charts : {1, 2, 3, 4}) {
    test::ScratchDir scratch;
    texture_set_test_export(scratch.path(), {charts, charts, charts}, 16);
    const TextureSet set = read_exported_textures(scratch.path(), 16, 0.0);
    EXPECT_EQ(set.names, (std::vector<std::string>{"shape-0", "shape-1", "shape-2"}));
    EXPECT_EQ(set.charts, charts);
    EXPECT_EQ(set.chart_size, 16);
    const int columns = charts == 1 ? 1 : 2, rows = charts <= 2 ? 1 : 2;
    ASSERT_EQ(set.images.sizes(), (std::vector<int64_t>{3, 3, rows * 16, columns * 16}));
    EXPECT_GE(set.images.min().item<float>(), 0.0f);
    EXPECT_LE(set.images.max().item<float>(), 1.0f);
    for (int i = 0; i < 3; ++i) {
      const std::vector<cv::Mat> split = split_charts(set.images[i], charts, 16);
      ASSERT_EQ(static_cast<int>(split.size()), charts);
      for (int k = 0; k < charts; ++k) {
        cv::Mat expected;
        cv::cvtColor(texture_set_test_chart(i, k, 16), expected, cv::COLOR_BGRA2BGR);
        ASSERT_EQ(split[k].type(), CV_8UC3);
        EXPECT_EQ(cv::norm(split[k], expected, cv::NORM_INF), 0.0) << charts << " charts, shape " << i << ", chart " << k;
      }
    }
  }
}

TEST(TextureSet, ChannelsAreRgb) {
  test::ScratchDir scratch;
  texture_set_test_export(scratch.path(), {1, 1}, 16);
  const TextureSet set = read_exported_textures(scratch.path(), 16, 0.0);
  const cv::Vec4b bgra = texture_set_test_chart(1, 0, 16).at<cv::Vec4b>(5, 3);
  for (int c = 0; c < 3; ++c) EXPECT_FLOAT_EQ(set.images[1][c][5][3].item<float>(), bgra[2 - c] / 255.0f);
}

TEST(TextureSet, ChartsAreResizedAndBlurredEachOnItsOwn) {
  // Chart 0 black, chart 1 white: a blur of the stitched atlas would make grey at their border.
  test::ScratchDir scratch;
  const fs::path folder = scratch / "car";
  test::write_file(folder / "model.obj", "v 0 0 0\n");
  cv::imwrite((folder / "chart-0.png").string(), cv::Mat(40, 40, CV_8UC4, cv::Scalar(0, 0, 0, 255)));
  cv::imwrite((folder / "chart-1.png").string(), cv::Mat(40, 40, CV_8UC4, cv::Scalar(255, 255, 255, 0)));
  const TextureSet set = read_exported_textures(scratch.path(), 8, 2.0);
  ASSERT_EQ(set.images.sizes(), (std::vector<int64_t>{1, 3, 8, 16}));
  EXPECT_NEAR(set.images[0].slice(2, 0, 8).max().item<float>(), 0.0f, 1e-6);
  EXPECT_NEAR(set.images[0].slice(2, 8, 16).min().item<float>(), 1.0f, 1e-6);
}

TEST(TextureSet, BlurSmoothsWithinAChart) {
  test::ScratchDir scratch;
  texture_set_test_export(scratch.path(), {1}, 16);
  const torch::Tensor sharp = read_exported_textures(scratch.path(), 16, 0.0).images;
  const torch::Tensor blurred = read_exported_textures(scratch.path(), 16, 1.0).images;
  const auto roughness = [](const torch::Tensor& t) { return (t.slice(3, 1) - t.slice(3, 0, -1)).abs().mean().item<float>(); };
  EXPECT_LT(roughness(blurred), 0.5f * roughness(sharp));
}

TEST(TextureSet, ChartCountMismatchNamesBothShapes) {
  test::ScratchDir scratch;
  texture_set_test_export(scratch.path(), {2, 2, 3}, 16);
  const std::string message = texture_set_test_error([&] { read_exported_textures(scratch.path(), 16, 0.0); });
  EXPECT_NE(message.find(scratch.path().string()), std::string::npos) << message;
  EXPECT_NE(message.find("different chart counts"), std::string::npos) << message;
  EXPECT_NE(message.find("shape-0: 2"), std::string::npos) << message;
  EXPECT_NE(message.find("shape-2: 3"), std::string::npos) << message;
}

TEST(TextureSet, EmptyOrMissingFolderIsAnError) {
  test::ScratchDir scratch;
  std::string message = texture_set_test_error([&] { read_exported_textures(scratch.path(), 16, 0.0); });
  EXPECT_NE(message.find(scratch.path().string() + ": no exported shape"), std::string::npos) << message;
  message = texture_set_test_error([&] { read_image_folder(scratch.path(), 16, 0.0); });
  EXPECT_NE(message.find(scratch.path().string() + ": no PNG image"), std::string::npos) << message;
  message = texture_set_test_error([&] { read_exported_textures(scratch / "absent", 16, 0.0); });
  EXPECT_NE(message.find("absent: no such folder"), std::string::npos) << message;
}

TEST(TextureSet, UnreadableChartIsNamed) {
  test::ScratchDir scratch;
  texture_set_test_export(scratch.path(), {2, 2}, 16);
  test::write_file(scratch / "shape-1" / "chart-1.png", "not a PNG");
  const std::string message = texture_set_test_error([&] { read_exported_textures(scratch.path(), 16, 0.0); });
  EXPECT_NE(message.find((scratch / "shape-1" / "chart-1.png").string() + ": not a readable image"), std::string::npos)
      << message;
}

TEST(TextureSet, TooSmallSizeIsAnError) {
  test::ScratchDir scratch;
  texture_set_test_export(scratch.path(), {1}, 16);
  EXPECT_NE(texture_set_test_error([&] { read_exported_textures(scratch.path(), 4, 0.0); }).find("too small"),
            std::string::npos);
  EXPECT_NE(texture_set_test_error([&] { read_image_folder(scratch.path(), 7, 0.0); }).find("too small"),
            std::string::npos);
}

TEST(TextureSet, ImageFolderReadsSortedPngsGreyAsRgb) {
  test::ScratchDir scratch;
  cv::Mat grey(20, 20, CV_8UC1);
  for (int y = 0; y < 20; ++y) {
    for (int x = 0; x < 20; ++x) grey.at<unsigned char>(y, x) = static_cast<unsigned char>(10 * x + y);
  }
  cv::imwrite((scratch / "b.png").string(), grey);
  cv::imwrite((scratch / "a.png").string(), texture_set_test_chart(0, 0, 16));
  test::write_file(scratch / "notes.txt", "not an image");
  const TextureSet set = read_image_folder(scratch.path(), 10, 0.0);
  EXPECT_EQ(set.names, (std::vector<std::string>{"a", "b"}));
  EXPECT_EQ(set.charts, 1);
  EXPECT_EQ(set.chart_size, 10);
  ASSERT_EQ(set.images.sizes(), (std::vector<int64_t>{2, 3, 10, 10}));
  EXPECT_TRUE(torch::equal(set.images[1][0], set.images[1][1]));
  EXPECT_TRUE(torch::equal(set.images[1][0], set.images[1][2]));
  // INTER_AREA halving averages 2 x 2 blocks: the top-left one of 0, 10, 1, 11.
  EXPECT_NEAR(set.images[1][0][0][0].item<float>(), 5.5f / 255.0f, 1e-6);
}

TEST(TextureSet, SplitChartsRejectsAMismatchedTexture) {
  const std::string message = texture_set_test_error([] { split_charts(torch::zeros({3, 16, 16}), 2, 16); });
  EXPECT_NE(message.find("does not hold 2 charts of 16 px (expected [3, 16, 32])"), std::string::npos) << message;
  EXPECT_NE(texture_set_test_error([] { to_bgr_image(torch::zeros({4, 8, 8})); }).find("is not [3, H, W]"),
            std::string::npos);
}

TEST(TextureSet, BgrImageRoundsAndClamps) {
  torch::Tensor image = torch::zeros({3, 1, 3});
  image[0] = torch::tensor({{-0.5f, 0.5f, 2.0f}});  // red: clamped below, 127.5 rounds up, clamped above
  image[2][0][1] = 0.1f;                            // blue 25.5 rounds up
  const cv::Mat bgr = to_bgr_image(image);
  EXPECT_EQ(bgr.at<cv::Vec3b>(0, 0), cv::Vec3b(0, 0, 0));
  EXPECT_EQ(bgr.at<cv::Vec3b>(0, 1), cv::Vec3b(26, 0, 128));
  EXPECT_EQ(bgr.at<cv::Vec3b>(0, 2), cv::Vec3b(0, 0, 255));
}

}  // namespace
}  // namespace auvnet::synth
