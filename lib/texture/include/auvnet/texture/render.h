#pragma once
// A tiny CPU rasteriser: orthographic previews of a textured mesh for looking at results, and
// perspective views through a known camera (camera.h) for training on them. Both z-buffered,
// lit by a headlight, one thread (the same bytes on every run).
#include <Eigen/Core>
#include <opencv2/core.hpp>
#include <string>
#include <vector>

#include "auvnet/geometry/mesh.h"
#include "auvnet/texture/camera.h"

namespace auvnet::texture {

// A width x height CV_8UC3 BGR image (ready for cv::imwrite) of the mesh seen from direction
// `eye` (towards the mesh's bounding-box centre), `up` pointing up in the image; white background.
// Throws TextureError for a side outside 1..16384 or a mesh without vertices.
cv::Mat render_preview(const geometry::Mesh& mesh, const Eigen::Vector3d& eye, const Eigen::Vector3d& up, int width,
                       int height);

// A camera.size x camera.size CV_8UC4 BGRA image (cv::imwrite writes an RGBA PNG) of the mesh
// through `camera`: perspective, with perspective-correct texture coordinates, colours from
// geometry::surface_color and render_preview's headlight (at the eye). Alpha is 255 where a face
// covers the pixel centre, 0 elsewhere, and the colour 0 where alpha is; translucent texels are
// blended over black and leave alpha 255. A face with a corner behind the camera or nearer than
// |target - eye| / 1000 is skipped whole (no clipping at the near plane): keep the camera outside
// the mesh. Throws TextureError for a camera that Camera rejects or a mesh without vertices.
cv::Mat render_view(const geometry::Mesh& mesh, const Camera& camera);

// Images (all CV_8UC3 of one size) tiled into a sheet, rows[r][c] at row r, column c, with a
// caption above each column and left of each row (either list may be empty).
cv::Mat contact_sheet(const std::vector<std::vector<cv::Mat>>& rows, const std::vector<std::string>& row_labels,
                      const std::vector<std::string>& column_labels);

}  // namespace auvnet::texture
