#include "auvnet/synth/synth_job.h"

#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>

#include <algorithm>
#include <cstdio>

#include "auvnet/geometry/atomic_file.h"
#include "auvnet/geometry/error.h"
#include "auvnet/geometry/export.h"
#include "auvnet/synth/error.h"
#include "auvnet/texture/error.h"
#include "auvnet/texture/render.h"
#include "auvnet/texture/results_page.h"
#include "auvnet/texture/transfer.h"

namespace fs = std::filesystem;

namespace auvnet::synth {

namespace {

// The lower layers' errors, as this layer's: the message already names the file.
template <typename Action>
auto job_rethrowing(Action&& action) {
  try {
    return action();
  } catch (const texture::TextureError& e) {
    throw SynthError(e.what());
  } catch (const geometry::GeometryError& e) {
    throw SynthError(e.what());
  }
}

void job_write_png(const fs::path& file, const cv::Mat& image) {
  std::vector<unsigned char> png;
  cv::imencode(".png", image, png);
  job_rethrowing([&] { geometry::write_text_atomically(file, std::string(png.begin(), png.end())); });
}

// A texture (stitched charts, BGR) scaled to `height` rows, for the sheets.
cv::Mat job_texture_cell(const torch::Tensor& texture, int height) {
  const cv::Mat image = to_bgr_image(texture);
  cv::Mat cell;
  cv::resize(image, cell, cv::Size(height * image.cols / image.rows, height), 0, 0, cv::INTER_AREA);
  return cell;
}

// The view of every rendered shape: from the front left, above, as auv-transfer's sheet.
cv::Mat job_render(const geometry::Mesh& mesh, int width, int height) {
  return texture::render_preview(mesh, Eigen::Vector3d(1.0, 0.55, 1.1), Eigen::Vector3d::UnitY(), width, height);
}

std::string job_sample_name(int k) {
  char name[32];
  std::snprintf(name, sizeof name, "sample-%02d", k);
  return name;
}

// The chart index K of an exported material's image name chart-K.png, or -1.
int job_chart_of(const fs::path& image) {
  const std::string stem = image.stem().string();
  if (stem.rfind("chart-", 0) != 0) return -1;
  try {
    return std::stoi(stem.substr(6));
  } catch (const std::exception&) {
    return -1;
  }
}

}  // namespace

TextureSet read_texture_source(const TextureSource& source, int chart_size, double blur_sigma) {
  if (source.exports.empty() == source.images.empty()) {
    throw SynthError("give the training textures as one folder: an auv-export output or a folder of aligned images");
  }
  return source.exports.empty() ? read_image_folder(source.images, chart_size, blur_sigma)
                                : read_exported_textures(source.exports, chart_size, blur_sigma);
}

TextureSet leave_out(const TextureSet& set, const std::vector<std::string>& names) {
  std::vector<int64_t> kept;
  for (const std::string& name : names) {
    if (std::find(set.names.begin(), set.names.end(), name) == set.names.end()) {
      throw SynthError("--holdout: no training texture named " + name);
    }
  }
  TextureSet rest = set;
  rest.names.clear();
  for (size_t i = 0; i < set.names.size(); ++i) {
    if (std::find(names.begin(), names.end(), set.names[i]) != names.end()) continue;
    kept.push_back(static_cast<int64_t>(i));
    rest.names.push_back(set.names[i]);
  }
  if (kept.size() < 2) throw SynthError("--holdout leaves fewer than 2 textures to train on");
  rest.images = set.images.index_select(0, torch::tensor(kept, torch::kInt64));
  return rest;
}

geometry::Mesh dress_shape(const fs::path& exports, const std::string& shape, const torch::Tensor& texture,
                           const TextureModel& model) {
  geometry::Mesh mesh = job_rethrowing([&] { return texture::transfer(exports, shape, shape); });
  const std::vector<cv::Mat> charts = split_charts(texture, model.charts(), model.chart_size());
  for (geometry::Material& material : mesh.materials) {
    const int k = job_chart_of(material.texture_path);
    if (k < 0 || k >= static_cast<int>(charts.size())) {
      throw SynthError((exports / shape / "model.obj").string() + ": its material " + material.name + " (" +
                       material.texture_path.filename().string() + ") is not one of the model's " +
                       std::to_string(charts.size()) + " charts");
    }
    // The sample's colours at the export's resolution; the shape's own alpha says where it has surface.
    cv::Mat bgr, rgb;
    cv::resize(charts[k], bgr, material.texture.size(), 0, 0, cv::INTER_CUBIC);
    cv::cvtColor(bgr, rgb, cv::COLOR_BGR2RGB);
    std::vector<cv::Mat> channels;
    cv::split(rgb, channels);
    cv::Mat alpha;
    cv::extractChannel(material.texture, alpha, 3);
    channels.push_back(alpha);
    cv::merge(channels, material.texture);
    material.name = shape + "-" + material.texture_path.stem().string();
  }
  return mesh;
}

void write_samples(const TextureModel& model, const SampleOptions& options,
                   const std::function<void(const std::string&)>& message) {
  if (options.count < 1) throw SynthError("--count must be at least 1");
  if (!options.between.empty() && options.between.size() != 2) {
    throw SynthError("--between takes two training textures, not " + std::to_string(options.between.size()));
  }
  const bool dress = !options.source.exports.empty();
  std::vector<std::string> shapes = options.shapes;
  if (dress) {
    const std::vector<std::string> exported = job_rethrowing([&] { return texture::exported_shapes(options.source.exports); });
    if (shapes.empty()) shapes.assign(exported.begin(), exported.begin() + std::min<size_t>(5, exported.size()));
    job_rethrowing([&] { texture::check_exported(options.source.exports, shapes, "--shapes"); });
  }
  // The interpolation's ends, checked before anything is written.
  torch::Tensor ends;
  if (!options.between.empty()) {
    const TextureSet set = read_texture_source(options.source, model.chart_size(), options.blur_sigma);
    std::vector<torch::Tensor> picked;
    for (const std::string& name : options.between) {
      const auto found = std::find(set.names.begin(), set.names.end(), name);
      if (found == set.names.end()) throw SynthError("--between: no training texture named " + name);
      picked.push_back(set.images[found - set.names.begin()]);
    }
    ends = torch::stack(picked);
  }

  const torch::Tensor samples = model.sample(options.count, options.seed);
  std::vector<std::vector<cv::Mat>> rows(dress ? shapes.size() : 1);
  std::vector<std::string> columns;
  for (int k = 0; k < options.count; ++k) {
    const std::string name = job_sample_name(k);
    columns.push_back(name);
    job_write_png(options.out / "textures" / (name + ".png"), to_bgr_image(samples[k]));
    if (!dress) {
      rows[0].push_back(job_texture_cell(samples[k], options.cell));
      continue;
    }
    for (size_t s = 0; s < shapes.size(); ++s) {
      const geometry::Mesh mesh = dress_shape(options.source.exports, shapes[s], samples[k], model);
      job_rethrowing([&] {
        geometry::write_atomically(options.out / shapes[s] / name, [&](const fs::path& partial) {
          fs::create_directories(partial);
          geometry::write_obj(partial / "model.obj", mesh);
          geometry::write_glb(partial / "model.glb", mesh);
        });
      });
      rows[s].push_back(job_render(mesh, options.cell, options.cell));
    }
    message("sample " + std::to_string(k + 1) + "/" + std::to_string(options.count) + " written" +
            (dress ? " on " + std::to_string(shapes.size()) + " shapes" : ""));
  }
  job_write_png(options.out / "sheet.png",
                job_rethrowing([&] { return texture::contact_sheet(rows, dress ? shapes : std::vector<std::string>{}, columns); }));

  if (ends.defined()) {
    const torch::Tensor path = model.interpolate(ends[0], ends[1], options.interpolation_steps);
    // Row 0 the textures; row 1 the first shape wearing them, each view as wide as its texture.
    std::vector<std::vector<cv::Mat>> strip(dress ? 2 : 1);
    for (int t = 0; t < path.size(0); ++t) {
      strip[0].push_back(job_texture_cell(path[t], options.cell));
      if (dress) {
        const geometry::Mesh mesh = dress_shape(options.source.exports, shapes[0], path[t], model);
        strip[1].push_back(job_render(mesh, strip[0].back().cols, options.cell));
      }
    }
    const cv::Mat sheet = job_rethrowing([&] { return texture::contact_sheet(strip, {}, {}); });
    job_write_png(options.out / "interpolation.png", sheet);
    message("interpolation from " + options.between[0] + " to " + options.between[1] + " written");
  }

  // The page: every sample turnable on the first shape (each GLB is embedded, so not all shapes),
  // then the sheets.
  texture::ResultsPage page;
  page.title = "auv-synth: " + std::to_string(options.count) + " sampled textures (" + model.kind() + " model)";
  page.exports = options.out;
  if (dress) {
    for (const std::string& column : columns) page.shapes.push_back(shapes[0] + "/" + column);
  }
  page.images.push_back({"sheet.png: " + std::string(dress ? "rows: shapes, columns: samples" : "the samples"),
                         options.out / "sheet.png"});
  if (ends.defined()) page.images.push_back({"interpolation.png: " + options.between[0] + " to " + options.between[1],
                                             options.out / "interpolation.png"});
  job_rethrowing([&] { texture::write_results_page(options.out / "index.html", page); });
}

}  // namespace auvnet::synth
