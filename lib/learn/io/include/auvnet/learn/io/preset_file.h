#pragma once
// A whole preset file (data/configs/NAME.toml): [dataset] (the geometry layer's), [model],
// [training] and [[stages]] (the learner's). Every key is checked: an unknown key or a value of the
// wrong type or range is an error naming the file, the table and the key.
#include <filesystem>
#include <string>

#include "auvnet/learn/model_options.h"
#include "auvnet/learn/schedule.h"
#include "auvnet/learn/trainer.h"

namespace auvnet::learn {

struct LearnPreset {
  std::string name;
  std::filesystem::path file;
  std::string text;         // the file as read, copied into runs
  std::string prior;        // [dataset] prior, "" for none
  ModelOptions model;       // [model]; missing keys keep the reference sizes
  TrainingOptions training; // [training]
  Schedule schedule;        // [[stages]], required
};

// By name (searched like the dataset presets) or by .toml path. Throws LearnError.
LearnPreset load_learn_preset(const std::string& name_or_path);

// The same from text already read (a run's copy); `file` names it in errors.
LearnPreset parse_learn_preset(const std::string& text, const std::filesystem::path& file);

}  // namespace auvnet::learn
