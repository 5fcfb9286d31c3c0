#include "run_training.h"

#include <fstream>
#include <nlohmann/json.hpp>

#include "auvnet/learn/chart_usage.h"
#include "auvnet/learn/error.h"
#include "auvnet/learn/io/preview.h"

namespace fs = std::filesystem;

namespace auvnet::learn {

namespace {

void append_log(const fs::path& log, const EpochReport& r) {
  const nlohmann::json line = {
      {"epoch", r.epoch}, {"stage", r.stage + 1}, {"color", r.color}, {"normal", r.normal}, {"xyz", r.xyz},
      {"smooth", r.smooth}, {"prior", r.prior}, {"fold", r.fold}, {"total", r.total},
      {"weights", {r.weights.color, r.weights.normal, r.weights.xyz, r.weights.smooth, r.weights.prior, r.weights.fold}},
      {"seconds", r.seconds}, {"sync_seconds", r.sync_seconds}};
  std::ofstream out(log, std::ios::app);
  out << line.dump() << "\n" << std::flush;
  // A full disk or a log that cannot be opened stops the fit: a run whose log misses epochs
  // could not be resumed or read back.
  if (!out) throw LearnError(log.string() + ": cannot append epoch " + std::to_string(r.epoch + 1) + "'s losses");
}

// Where the masker puts the points at the end of a stage, and a warning for a collapsed chart.
void report_charts(Trainer& trainer, int stage, const std::function<void(const std::string&)>& say) {
  const ChartUsage usage = chart_usage(trainer.model(), trainer.shapes());
  say("charts at the end of stage " + std::to_string(stage + 1) + ": " + format_shares(usage.learned) +
      (usage.prior.empty() ? "" : " of the points (prior: " + format_shares(usage.prior) + ")"));
  for (const std::string& line : chart_usage_warnings(usage)) {
    say("warning: " + line + "; its texture image will be nearly empty (a longer prior, min_prior_steps, or more "
        "shapes usually helps)");
  }
}

}  // namespace

FitResult train_run(Trainer& trainer, const LearnPreset& preset, const fs::path& run,
                    const std::vector<TrainingShape>& shown, const FitCallbacks& callbacks) {
  const int epochs = trainer.schedule().total_epochs();
  // In a data-parallel fit rank 0 alone writes (every rank holds the same parameters).
  auto checkpoint = [&] {
    if (trainer.writes_files()) trainer.save(checkpoint_file(run), {{"preset", preset.text}, {"preset_name", preset.name}});
  };
  TrainCallbacks loop;
  loop.should_stop = callbacks.should_stop;
  loop.on_step = [&](int step, int steps) {
    if (callbacks.on_step) callbacks.on_step(trainer.epoch(), epochs, step, steps);
  };
  loop.on_epoch = [&](const EpochReport& report) {
    if (trainer.writes_files()) {
      append_log(run / "losses.jsonl", report);
      if (!shown.empty()) write_previews(trainer.model(), shown, run / "previews", report.epoch + 1);
    }
    if ((report.epoch + 1) % trainer.options().checkpoint_every == 0) checkpoint();
    if (callbacks.on_epoch) callbacks.on_epoch(report);
    if (trainer.schedule().ends_stage(report.epoch) && callbacks.message) report_charts(trainer, report.stage, callbacks.message);
  };
  const bool finished = trainer.train(loop);
  checkpoint();
  return finished ? FitResult::finished : FitResult::stopped;
}

}  // namespace auvnet::learn
