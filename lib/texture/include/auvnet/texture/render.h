#pragma once
// A tiny CPU rasteriser for looking at results: orthographic views of a textured mesh with a
// z-buffer and headlight shading. For eyes, not for measurements.
#include <Eigen/Core>
#include <opencv2/core.hpp>
#include <string>
#include <vector>

#include "auvnet/geometry/mesh.h"

namespace auvnet::texture {

// A width x height CV_8UC3 BGR image (ready for cv::imwrite) of the mesh seen from direction
// `eye` (towards the mesh's bounding-box centre), `up` pointing up in the image; white background.
// Throws TextureError for a side outside 1..16384 or a mesh without vertices.
cv::Mat render_preview(const geometry::Mesh& mesh, const Eigen::Vector3d& eye, const Eigen::Vector3d& up, int width,
                       int height);

// Images (all CV_8UC3 of one size) tiled into a sheet, rows[r][c] at row r, column c, with a
// caption above each column and left of each row (either list may be empty).
cv::Mat contact_sheet(const std::vector<std::vector<cv::Mat>>& rows, const std::vector<std::string>& row_labels,
                      const std::vector<std::string>& column_labels);

}  // namespace auvnet::texture
