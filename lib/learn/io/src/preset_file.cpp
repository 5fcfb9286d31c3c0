#include "auvnet/learn/io/preset_file.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <toml++/toml.h>
#include <vector>

#include "auvnet/geometry/dataset_preset.h"
#include "auvnet/geometry/error.h"
#include "auvnet/learn/error.h"
#include "text_file.h"

namespace fs = std::filesystem;

namespace auvnet::learn {

namespace {

// Reads the keys of one table, refusing any it does not know.
class TableReader {
 public:
  static constexpr int64_t kLargest = std::numeric_limits<int>::max();

  TableReader(const toml::table& table, std::string where, const fs::path& file)
      : table_(table), where_(std::move(where)), file_(file) {}

  // Checks that every key present is one of `known`.
  void allow(std::initializer_list<const char*> known) const {
    for (const auto& [key, value] : table_) {
      if (std::none_of(known.begin(), known.end(), [&](const char* k) { return key.str() == k; })) {
        std::string list;
        for (const char* k : known) list += (list.empty() ? "" : ", ") + std::string(k);
        fail("unknown key '" + std::string(key.str()) + "' (known: " + list + ")");
      }
    }
  }

  void integer(const char* key, int& out, int minimum) const {
    if (const toml::node* node = table_.get(key)) {
      if (!node->is_integer()) fail("'" + std::string(key) + "' must be an integer");
      const int64_t value = node->as_integer()->get();
      if (value < minimum) fail("'" + std::string(key) + "' must be at least " + std::to_string(minimum));
      // TOML integers are 64-bit; a larger value would wrap (4294967297 epochs would run 1).
      if (value > kLargest) fail("'" + std::string(key) + "' must be at most " + std::to_string(kLargest));
      out = static_cast<int>(value);
    }
  }

  void number(const char* key, double& out) const {
    if (const toml::node* node = table_.get(key)) {
      if (!node->is_number()) fail("'" + std::string(key) + "' must be a number");
      out = node->is_integer() ? static_cast<double>(node->as_integer()->get()) : node->as_floating_point()->get();
      if (!(out >= 0) || !std::isfinite(out)) fail("'" + std::string(key) + "' must be a finite number, not negative");
    }
  }

  void text(const char* key, std::string& out) const {
    if (const toml::node* node = table_.get(key)) {
      if (!node->is_string()) fail("'" + std::string(key) + "' must be a string");
      out = node->as_string()->get();
    }
  }

  void integers(const char* key, std::vector<int>& out) const {
    const toml::node* node = table_.get(key);
    if (node == nullptr) return;
    const toml::array* array = node->as_array();
    if (array == nullptr) fail("'" + std::string(key) + "' must be an array of integers");
    out.clear();
    for (const toml::node& item : *array) {
      if (!item.is_integer() || item.as_integer()->get() < 1 || item.as_integer()->get() > kLargest) {
        fail("'" + std::string(key) + "' must hold integers from 1 to " + std::to_string(kLargest));
      }
      out.push_back(static_cast<int>(item.as_integer()->get()));
    }
  }

  const toml::table* table(const char* key) const {
    const toml::node* node = table_.get(key);
    if (node == nullptr) return nullptr;
    if (!node->is_table()) fail("'" + std::string(key) + "' must be a table");
    return node->as_table();
  }

  const toml::array* array(const char* key) const {
    const toml::node* node = table_.get(key);
    if (node == nullptr) return nullptr;
    if (!node->is_array()) fail("'" + std::string(key) + "' must be an array");
    return node->as_array();
  }

  [[noreturn]] void fail(const std::string& what) const { throw LearnError(file_.string() + ": " + where_ + ": " + what); }
  const fs::path& file() const { return file_; }

 private:
  const toml::table& table_;
  std::string where_;
  const fs::path& file_;
};

const toml::table& as_table(const toml::node& node, const std::string& where, const fs::path& file) {
  if (!node.is_table()) throw LearnError(file.string() + ": " + where + " must be a table");
  return *node.as_table();
}

void read_model(const TableReader& t, ModelOptions& m) {
  t.allow({"voxel_resolution", "encoder_channels", "encoder_features", "shape_code", "uv_mapper_width",
           "uv_mapper_layers", "masker", "masker_width", "masker_layers", "generators", "generator_octaves"});
  t.integer("voxel_resolution", m.voxel_resolution, 1);
  t.integers("encoder_channels", m.encoder_channels);
  t.integer("encoder_features", m.encoder_features, 1);
  t.integer("shape_code", m.shape_code, 1);
  t.integer("uv_mapper_width", m.uv_mapper_width, 1);
  t.integer("uv_mapper_layers", m.uv_mapper_layers, 1);
  t.integer("masker_width", m.masker_width, 1);
  t.integer("masker_layers", m.masker_layers, 1);
  t.integer("generator_octaves", m.generator_octaves, 0);
  std::string masker = masker_name(m.masker);
  t.text("masker", masker);
  if (!masker_from_name(masker, &m.masker)) t.fail("'masker' must be \"two-charts\", \"chair\" or \"softmax\"");
  if (const toml::array* generators = t.array("generators")) {
    m.generators.clear();
    for (size_t i = 0; i < generators->size(); ++i) {
      const std::string where = "[model] generators[" + std::to_string(i) + "]";
      const TableReader g(as_table(*generators->get(i), where, t.file()), where, t.file());
      g.allow({"width", "bases"});
      GeneratorOptions options;
      g.integer("width", options.width, 1);
      g.integer("bases", options.bases, 1);
      m.generators.push_back(options);
    }
  }
  try {
    m.validate();
  } catch (const LearnError& e) {
    t.fail(e.what());
  }
}

void read_training(const TableReader& t, TrainingOptions& o) {
  t.allow({"learning_rate", "points_per_step", "smoothness_anchors", "neighbours_per_anchor", "checkpoint_every",
           "precision", "min_prior_steps"});
  t.number("learning_rate", o.learning_rate);
  t.integer("points_per_step", o.batch.points, 1);
  t.integer("smoothness_anchors", o.batch.anchors, 0);
  t.integer("neighbours_per_anchor", o.batch.neighbours_per_anchor, 0);
  t.integer("checkpoint_every", o.checkpoint_every, 1);
  t.integer("min_prior_steps", o.min_prior_steps, 0);
  std::string precision = precision_name(o.precision);
  t.text("precision", precision);
  try {
    o.precision = parse_precision(precision);
  } catch (const LearnError& e) {
    t.fail(e.what());
  }
}

Stage read_stage(const TableReader& t) {
  t.allow({"epochs", "weights", "prior_epochs", "bands"});
  Stage stage;
  t.integer("epochs", stage.epochs, 1);
  t.integer("prior_epochs", stage.prior_epochs, 0);
  t.number("bands", stage.bands);
  const toml::table* weights = t.table("weights");
  if (weights == nullptr) t.fail("needs 'weights'");
  const TableReader w(*weights, "weights", t.file());
  w.allow({"color", "normal", "xyz", "smooth", "prior", "fold"});
  w.number("color", stage.weights.color);
  w.number("normal", stage.weights.normal);
  w.number("xyz", stage.weights.xyz);
  w.number("smooth", stage.weights.smooth);
  w.number("prior", stage.weights.prior);
  w.number("fold", stage.weights.fold);
  return stage;
}

}  // namespace

LearnPreset parse_learn_preset(const std::string& text, const fs::path& file) {
  toml::table root;
  try {
    root = toml::parse(text, file.string());
  } catch (const toml::parse_error& e) {
    throw LearnError(file.string() + ":" + std::to_string(e.source().begin.line) + ": " + std::string(e.description()));
  }
  const TableReader top(root, "top level", file);
  top.allow({"dataset", "model", "training", "stages"});
  LearnPreset preset;
  preset.name = file.stem().string();
  preset.file = file;
  preset.text = text;
  if (const toml::table* dataset = top.table("dataset")) TableReader(*dataset, "[dataset]", file).text("prior", preset.prior);
  if (const toml::table* model = top.table("model")) read_model(TableReader(*model, "[model]", file), preset.model);
  if (const toml::table* training = top.table("training")) read_training(TableReader(*training, "[training]", file), preset.training);
  const toml::array* stages = top.array("stages");
  if (stages == nullptr || stages->empty()) top.fail("needs at least one [[stages]] table");
  for (size_t i = 0; i < stages->size(); ++i) {
    const std::string where = "[[stages]] #" + std::to_string(i + 1);
    preset.schedule.stages.push_back(read_stage(TableReader(as_table(*stages->get(i), where, file), where, file)));
  }
  try {
    preset.schedule.validate();
  } catch (const LearnError& e) {
    top.fail(e.what());
  }
  return preset;
}

LearnPreset load_learn_preset(const std::string& name_or_path) {
  fs::path file;
  try {
    file = geometry::locate_preset(name_or_path);
    geometry::load_dataset_preset(file.string());  // checks [dataset] (axes, prior name, keys)
  } catch (const geometry::GeometryError& e) {
    throw LearnError(e.what());
  }
  return parse_learn_preset(read_text(file), file);
}

}  // namespace auvnet::learn
