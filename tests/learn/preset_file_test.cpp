#include "auvnet/learn/io/preset_file.h"

#include <gtest/gtest.h>

#include <cstdlib>
#include <fstream>
#include <string>
#include <vector>

#include "auvnet/geometry/dataset_preset.h"
#include "auvnet/geometry/prior.h"
#include "auvnet/learn/error.h"
#include "auvnet/learn/precision.h"

namespace learn = auvnet::learn;
namespace fs = std::filesystem;

namespace {

const char* kValid = R"(
[dataset]
up = "+y"
front = "+x"
prior = "shapenet-cars"

[model]
generators = [{ width = 64, bases = 8 }, { width = 32, bases = 4 }]

[training]
learning_rate = 1e-3

[[stages]]
epochs = 3
weights = { color = 1, normal = 0.1, xyz = 10, smooth = 10, prior = 1 }
prior_epochs = 1
)";

// The message of the LearnError that parsing `text` throws, or "" when it parses.
std::string error_of(const std::string& text) {
  try {
    learn::parse_learn_preset(text, "test.toml");
  } catch (const learn::LearnError& e) {
    return e.what();
  }
  return "";
}

std::string replaced(std::string text, const std::string& from, const std::string& to) {
  return text.replace(text.find(from), from.size(), to);
}

}  // namespace

TEST(PresetFile, ReadsEveryTable) {
  const learn::LearnPreset p = learn::parse_learn_preset(kValid, "test.toml");
  EXPECT_EQ(p.prior, "shapenet-cars");
  EXPECT_EQ(p.model.generators[1].width, 32);
  EXPECT_EQ(p.model.uv_mapper_width, 1024);  // not given: the reference size
  EXPECT_DOUBLE_EQ(p.training.learning_rate, 1e-3);
  EXPECT_EQ(p.training.precision, learn::Precision::fp32);  // not given
  EXPECT_EQ(learn::parse_learn_preset(replaced(kValid, "[training]", "[training]\nprecision = \"bf16\""), "test.toml")
                .training.precision,
            learn::Precision::bf16);
  ASSERT_EQ(p.schedule.stages.size(), 1u);
  EXPECT_EQ(p.schedule.stages[0].prior_epochs, 1);
  EXPECT_DOUBLE_EQ(p.schedule.stages[0].weights.xyz, 10);
  EXPECT_EQ(p.model.generator_octaves, 0);  // not given: uv alone, as the paper
  EXPECT_EQ(p.schedule.stages[0].bands, 1);
  const std::string banded_text = replaced(replaced(kValid, "[model]", "[model]\ngenerator_octaves = 6"),
                                           "prior_epochs = 1", "prior_epochs = 1\nbands = 0.5");
  const learn::LearnPreset banded = learn::parse_learn_preset(banded_text, "test.toml");
  EXPECT_EQ(banded.model.generator_octaves, 6);
  EXPECT_DOUBLE_EQ(banded.schedule.stages[0].bands, 0.5);
}

// "auto" is bf16 exactly where the CPU multiplies bf16 in hardware, as the kernel reports it.
TEST(PresetFile, AutoPrecisionIsBf16WhereTheCpuHasIt) {
  std::ifstream cpuinfo("/proc/cpuinfo");
  if (!cpuinfo) GTEST_SKIP() << "no /proc/cpuinfo to compare with";
  bool flag = false;
  for (std::string word; cpuinfo >> word;) flag = flag || word == "avx512_bf16";
  EXPECT_EQ(learn::cpu_has_bf16(), flag);
  const learn::Precision expected = flag ? learn::Precision::bf16 : learn::Precision::fp32;
  EXPECT_EQ(learn::parse_learn_preset(replaced(kValid, "[training]", "[training]\nprecision = \"auto\""), "test.toml")
                .training.precision,
            expected);
  EXPECT_EQ(learn::load_learn_preset("cpu-cars").training.precision, expected);  // the README's default
}

TEST(PresetFile, WrongKeysAndValuesAreNamed) {
  const std::pair<std::string, std::string> cases[] = {
      {replaced(kValid, "learning_rate", "learning_rat"), "'learning_rat'"},
      {replaced(kValid, "1e-3", "\"fast\""), "'learning_rate'"},
      {replaced(kValid, "width = 64", "width = -64"), "'width'"},
      {replaced(kValid, "[model]", "[model]\nmasker = \"three\""), "'masker'"},
      {replaced(kValid, "prior = 1 }", "prior = 1, shine = 2 }"), "'shine'"},
      {replaced(kValid, "epochs = 3", "epochs = 0"), "'epochs'"},
      {replaced(kValid, "[training]", "[traning]"), "'traning'"},
      {replaced(kValid, "[training]", "[training]\nprecision = \"fp8\""), "expected fp32, bf16, fp16 or auto"},
      {replaced(kValid, "[[stages]]", "[[stage]]"), "'stage'"},
      {replaced(kValid, "[model]", "[model]\ngenerator_octaves = 17"), "generator_octaves must be 0 to 16"},
      {replaced(kValid, "prior_epochs = 1", "prior_epochs = 1\nbands = 2"), "bands must be 0 to 1"},
      {replaced(kValid, "[{ width = 64, bases = 8 }, ", "["), "2 generators"},
      {"[model\n", "test.toml:1"}};
  for (const auto& [text, expected] : cases) {
    const std::string message = error_of(text);
    EXPECT_NE(message.find("test.toml"), std::string::npos) << message;
    EXPECT_NE(message.find(expected), std::string::npos) << "expected " << expected << " in: " << message;
  }
}

TEST(PresetFile, EveryShippedPresetLoadsAndFitsItsPrior) {
  int presets = 0;
  for (const auto& entry : fs::directory_iterator(AUVNET_SOURCE_CONFIG_DIR)) {
    if (entry.path().extension() != ".toml") continue;
    ++presets;
    const learn::LearnPreset p = learn::load_learn_preset(entry.path().string());
    ASSERT_FALSE(p.prior.empty()) << entry.path();
    EXPECT_EQ(auvnet::geometry::find_prior(p.prior).charts, p.model.charts()) << entry.path();
  }
  EXPECT_GE(presets, 8);
  const learn::LearnPreset chairs = learn::load_learn_preset("shapenet-chairs");
  EXPECT_EQ(chairs.model.masker, learn::MaskerKind::chair);
  EXPECT_EQ(chairs.schedule.total_epochs(), 200);
  EXPECT_EQ(learn::load_learn_preset("turbosquid-cars").schedule.stages[0].prior_epochs, 10);
  const learn::LearnPreset cars = learn::load_learn_preset("cpu-cars");
  EXPECT_EQ(cars.prior, "cars-sides");
  EXPECT_EQ(cars.model.charts(), 2);
  // The chairs' default: the paper's chair model and prior, a prior long enough for the chair
  // masker to learn the seat band (docs/results.md, chairs), no frequency bands (they blurred legs).
  const learn::LearnPreset cpu_chairs = learn::load_learn_preset("cpu-chairs");
  EXPECT_EQ(cpu_chairs.prior, "shapenet-chairs");
  EXPECT_EQ(cpu_chairs.model.masker, learn::MaskerKind::chair);
  EXPECT_EQ(cpu_chairs.training.min_prior_steps, 800);
  EXPECT_EQ(cpu_chairs.model.generator_octaves, 0);
  EXPECT_EQ(cpu_chairs.schedule.stages[0].prior_epochs, 20);
  EXPECT_GT(cpu_chairs.schedule.stages.back().weights.prior, 0);  // the anchor
}

// The tools built in this tree read the source tree's presets (an installed library reads those of
// its prefix instead: tests/consumer); $AUVNET_CONFIG_DIR goes before both.
TEST(PresetFile, BuildTreeSearchesTheSourceTreeAndTheEnvironmentFirst) {
  const fs::path source = fs::weakly_canonical(AUVNET_SOURCE_CONFIG_DIR);
  if (std::getenv("AUVNET_CONFIG_DIR") != nullptr) GTEST_SKIP() << "AUVNET_CONFIG_DIR is set";
  const std::vector<fs::path> folders = auvnet::geometry::preset_search_path();
  ASSERT_FALSE(folders.empty());
  EXPECT_EQ(fs::weakly_canonical(folders.front()), source);
  EXPECT_EQ(fs::weakly_canonical(learn::load_learn_preset("cpu-cars").file).parent_path(), source);

  const fs::path own = fs::temp_directory_path() / "auvnet_preset_search_test";
  fs::create_directories(own);
  fs::copy_file(source / "cpu-cars.toml", own / "cpu-cars.toml", fs::copy_options::overwrite_existing);
  setenv("AUVNET_CONFIG_DIR", own.c_str(), 1);
  const fs::path found = learn::load_learn_preset("cpu-cars").file;
  unsetenv("AUVNET_CONFIG_DIR");
  fs::remove_all(own);
  EXPECT_EQ(found, own / "cpu-cars.toml");
}
