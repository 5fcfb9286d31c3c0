#include "auvnet/synth/synth_job.h"

#include <gtest/gtest.h>
#include <opencv2/imgcodecs.hpp>

#include "auvnet/geometry/export.h"
#include "auvnet/geometry/import.h"
#include "auvnet/synth/error.h"
#include "auvnet/synth/morphable_model.h"
#include "message_of.h"
#include "test_meshes.h"

namespace fs = std::filesystem;
namespace geo = auvnet::geometry;
namespace synth = auvnet::synth;
using auvnet::test::ScratchDir;

namespace {

// An exported shape as auv-export writes it: two unit quads, one per chart, each chart image
// flat `colour` (RGB 0..255) with the surface (alpha 255) in its left half only.
void write_export(const fs::path& folder, const cv::Vec3b& colour) {
  geo::Mesh mesh;
  mesh.V.resize(8, 3);
  mesh.V << 0, 0, 0, 1, 0, 0, 1, 1, 0, 0, 1, 0, 0, 0, 1, 1, 0, 1, 1, 1, 1, 0, 1, 1;
  mesh.F.resize(4, 3);
  mesh.F << 0, 1, 2, 0, 2, 3, 4, 5, 6, 4, 6, 7;
  mesh.UV.resize(4, 2);
  mesh.UV << 0, 0, 1, 0, 1, 1, 0, 1;
  mesh.FUV.resize(4, 3);
  mesh.FUV << 0, 1, 2, 0, 2, 3, 0, 1, 2, 0, 2, 3;
  mesh.FM.resize(4);
  mesh.FM << 0, 0, 1, 1;
  for (int k = 0; k < 2; ++k) {
    geo::Material material;
    material.name = "chart-" + std::to_string(k);
    material.texture = cv::Mat(32, 32, CV_8UC4, cv::Scalar(colour[0], colour[1], colour[2], 0));
    material.texture(cv::Rect(0, 0, 16, 32)).setTo(cv::Scalar(colour[0], colour[1], colour[2], 255));
    material.texture_path = "chart-" + std::to_string(k) + ".png";
    mesh.materials.push_back(material);
  }
  geo::write_obj(folder / "model.obj", mesh);
}

struct Exports {
  ScratchDir dir;
  Exports() {
    write_export(dir / "exports/red", {200, 30, 30});
    write_export(dir / "exports/green", {30, 200, 30});
    write_export(dir / "exports/blue", {30, 30, 200});
  }
  fs::path folder() const { return dir / "exports"; }
};

}  // namespace

TEST(SynthJob, DressedShapeWearsTheTextureAndKeepsItsOwnAlpha) {
  const Exports exports;
  const synth::TextureSet set = synth::read_texture_source({exports.folder(), {}}, 16, 0.0);
  const auto model = synth::MorphableModel::fit(set, 0);
  const auto red = std::find(set.names.begin(), set.names.end(), "red") - set.names.begin();
  // The green shape dressed in the red shape's texture.
  const geo::Mesh mesh = synth::dress_shape(exports.folder(), "green", set.images[red], model);
  ASSERT_EQ(mesh.materials.size(), 2u);
  for (const geo::Material& material : mesh.materials) {
    ASSERT_EQ(material.texture.size(), cv::Size(32, 32));
    const cv::Vec4b inside = material.texture.at<cv::Vec4b>(10, 5), outside = material.texture.at<cv::Vec4b>(10, 25);
    EXPECT_NEAR(inside[0], 200, 2);
    EXPECT_NEAR(inside[1], 30, 2);
    EXPECT_EQ(inside[3], 255);
    EXPECT_EQ(outside[3], 0);
  }
}

TEST(SynthJob, SamplesAreWrittenOnEveryShapeWithSheets) {
  const Exports exports;
  const auto model = synth::MorphableModel::fit(synth::read_texture_source({exports.folder(), {}}, 16, 0.0), 0);
  synth::SampleOptions options;
  options.source.exports = exports.folder();
  options.out = exports.dir / "out";
  options.shapes = {"blue", "red"};
  options.count = 3;
  options.between = {"red", "blue"};
  options.interpolation_steps = 4;
  options.cell = 32;
  options.blur_sigma = 0.0;
  std::vector<std::string> messages;
  synth::write_samples(model, options, [&](const std::string& m) { messages.push_back(m); });
  for (const std::string sample : {"sample-00", "sample-01", "sample-02"}) {
    EXPECT_TRUE(fs::exists(options.out / "textures" / (sample + ".png"))) << sample;
    for (const std::string shape : {"blue", "red"}) {
      EXPECT_TRUE(fs::exists(options.out / shape / sample / "model.glb")) << shape << " " << sample;
      EXPECT_TRUE(fs::exists(options.out / shape / sample / "chart-1.png")) << shape << " " << sample;
    }
  }
  EXPECT_FALSE(fs::exists(options.out / "green"));
  const cv::Mat sheet = cv::imread((options.out / "sheet.png").string());
  ASSERT_FALSE(sheet.empty());
  EXPECT_GE(sheet.cols, 3 * 32);
  EXPECT_GE(sheet.rows, 2 * 32);
  EXPECT_FALSE(cv::imread((options.out / "interpolation.png").string()).empty());
  const std::string page = auvnet::test::read_file(options.out / "index.html");
  EXPECT_NE(page.find("blue/sample-02"), std::string::npos);
  EXPECT_NE(page.find("interpolation.png"), std::string::npos);
  EXPECT_EQ(messages.size(), 4u);  // one per sample, one for the interpolation
}

TEST(SynthJob, BadOptionsAreRefusedBeforeAnythingIsWritten) {
  const Exports exports;
  const auto model = synth::MorphableModel::fit(synth::read_texture_source({exports.folder(), {}}, 16, 0.0), 0);
  synth::SampleOptions options;
  options.source.exports = exports.folder();
  options.out = exports.dir / "out";
  options.shapes = {"purple"};
  const auto quiet = [](const std::string&) {};
  EXPECT_NE(auvnet::test::message_of<synth::SynthError>([&] { synth::write_samples(model, options, quiet); })
                .find("purple"),
            std::string::npos);
  options.shapes = {};
  options.between = {"red", "mauve"};
  EXPECT_NE(auvnet::test::message_of<synth::SynthError>([&] { synth::write_samples(model, options, quiet); })
                .find("no training texture named mauve"),
            std::string::npos);
  EXPECT_FALSE(fs::exists(options.out));
  EXPECT_NE(auvnet::test::message_of<synth::SynthError>([] { synth::read_texture_source({}, 16, 0.0); })
                .find("one folder"),
            std::string::npos);
}

TEST(SynthJob, HeldOutTexturesAreLeftOutByName) {
  const Exports exports;
  const synth::TextureSet set = synth::read_texture_source({exports.folder(), {}}, 16, 0.0);
  const synth::TextureSet rest = synth::leave_out(set, {"green"});
  EXPECT_EQ(rest.names, (std::vector<std::string>{"blue", "red"}));
  ASSERT_EQ(rest.images.size(0), 2);
  EXPECT_TRUE(torch::equal(rest.images[1], set.images[2]));  // red, third of blue, green, red
  EXPECT_NE(auvnet::test::message_of<synth::SynthError>([&] { synth::leave_out(set, {"teal"}); }).find("teal"),
            std::string::npos);
  EXPECT_NE(auvnet::test::message_of<synth::SynthError>([&] { synth::leave_out(set, {"red", "blue"}); })
                .find("fewer than 2"),
            std::string::npos);
}

TEST(SynthJob, AModelFileLoadsAsTheKindItHolds) {
  const Exports exports;
  const auto model = synth::MorphableModel::fit(synth::read_texture_source({exports.folder(), {}}, 16, 0.0), 0);
  model.save(exports.dir / "model.pt");
  const auto loaded = synth::load_texture_model(exports.dir / "model.pt");
  EXPECT_EQ(loaded->kind(), "linear");
  EXPECT_TRUE(torch::equal(loaded->sample(2, 5), model.sample(2, 5)));
  auvnet::test::write_file(exports.dir / "junk.pt", "not a model");
  EXPECT_NE(auvnet::test::message_of<synth::SynthError>([&] { synth::load_texture_model(exports.dir / "junk.pt"); })
                .find("junk.pt: not a readable model file"),
            std::string::npos);
}
