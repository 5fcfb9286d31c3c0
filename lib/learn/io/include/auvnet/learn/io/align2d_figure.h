#pragma once
// The figure of the 2D alignment experiment, laid out like the paper's Fig. 2: one column per shown
// image, rows (a) inputs, (b) reconstructions, (c) aligned textures (basis x coefficients on a
// regular UV grid), (d) the first basis images, (e) high-quality aligned textures (the input's
// pixels splatted at their UV, the rest filled by Telea inpainting).
#include <filesystem>
#include <opencv2/core.hpp>
#include <string>
#include <vector>

#include "auvnet/learn/align2d/align_net.h"
#include "auvnet/learn/io/align2d_faces.h"

namespace auvnet::learn::align2d {

// The texture's window in UV: texel (col, row) of a side-S texture shows uv = scale * q + offset
// (per axis), q the texel's normalised canvas point. Fitted so that the canonical points land where
// they lie on the unwarped canvas: aligned textures then look like unwarped faces.
struct UvWindow {
  cv::Point2d scale{1, 1}, offset{0, 0};
};

// Least squares per axis of mean_i uv_i(c) ~ scale * c + offset; uv [I, C, 2], canonical [C, 2].
UvWindow fit_window(const torch::Tensor& uv, const torch::Tensor& canonical);

// fit_window of the net's uv of every image's warped canonical points H_i(c) against c: the window
// of the figure and of the aligned textures.
UvWindow fit_window(AlignNet& net, const FaceSet& faces);

// The uv of every texel of a side x side texture: [side * side, 2], row by row.
torch::Tensor window_uv(const UvWindow& window, int side);

// Image i's pixels splatted at their UV into a side x side 8-bit texture (the mean where several
// meet), the texels nothing reached filled by Telea inpainting (radius 2).
cv::Mat splat_texture(AlignNet& net, const FaceSet& faces, int64_t i, const UvWindow& window);

// The file name of a face's aligned texture: its name with '/' as '-', and ".png" ("s1/1" -> "s1-1.png").
std::string aligned_texture_name(const std::string& face_name);

// Every image's high-quality aligned texture, the figure's row (e) (splat_texture in `window`), as
// an 8-bit 1-channel S x S PNG, folder/aligned_texture_name(name). The folder is written beside
// and swapped in whole, so readers see the earlier folder or the finished one, never a partial file
// or a stale image of another run. Returns the files in image order; throws LearnError naming the
// folder.
std::vector<std::filesystem::path> write_aligned_textures(AlignNet& net, const FaceSet& faces, const UvWindow& window,
                                                          const std::filesystem::path& folder);

// Writes the figure for the images `shown` to `file` as PNG, atomically.
void write_figure(AlignNet& net, const FaceSet& faces, const std::vector<int64_t>& shown,
                  const std::filesystem::path& file);

}  // namespace auvnet::learn::align2d
