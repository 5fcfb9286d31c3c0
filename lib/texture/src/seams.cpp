#include "auvnet/texture/seams.h"

#include <vector>

namespace auvnet::texture {

ChartUvs split_seams(const Eigen::MatrixXi& F, const Eigen::VectorXi& face_chart, const Eigen::MatrixXd& vertex_uv,
                     const ChartFrames& frames) {
  const int charts = frames.charts();
  // uv_index[v * charts + k]: the UV row of vertex v in chart k, -1 until a face asks for it.
  std::vector<int> uv_index(static_cast<size_t>(vertex_uv.rows()) * charts, -1);
  std::vector<Eigen::Vector2d> uvs;
  ChartUvs result;
  result.FUV.resize(F.rows(), 3);
  for (Eigen::Index f = 0; f < F.rows(); ++f) {
    const int k = face_chart[f];
    for (int c = 0; c < 3; ++c) {
      int& index = uv_index[static_cast<size_t>(F(f, c)) * charts + k];
      if (index < 0) {
        index = static_cast<int>(uvs.size());
        uvs.push_back(frames.to_texture(k, vertex_uv.row(F(f, c)).transpose()));
      }
      result.FUV(f, c) = index;
    }
  }
  result.UV.resize(static_cast<Eigen::Index>(uvs.size()), 2);
  for (size_t i = 0; i < uvs.size(); ++i) result.UV.row(static_cast<Eigen::Index>(i)) = uvs[i].transpose();
  return result;
}

}  // namespace auvnet::texture
