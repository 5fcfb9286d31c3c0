#pragma once
// Preview images of a training run (like the paper's Fig. 2 and 3): what each chart's generator
// paints on a regular UV grid, and where the shapes' points land in UV.
#include <filesystem>
#include <vector>

#include "auvnet/learn/auv_net.h"
#include "auvnet/learn/training_shape.h"

namespace auvnet::learn {

// For every chart k writes `folder`/epoch-NNNN-chart-K.png (atomically). One column per shape of
// `shapes`; rows: the generator's colour, normal and xyz images for that shape's coefficients,
// then the shape's points of chart k drawn at their UV in their own colours. All panels share
// one UV window (the span of the shown points), so a part in the same place in every column is
// a part the charts align. `cell` is the side of one panel in pixels.
void write_previews(AuvNet& model, const std::vector<TrainingShape>& shapes, const std::filesystem::path& folder,
                    int epoch, int cell = 128);

}  // namespace auvnet::learn
