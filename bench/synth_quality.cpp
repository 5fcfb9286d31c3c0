// Texture synthesis figures (issue 18, docs/results.md "Texture synthesis"): for each model file
// given, KID between renders of held-out shapes dressed in its samples and renders of the same
// shapes in their real textures (8 views around each), KID between the texture images
// themselves, memorisation and diversity; the same figures for real textures of the training cars
// put on the held-out shapes (texture transfer: the floor), and for a control without alignment: a linear model of the training textures each shifted and
// mirrored at random (what a texture model sees when every shape has its own UV layout).
// Features: the fixed random CNN of lib/synth/features.h (no downloaded weights exist here).
// Usage: synth_quality --exports EXPORTS --holdout A,B,... --model linear.pt --model generator.pt
//        (or --images FOLDER: aligned images, textures only); bench/synth_quality.sh runs it all.
#include <CLI/CLI.hpp>
#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>

#include <cmath>
#include <cstdio>
#include <numeric>

#include "auvnet/common/stopwatch.h"
#include "auvnet/synth/features.h"
#include "auvnet/synth/kid.h"
#include "auvnet/synth/morphable_model.h"
#include "auvnet/synth/synth_job.h"
#include "auvnet/texture/render.h"
#include "auvnet/texture/transfer.h"

namespace fs = std::filesystem;
namespace synth = auvnet::synth;
namespace texture = auvnet::texture;

namespace {

// A CV_8UC3 BGR render as [3, H, W] RGB in [0, 1].
torch::Tensor as_tensor(const cv::Mat& bgr) {
  cv::Mat rgb;
  cv::cvtColor(bgr, rgb, cv::COLOR_BGR2RGB);
  return torch::from_blob(rgb.data, {rgb.rows, rgb.cols, 3}, torch::kUInt8).permute({2, 0, 1}).to(torch::kFloat32) / 255.0;
}

// `views` renders around the mesh, from 25 degrees above, as the paper scores renders.
std::vector<torch::Tensor> views_of(const auvnet::geometry::Mesh& mesh, int views, int size) {
  std::vector<torch::Tensor> images;
  for (int v = 0; v < views; ++v) {
    const double a = 2 * M_PI * v / views;
    const Eigen::Vector3d eye(std::cos(a), std::tan(25 * M_PI / 180), std::sin(a));
    images.push_back(as_tensor(texture::render_preview(mesh, eye, Eigen::Vector3d::UnitY(), size, size)));
  }
  return images;
}

// Each texture shifted by up to a quarter of its size and mirrored at random (seeded): the
// training set of a texture model when every shape has its own, unrelated UV layout.
torch::Tensor misaligned(const torch::Tensor& images, std::uint64_t seed) {
  auto generator = at::detail::createCPUGenerator(seed);
  std::vector<torch::Tensor> out;
  const int64_t h = images.size(2), w = images.size(3);
  for (int64_t i = 0; i < images.size(0); ++i) {
    const auto r = torch::rand({3}, generator);
    torch::Tensor t = images[i].roll({static_cast<int64_t>((r[0].item<double>() - 0.5) * h / 2),
                                      static_cast<int64_t>((r[1].item<double>() - 0.5) * w / 2)},
                                     {1, 2});
    out.push_back(r[2].item<double>() < 0.5 ? t.flip({2}) : t);
  }
  return torch::stack(out);
}

struct Row {
  std::string name;
  torch::Tensor textures;  // [S, 3, H, W]: a model's samples, or the training textures (the floor)
};

}  // namespace

int main(int argc, char** argv) {
  CLI::App app{"KID, memorisation and diversity of texture models' samples on held-out exported shapes"};
  synth::TextureSource source;
  std::vector<std::string> holdout;
  std::vector<fs::path> model_files;
  int size = 64, views = 8, render = 128, per_shape = 5, threads = 1;
  double blur = 1.0;
  std::uint64_t seed = 0;
  app.add_option("--exports", source.exports, "auv-export folder of every shape (renders and textures are scored)");
  app.add_option("--images", source.images, "Or a folder of aligned images (only the textures are scored)");
  app.add_option("--holdout", holdout, "Shapes held out of the models' training")->required()->delimiter(',');
  app.add_option("--model", model_files, "Model files (auv-synth train --holdout the same shapes)")->required();
  app.add_option("--size", size, "Chart side the models were trained at")->capture_default_str();
  app.add_option("--blur", blur, "Blur the models were trained with")->capture_default_str();
  app.add_option("--views", views, "Renders per shape")->capture_default_str();
  app.add_option("--render", render, "Side of a render in pixels")->capture_default_str();
  app.add_option("--per-shape", per_shape, "Sampled textures per held-out shape")->capture_default_str();
  app.add_option("--seed", seed, "Seed of the samples and the control's shifts")->capture_default_str();
  app.add_option("--threads", threads, "LibTorch threads")->capture_default_str();
  fs::path sheet;
  app.add_option("--sheet", sheet, "Writes the first views of every row into this PNG");
  CLI11_PARSE(app, argc, argv);
  torch::set_num_threads(threads);
  auvnet::Stopwatch clock;

  const fs::path& exports = source.exports;
  const bool shapes = !exports.empty();
  const synth::TextureSet all = synth::read_texture_source(source, size, blur);
  const synth::TextureSet training = synth::leave_out(all, holdout);
  std::vector<int64_t> held_rows;
  for (const std::string& name : holdout) {
    held_rows.push_back(std::find(all.names.begin(), all.names.end(), name) - all.names.begin());
  }
  const torch::Tensor held_textures = all.images.index_select(0, torch::tensor(held_rows, torch::kInt64));

  std::vector<std::unique_ptr<synth::TextureModel>> models;
  for (const fs::path& file : model_files) models.push_back(synth::load_texture_model(file));
  synth::TextureSet shifted = training;
  shifted.images = misaligned(training.images, seed);
  const synth::MorphableModel control = synth::MorphableModel::fit(shifted, 0);

  const int samples = per_shape * static_cast<int>(holdout.size());
  std::vector<Row> rows;
  // The floor: real textures of other cars on the held-out shapes, which is texture transfer.
  rows.push_back({"training textures (floor)", training.images});
  for (size_t m = 0; m < models.size(); ++m) {
    rows.push_back({model_files[m].filename().string() + " (" + models[m]->kind() + ")", models[m]->sample(samples, seed)});
  }
  rows.push_back({"control: linear, unaligned", control.sample(samples, seed)});

  const synth::FeatureExtractor features;
  std::vector<torch::Tensor> real_views;
  for (const std::string& name : shapes ? holdout : std::vector<std::string>{}) {
    for (auto& v : views_of(texture::transfer(exports, name, name), views, render)) real_views.push_back(v);
  }
  const torch::Tensor real_view_features = shapes ? features.extract(torch::stack(real_views)) : torch::Tensor();
  const torch::Tensor held_features = features.extract(held_textures);
  const torch::Tensor training_features = features.extract(training.images);
  const double real_diversity = synth::diversity(training_features);
  std::printf("%zu training textures, %zu held out, %d views of %d px, %d samples per model; diversity of the "
              "training textures %.3f (%.0f s so far)\n",
              training.names.size(), holdout.size(), views, render, samples, real_diversity, clock.elapsed());
  std::printf("| textures | KID renders x1000 | KID textures x1000 | nearest training / training's own (median) | "
              "diversity / training's |\n|---|---|---|---|---|\n");
  std::vector<std::vector<cv::Mat>> sheet_rows;
  std::vector<std::string> sheet_labels;
  for (const Row& row : rows) {
    // Renders: each held-out shape in its share of the row's textures (every model has the
    // training set's chart layout, as the control has).
    std::string render_kid = "–";
    if (shapes) {
      std::vector<torch::Tensor> dressed;
      for (int s = 0; s < samples; ++s) {
        const auto mesh =
            synth::dress_shape(exports, holdout[s % holdout.size()], row.textures[s % row.textures.size(0)], control);
        for (auto& v : views_of(mesh, views, render)) dressed.push_back(v);
      }
      const synth::KidResult kid = synth::kid(features.extract(torch::stack(dressed)), real_view_features, {100, 1000, seed});
      char text[64];
      std::snprintf(text, sizeof text, "%.1f ± %.1f", 1000 * kid.mean, 1000 * kid.stddev);
      render_kid = text;
      sheet_labels.push_back(row.name.substr(0, 14));
      sheet_rows.emplace_back();
      for (size_t v = 1; v < std::min<size_t>(dressed.size(), 8 * views); v += views) {  // a 3/4 view of 8 shapes
        const torch::Tensor rgb = (dressed[v].permute({1, 2, 0}) * 255).round().to(torch::kUInt8).contiguous();
        cv::Mat bgr;
        cv::cvtColor(cv::Mat(render, render, CV_8UC3, rgb.data_ptr()), bgr, cv::COLOR_RGB2BGR);
        sheet_rows.back().push_back(bgr);
      }
    }
    const torch::Tensor texture_features = features.extract(row.textures);
    const synth::KidResult images = synth::kid(texture_features, held_features, {100, 1000, seed});
    const synth::Memorisation copies = synth::memorisation(texture_features, training_features);
    std::printf("| %s | %s | %.1f ± %.1f | %.3f / %.3f | %.3f / %.3f |\n", row.name.c_str(), render_kid.c_str(),
                1000 * images.mean, 1000 * images.stddev,
                copies.sample_median, copies.training_median, synth::diversity(texture_features), real_diversity);
  }
  if (!sheet.empty() && shapes) cv::imwrite(sheet.string(), texture::contact_sheet(sheet_rows, sheet_labels, {}));
  std::printf("(%.0f s in all)\n", clock.elapsed());
}
