#pragma once
// One shape from mesh file to dataset file: load, simplify (optional), normalise, sample, voxelise, neighbours, prior,
// write. The batch runner (preprocess_batch.h) runs this over a collection.
#include <cstdint>
#include <filesystem>
#include <functional>
#include <string>

#include "auvnet/geometry/frame.h"
#include "auvnet/geometry/shape_sources.h"

namespace auvnet::geometry {

struct PreprocessSettings {
  Frame source;                  // the axes of the input files
  Frame target;                  // the frame the preset's learner expects
  int points = 100000;           // surface samples per shape
  int voxel_resolution = 64;
  float neighbour_radius = 0.02f;  // sigma of the smoothness loss, in the normalised frame
  int neighbours_per_point = 16;
  std::uint64_t seed = 0;
  std::string prior;             // empty: no prior targets stored
  std::filesystem::path texture; // texture for materials that name none
  int simplify_faces = 0;        // > 0: wrap, simplify to this many faces and bake (simplify_and_bake.h)

  // Everything that changes a shape's file, as JSON; stored in each file so a re-run with other
  // settings redoes the shape instead of keeping a stale one. Throws GeometryError when invalid.
  std::string to_json() const;
  // The settings to_json wrote (a dataset's shapes store them): to preprocess a new shape like
  // the dataset's. Throws GeometryError when the text is not such a record.
  static PreprocessSettings from_json(const std::string& text);
};

// Seconds spent in each stage of one shape.
struct StageTimes {
  double load = 0, simplify = 0, sample = 0, voxelise = 0, neighbours = 0, prior = 0, write = 0;
  double total() const { return load + simplify + sample + voxelise + neighbours + prior + write; }
  StageTimes& operator+=(const StageTimes& o) {
    load += o.load, simplify += o.simplify, sample += o.sample, voxelise += o.voxelise;
    neighbours += o.neighbours, prior += o.prior, write += o.write;
    return *this;
  }
  StageTimes operator/(double d) const {
    StageTimes t = *this;  // field by field, not by position
    t.load /= d, t.simplify /= d, t.sample /= d, t.voxelise /= d, t.neighbours /= d, t.prior /= d, t.write /= d;
    return t;
  }
};

// Processes one shape into shape_file(dataset, source.name). Recoverable problems (a missing
// texture) go to `warn`; anything else throws GeometryError naming the file and the reason, and
// leaves no file behind.
StageTimes preprocess_shape(const ShapeSource& source, const std::filesystem::path& dataset,
                            const PreprocessSettings& settings,
                            const std::function<void(const std::string&)>& warn);

}  // namespace auvnet::geometry
