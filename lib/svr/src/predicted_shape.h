#pragma once
// Private to the SVR layer: what auv-svr predict writes and auv-svr eval measures, in memory.
#include <Eigen/Core>
#include <filesystem>
#include <opencv2/core.hpp>
#include <vector>

#include "auvnet/geometry/mesh.h"
#include "auvnet/svr/svr_model.h"
#include "auvnet/texture/aligned_shape.h"
#include "auvnet/texture/surface_mapper.h"

namespace auvnet::svr {

// Throws SvrError unless resolution, the predicted occupancy grid's, is from 8 to 512.
void check_occupancy_resolution(int resolution);

// Throws SvrError naming both files unless `model` predicts codes and charts for the run of `mapper`.
void check_model_fits_run(const SvrModel& model, const std::filesystem::path& model_file,
                          const texture::SurfaceMapper& mapper, const std::filesystem::path& run);

// The predicted shape of `code`: the implicit decoder's occupancy at the centres of a
// resolution^3 grid, its 0.5 level set (empty when nothing is inside).
geometry::Mesh predicted_mesh(const SvrModel& model, const Eigen::VectorXf& code, int resolution);

// `mesh` with `charts` (CV_8UC4 RGBA, one per chart) on the UVs of `uvs`.
texture::AlignedShape dressed_shape(const geometry::Mesh& mesh, const texture::AlignedUvs& uvs,
                                    const std::vector<cv::Mat>& charts);

}  // namespace auvnet::svr
