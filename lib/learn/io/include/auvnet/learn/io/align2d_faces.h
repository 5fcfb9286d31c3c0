#pragma once
// The data of the 2D alignment experiment: gray face photographs (the ORL set: s1..s40/1..10.pgm),
// each scaled onto the middle of an S x S canvas and warped by its own seeded random perspective
// map, with the map kept.
#include <cstdint>
#include <filesystem>
#include <opencv2/core.hpp>
#include <string>
#include <torch/torch.h>
#include <vector>

#include "auvnet/learn/io/align2d_warp.h"

namespace auvnet::learn::align2d {

struct FaceSetOptions {
  int side = 128;             // S, the canvas
  double face_height = 0.8;   // of the canvas side; the photograph keeps its aspect ratio
  double jitter = 0.12;       // corner jitter of the warps, as a fraction of the side
  int grid = 16;              // canonical points: grid x grid over the face region
  double inset = 0.1;         // the face region: the photograph less this fraction on each side
  int limit = 0;              // use only the first `limit` photographs (0: all)
  std::uint64_t seed = 0;     // of the warps: image i's is derive_seed(seed, its name)
};

struct FaceSet {
  std::vector<std::string> names;  // "s1/1", ... in the order of the images
  torch::Tensor images;            // [I, 1, S, S] float in [0, 1]: the warped canvases
  std::vector<Warp> warps;         // H_i: unwarped canvas -> image i, pixel coordinates
  cv::Rect2d photo;                // the photograph on the unwarped canvas, pixel coordinates
  torch::Tensor canonical;         // [C, 2] the canonical points c, normalised coordinates
  torch::Tensor warped_canonical;  // [I, C, 2] H_i(c), normalised coordinates
};

// The photographs of an ORL-style folder: sub-folders named s<k>, files <n>.pgm, both in numeric
// order (s2 before s10). Throws LearnError naming the folder when it holds none.
std::vector<std::filesystem::path> face_files(const std::filesystem::path& folder);

// Loads, places and warps the photographs of `folder`. Throws LearnError naming a file that
// cannot be read.
FaceSet load_faces(const std::filesystem::path& folder, const FaceSetOptions& options);

// Pixel coordinates (OpenCV's, centres at integers) of a canvas of side S -> the learner's
// normalised [-1, 1] coordinates (auvnet/learn/align2d/align_net.h), and back.
cv::Point2d to_normalised(const cv::Point2d& pixel, int side);
cv::Point2d to_pixel(const cv::Point2d& normalised, int side);

}  // namespace auvnet::learn::align2d
