#pragma once
// The whole 2D alignment experiment behind auv-align2d: load and warp the faces, train the
// alignment module, measure the alignment error E against the identity map's E_0 along the way,
// and write the figure, every image's aligned texture and a summary into an output folder.
#include <filesystem>
#include <functional>
#include <string>
#include <vector>

#include "auvnet/learn/align2d/align_trainer.h"
#include "auvnet/learn/io/align2d_faces.h"

namespace auvnet::learn::align2d {

struct ExperimentOptions {
  std::filesystem::path faces;  // the ORL folder
  std::filesystem::path out;    // gets figure.png, aligned/ and summary.json
  FaceSetOptions data;
  AlignNetOptions net;
  TrainOptions train;
  int error_every = 2;      // epochs between measurements of E (and always after the last)
  int psnr_pixels = 4096;   // random pixels per image for the final PSNR
  int figure_columns = 8;   // images shown, spread evenly over the set
  // Training stops early, before an epoch that would end past this many minutes from the start
  // (judged by the previous epoch's time), so that a run fits a time budget; 0: no budget.
  double minutes = 0;
};

struct ExperimentCallbacks {
  std::function<void(const std::string&)> message;
  std::function<void(int epoch, int epochs, int step, int steps)> on_step;
  // After every epoch; error is E when it was measured after this epoch, else negative.
  std::function<void(const EpochReport&, double error)> on_epoch;
};

struct ExperimentResult {
  int images = 0;
  int epochs = 0;       // trained (fewer than asked when the time budget ran out)
  double error = 0;     // E of the trained map
  double baseline = 0;  // E_0 of the identity map uv = H_i(c)
  double psnr = 0;      // dB, reconstruction
  double seconds = 0;   // wall time, loading to figure
  std::filesystem::path figure, summary;
  // OUT/aligned: one 1-channel PNG per image, its figure row (e) texture, named by
  // aligned_texture_name ("s1/1" -> s1-1.png); `aligned_files` in image order.
  std::filesystem::path aligned;
  std::vector<std::filesystem::path> aligned_files;
};

// Throws LearnError with the file and the problem.
ExperimentResult run_experiment(const ExperimentOptions& options, const ExperimentCallbacks& callbacks);

}  // namespace auvnet::learn::align2d
