#pragma once
// A dataset made by auv-preprocess (geometry layer) as the learner's tensors.
#include <filesystem>
#include <functional>
#include <vector>

#include "auvnet/learn/model_options.h"
#include "auvnet/learn/training_shape.h"

namespace auvnet::geometry {
struct ShapeRecord;
}

namespace auvnet::learn {

// One shape file's record (geometry/dataset.h) as tensors on the CPU.
TrainingShape to_training_shape(const geometry::ShapeRecord& record);

// Every shape of the dataset's manifest, on the CPU, in manifest (name) order.
// `progress(done, total)` after each shape. Throws LearnError naming the file on any problem.
std::vector<TrainingShape> load_training_set(const std::filesystem::path& dataset,
                                             const std::function<void(size_t, size_t)>& progress = {});

// Throws LearnError naming the dataset when its shapes do not fit the model: another voxel
// resolution, or prior targets for another number of charts.
void check_training_set(const std::vector<TrainingShape>& shapes, const ModelOptions& model,
                        const std::filesystem::path& dataset);

}  // namespace auvnet::learn
