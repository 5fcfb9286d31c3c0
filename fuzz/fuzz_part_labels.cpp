// Part-label files of the evaluation (lib/eval/src/part_labels.cpp): the JSON labels through
// read_part_labels, and the OBJ the face labels refer to through obj_face_centroids (our own
// small OBJ reader). The first byte picks which; the rest is the file.
#include "auvnet/eval/error.h"
#include "auvnet/eval/part_labels.h"
#include "fuzz_support.h"

using namespace auvnet;

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, size_t size) {
  if (size == 0) return 0;
  const std::string_view file = fuzz::as_text(data + 1, size - 1);
  try {
    if (data[0] % 2 == 0) {
      const eval::PartLabels labels = eval::read_part_labels(fuzz::write_scratch("parts.json", file));
      const int parts = static_cast<int>(labels.part_names.size());
      for (const Eigen::VectorXi* list : {&labels.face_labels, &labels.point_labels}) {
        if (list->size() > 0 && (list->minCoeff() < -1 || list->maxCoeff() >= parts)) {
          fuzz::broken_contract("a label outside -1 and the part names");
        }
      }
    } else {
      const Eigen::MatrixXd centroids = eval::obj_face_centroids(fuzz::write_scratch("model.obj", file));
      if (centroids.cols() != 3) fuzz::broken_contract("centroids that are not 3D");
    }
  } catch (const eval::EvalError&) {
  }
  return 0;
}
