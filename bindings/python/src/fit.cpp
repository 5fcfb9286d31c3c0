// Training from Python, stopped by Ctrl-C as auv-fit is: the library's stop mechanism
// (FitCallbacks::should_stop, asked between steps) polls Python's signal handlers, so a SIGINT
// makes fit() write its checkpoint and then raise KeyboardInterrupt. The one translation unit of
// the module that includes LibTorch's headers (through fit.h).
#include <pybind11/stl.h>
#include <pybind11/stl/filesystem.h>

#include <thread>

#include "auvnet/learn/error.h"
#include "auvnet/learn/io/fit.h"
#include "auvnet/learn/io/preset_file.h"
#include "bindings.h"

namespace auvnet::python {

namespace fs = std::filesystem;
using namespace pybind11::literals;

int run_voxel_resolution(const fs::path& run) {
  return learn::load_learn_preset(learn::preset_copy(run).string()).model.voxel_resolution;
}

namespace {

// An epoch's figures as its line in RUN/losses.jsonl: epoch from 0, stage from 1, the weights in the
// order color, normal, xyz, smooth, prior, fold.
py::dict epoch_dict(const learn::EpochReport& r) {
  const learn::LossWeights& w = r.weights;
  return py::dict("epoch"_a = r.epoch, "stage"_a = r.stage + 1, "color"_a = r.color, "normal"_a = r.normal,
                  "xyz"_a = r.xyz, "smooth"_a = r.smooth, "prior"_a = r.prior, "fold"_a = r.fold, "total"_a = r.total,
                  "weights"_a = std::vector<double>{w.color, w.normal, w.xyz, w.smooth, w.prior, w.fold},
                  "seconds"_a = r.seconds, "sync_seconds"_a = r.sync_seconds);
}

std::string fit(const std::optional<fs::path>& dataset, const std::optional<std::string>& preset, const fs::path& out,
                double epochs_scale, std::uint64_t seed, bool resume, int threads, const std::string& device,
                const Callback& on_epoch, const Callback& on_step, const Callback& message) {
  learn::FitOptions options;
  if (dataset) options.dataset = *dataset;
  if (preset) options.preset = *preset;
  options.run = out;
  options.epochs_scale = epochs_scale;
  options.seed = seed;
  options.resume = resume;
  if (!resume && (!dataset || !preset)) {
    throw learn::LearnError("a new run needs a dataset and a preset (or resume=True to continue the run in " +
                            out.string() + ")");
  }
  options.device = torch::Device(device);
  if (options.device.is_cuda() && !torch::cuda::is_available()) {
    throw learn::LearnError("device " + device + ": this LibTorch has no usable CUDA");
  }
  // As auv-fit's --threads: Debian's LibTorch starts with one intra-op thread.
  torch::set_num_threads(threads > 0 ? threads : static_cast<int>(std::max(1u, std::thread::hardware_concurrency())));

  CallbackErrors errors;
  learn::FitCallbacks callbacks;
  callbacks.message = python_callback<const std::string&>(message, errors);
  callbacks.on_step = python_callback<int, int, int, int>(on_step, errors);
  if (on_epoch) {
    callbacks.on_epoch = [&](const learn::EpochReport& r) { errors.run([&] { (*on_epoch)(epoch_dict(r)); }); };
  }
  // Between steps: a failed callback, or a signal whose Python handler raises (Ctrl-C's
  // KeyboardInterrupt), stops the run; fit writes the checkpoint before it returns.
  callbacks.should_stop = [&] {
    errors.run([] {
      if (PyErr_CheckSignals() != 0) throw py::error_already_set();
    });
    return errors.failed();
  };
  learn::FitResult result;
  {
    py::gil_scoped_release release;
    result = learn::fit(options, callbacks);
  }
  errors.rethrow();
  return result == learn::FitResult::finished ? "finished" : "stopped";
}

}  // namespace

void bind_fit(py::module_& m) {
  m.def("fit", &fit, "dataset"_a, "preset"_a, "out"_a, py::kw_only(), "epochs_scale"_a = 1.0, "seed"_a = 0,
        "resume"_a = false, "threads"_a = 0, "device"_a = "cpu", "on_epoch"_a = py::none(), "on_step"_a = py::none(),
        "message"_a = py::none(),
        "Trains AUV-Net on a dataset with a preset's multi-stage schedule into the run folder `out`, as auv-fit does "
        "(RUN/checkpoint.pt, losses.jsonl, previews/, preset.toml). `epochs_scale` multiplies every stage's epochs; "
        "`threads`: LibTorch's CPU threads (0: all cores). `on_epoch(report)` gets each epoch's losses as a dict "
        "with the keys of losses.jsonl, `on_step(epoch, epochs, step, steps)` each step, `message(text)` the "
        "run's notes. resume=True (dataset and preset may be None) continues the run in `out` exactly where it "
        "stopped. Ctrl-C (or an exception in a callback) stops the run between steps: the checkpoint is written, "
        "then the KeyboardInterrupt (or the callback's exception) is raised. Returns 'finished'. Raises LearnError "
        "for a bad dataset, preset or run folder.");
}

}  // namespace auvnet::python
