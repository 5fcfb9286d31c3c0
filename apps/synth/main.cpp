// auv-synth: generative models of aligned textures (paper Sec. 4.3). `train` fits a linear
// morphable model or a StyleGAN2-style generator to the aligned textures of an auv-export folder
// (or a folder of aligned images); `sample` draws new textures from it and dresses exported
// shapes in them.
#include <CLI/CLI.hpp>
#include <spdlog/spdlog.h>

#include <cstdio>
#include <limits>
#include <memory>
#include <thread>

#include "auvnet/synth/generator_model.h"
#include "auvnet/synth/morphable_model.h"
#include "auvnet/synth/synth_job.h"
#include "cli_errors.h"
#include "device_option.h"
#include "progress_bar.h"

namespace synth = auvnet::synth;

namespace {

// Where the textures come from, for both commands.
void add_source_options(CLI::App& command, synth::TextureSource& source, double& blur) {
  auto* exports = command.add_option("--exports", source.exports, "An auv-export output folder: its shapes' chart images");
  auto* images = command.add_option("--images", source.images, "A folder of aligned images (PNG), one chart each");
  exports->excludes(images);
  images->excludes(exports);
  command.add_option("--blur", blur, "Sigma in pixels of the Gaussian blur of every training texture (the paper's 1)")
      ->capture_default_str()->check(CLI::Range(0.0, 16.0));
}

void report_linear(const synth::MorphableModel& model) {
  const torch::Tensor share = model.explained_variance();
  std::printf("linear model: %d components, %.1f %% of the variance; the first:", model.components(),
              100 * share.sum().item<double>());
  for (int k = 0; k < std::min(5, model.components()); ++k) std::printf(" %.1f %%", 100 * share[k].item<double>());
  std::printf("\n");
}

}  // namespace

int main(int argc, char** argv) {
  CLI::App app{"Generative models of aligned textures: train one on the shapes of an auv-export folder, then "
               "sample new textures and put them on any exported shape."};
  app.require_subcommand(1);
  const CLI::Range positive(1, std::numeric_limits<int>::max());
  int threads = static_cast<int>(std::max(1u, std::thread::hardware_concurrency()));
  std::string device = "cpu";

  CLI::App* train = app.add_subcommand("train", "Fit a model to the aligned textures; writes --out (a model file)");
  synth::TextureSource train_source;
  double train_blur = 1.0;
  add_source_options(*train, train_source, train_blur);
  std::filesystem::path model_file;
  std::string kind = "linear";
  int size = 64, components = 0;
  std::vector<std::string> holdout;
  synth::GeneratorOptions generator;
  train->add_option("--out", model_file, "The model file to write")->required();
  train->add_option("--model", kind, "linear (a morphable model: mean and principal components) or generator "
                                     "(StyleGAN2-style, for larger sets)")
      ->capture_default_str()->check(CLI::IsMember({"linear", "generator"}));
  train->add_option("--size", size, "Side in pixels of one chart as the model sees it")->capture_default_str()
      ->check(CLI::Range(8, 1024));
  train->add_option("--holdout", holdout, "Shapes (or image names) left out of training")->delimiter(',');
  train->add_option("--components", components, "linear: principal components kept; 0: all")->capture_default_str()
      ->check(CLI::NonNegativeNumber);
  train->add_option("--steps", generator.steps, "generator: training steps")->capture_default_str()->check(positive);
  train->add_option("--batch", generator.batch, "generator: images per step")->capture_default_str()->check(positive);
  train->add_option("--channels", generator.channels, "generator: feature maps of the coarse layers")
      ->capture_default_str()->check(positive);
  train->add_option("--latent", generator.latent, "generator: width of z and w")->capture_default_str()->check(positive);
  train->add_option("--lr", generator.learning_rate, "generator: Adam's learning rate")->capture_default_str()
      ->check(CLI::PositiveNumber);
  train->add_option("--seed", generator.seed, "generator: seed of the weights and every random choice")
      ->capture_default_str();

  CLI::App* sample = app.add_subcommand("sample", "Draw textures from a model; dress exported shapes in them");
  synth::SampleOptions options;
  std::filesystem::path sample_model;
  add_source_options(*sample, options.source, options.blur_sigma);
  sample->add_option("--model", sample_model, "A model file written by auv-synth train")->required();
  sample->add_option("--out", options.out, "Output folder")->required();
  sample->add_option("--count", options.count, "Textures to draw")->capture_default_str()->check(CLI::Range(1, 1000));
  sample->add_option("--seed", options.seed, "Seed of the draw: the same seed gives the same textures")
      ->capture_default_str();
  sample->add_option("--shapes", options.shapes, "Exported shapes to dress (default: the first 5)")->delimiter(',');
  sample->add_option("--between", options.between, "Two training textures: writes the interpolation between them")
      ->delimiter(',')->expected(2);
  sample->add_option("--interpolation-steps", options.interpolation_steps, "Textures on the interpolation strip")
      ->capture_default_str()->check(CLI::Range(2, 64));
  sample->add_option("--cell", options.cell, "Side in pixels of one view in the sheets")->capture_default_str()
      ->check(CLI::Range(16, 4096));

  for (CLI::App* command : {train, sample}) {
    command->add_option("--threads", threads, "CPU threads for LibTorch")->capture_default_str()->check(positive);
    command->add_option("--device", device, "cpu, cuda or cuda:N (the generator)")->capture_default_str();
  }
  CLI11_PARSE(app, argc, argv);

  auvnet::apps::messages_to_stderr();
  return auvnet::apps::run_reporting_errors([&] {
    torch::set_num_threads(threads);  // Debian's LibTorch starts with one thread
    const torch::Device on = auvnet::apps::parse_device(device);
    if (*sample) {
      const auto model = synth::load_texture_model(sample_model, on);
      synth::write_samples(*model, options, [](const std::string& line) { std::printf("%s\n", line.c_str()); });
      std::printf("wrote %d samples of the %s model into %s (open %s in a browser)\n", options.count,
                  model->kind().c_str(), options.out.c_str(), (options.out / "index.html").c_str());
      return 0;
    }
    const synth::TextureSet all = synth::read_texture_source(train_source, size, train_blur);
    const synth::TextureSet set = holdout.empty() ? all : synth::leave_out(all, holdout);
    std::printf("%zu textures of %d chart(s), %d x %d pixels each\n", set.names.size(), set.charts,
                static_cast<int>(set.images.size(3)), static_cast<int>(set.images.size(2)));
    if (kind == "linear") {
      const synth::MorphableModel model = synth::MorphableModel::fit(set, components);
      report_linear(model);
      model.save(model_file);
    } else {
      generator.device = on;
      auvnet::apps::ProgressBar bar(static_cast<size_t>(generator.steps));
      const auto model = synth::GeneratorModel::train(set, generator, [&](const synth::GeneratorProgress& p) {
        if (p.step % 50 == 0 || p.step == p.steps) {
          char line[160];
          std::snprintf(line, sizeof line, "step %d/%d  G %.3f  D %.3f  R1 %.3f  %.2f s/step", p.step, p.steps,
                        p.generator_loss, p.discriminator_loss, p.r1, p.seconds);
          bar.print(line);
        }
        bar.advance("step " + std::to_string(p.step));
      });
      bar.finish();
      model->save(model_file);
    }
    std::printf("wrote %s\n", model_file.c_str());
    return 0;
  });
}
