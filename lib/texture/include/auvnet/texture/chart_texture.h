#pragma once
// The aligned texture image of one chart: every face of the chart rasterised into UV space, each
// covered texel reading the original surface's colour at its own surface point (an exact
// resampling of the original texture, not a splat of sampled points); the rest filled so that
// filtering at chart borders and other shapes' lookups never read the empty background.
#include <Eigen/Core>
#include <opencv2/core.hpp>
#include <vector>

#include "auvnet/geometry/mesh.h"
#include "auvnet/geometry/untangle.h"

namespace auvnet::texture {

struct TextureOptions {
  int size = 1024;              // the image is size x size texels
  int gutter = 4;               // rings of texels grown outwards from the covered ones first
  double inpaint_radius = 2.0;  // cv::inpaint (Telea) radius for everything still empty ...
  int inpaint_reduction = 4;    // ... run on the image reduced by this factor (texture_fill.h)
  // align_shape: untangle each chart (fold_free.h) before its image is made, so that no UV triangle
  // is flipped or collapsed; false keeps the raw learned UVs (auv-export --raw-uv).
  bool fold_free = true;
  geometry::UntangleOptions untangle;  // the untangling's settings
  int threads = 0;                     // threads for the untangling; 0: all cores
};

// The largest chart image: 8192^2 texels take 256 MB as RGBA and as much again for the face
// index, per chart and with the charts made side by side; larger ones fail for memory anyway.
constexpr int kMaxTextureSize = 8192;

// Throws TextureError when the options cannot make an image (size outside 1..kMaxTextureSize, a
// negative gutter, an inpainting reduction below 1): callers check before any long work.
void check_texture_options(const TextureOptions& options);

struct ChartTexture {
  cv::Mat rgba;  // size x size CV_8UC4 RGBA, row 0 at the top (v = 1)
  // size x size CV_32S: the face whose inside covers the texel centre, or whose border lies within
  // one texel of it; -1 for texels filled by the gutter or inpainting.
  cv::Mat face;
};

// The image of the faces of `chart`.
//   mesh        the textured mesh (its own materials and UVs give the colours)
//   UV, FUV     the faces' coordinates in their chart's image ([0, 1], v = 0 at the bottom)
//   face_chart  #F chart of each face
// Where faces overlap in UV space, the face farther from the origin (the shape's centre in the
// normalised frame) wins: the outer skin of a car rather than the cabin behind it.
ChartTexture chart_texture(const geometry::Mesh& mesh, const Eigen::MatrixXd& UV, const Eigen::MatrixXi& FUV,
                           const Eigen::VectorXi& face_chart, int chart, const TextureOptions& options);

// Fills the texels of `rgba` (CV_8UC4) outside `covered` (CV_8UC1 non-zero) as chart_texture does:
// options.gutter rings grown from the covered texels, then Telea for everything still empty.
void fill_uncovered(cv::Mat& rgba, const cv::Mat& covered, const TextureOptions& options);

}  // namespace auvnet::texture
