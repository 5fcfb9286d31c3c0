#pragma once
// What auv-fit and the fit of new shapes share once their trainer is set up: train, and after
// each epoch log it to RUN/losses.jsonl, write its previews and, every checkpoint_every epochs
// and at the end, RUN/checkpoint.pt (with the preset's text, so it is complete on its own).
#include <filesystem>
#include <vector>

#include "auvnet/learn/io/fit.h"
#include "auvnet/learn/io/preset_file.h"

namespace auvnet::learn {

// The previews show `shown` (none when empty).
FitResult train_run(Trainer& trainer, const LearnPreset& preset, const std::filesystem::path& run,
                    const std::vector<TrainingShape>& shown, const FitCallbacks& callbacks);

}  // namespace auvnet::learn
