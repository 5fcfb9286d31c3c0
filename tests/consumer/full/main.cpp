// Uses the installed package from the preset files up to the evaluation: loads a shipped preset by
// name (it must come from the install prefix given on the command line, not from a source tree),
// runs the learner's UV mapper at that preset's sizes on a few points, and scores a labelling.
#include <cstdio>
#include <exception>
#include <string>

#include <torch/torch.h>

#include "auvnet/eval/iou.h"
#include "auvnet/learn/io/preset_file.h"
#include "auvnet/learn/uv_mapper.h"

int main(int argc, char** argv) {
  if (argc != 2) {
    std::fprintf(stderr, "usage: consumer INSTALL_PREFIX\n");
    return 2;
  }
  try {
    const auvnet::learn::LearnPreset preset = auvnet::learn::load_learn_preset("cpu-cars");
    const std::string file = preset.file.string();
    std::printf("preset %s from %s\n", preset.name.c_str(), file.c_str());
    if (file.rfind(argv[1], 0) != 0) {
      std::fprintf(stderr, "the installed library read a preset outside its prefix %s\n", argv[1]);
      return 1;
    }

    torch::manual_seed(1);
    auvnet::learn::UvMapper mapper(preset.model);
    const torch::Tensor uv = mapper->forward(torch::rand({5, 3}), torch::rand({preset.model.shape_code}));
    std::printf("uv %ld x %ld\n", static_cast<long>(uv.size(0)), static_cast<long>(uv.size(1)));

    Eigen::VectorXi truth(4), predicted(4);
    truth << 0, 0, 1, 1;
    predicted << 0, 1, 1, 1;
    const double mean = auvnet::eval::part_iou(truth, predicted, 2).mean;  // (1/2 + 2/3) / 2
    std::printf("mean IoU %.4f\n", mean);
    return uv.size(0) == 5 && uv.size(1) == 2 && mean > 0.58 && mean < 0.59 ? 0 : 1;
  } catch (const std::exception& e) {
    std::fprintf(stderr, "%s\n", e.what());
    return 1;
  }
}
