#include "test_meshes.h"

#include <unistd.h>

#include <atomic>
#include <fstream>
#include <iterator>
#include <opencv2/core.hpp>

namespace auvnet::test {

using geometry::Material;
using geometry::Mesh;

namespace {

Mesh untextured(Eigen::MatrixXd V, Eigen::MatrixXi F) {
  Mesh mesh;
  mesh.V = std::move(V);
  mesh.F = std::move(F);
  mesh.FM = Eigen::VectorXi::Zero(mesh.F.rows());
  mesh.materials.emplace_back();
  return mesh;
}

}  // namespace

Mesh two_triangles() {
  Eigen::MatrixXd V(6, 3);
  // Right triangles with legs (1, 2) and (2, 3): areas 1 and 3.
  V << 0, 0, 0, 1, 0, 0, 0, 2, 0,
       5, 0, 0, 7, 0, 0, 5, 3, 0;
  Eigen::MatrixXi F(2, 3);
  F << 0, 1, 2, 3, 4, 5;
  return untextured(V, F);
}

Eigen::Vector4f checker_color(int parity) {
  return parity % 2 == 0 ? Eigen::Vector4f(51, 102, 204, 255) / 255.0f
                         : Eigen::Vector4f(255, 204, 0, 128) / 255.0f;
}

Mesh checker_quad(int cells, int texels_per_cell) {
  Eigen::MatrixXd V(4, 3);
  V << 0, 0, 0, 1, 0, 0, 1, 1, 0, 0, 1, 0;
  Eigen::MatrixXi F(2, 3);
  F << 0, 1, 2, 0, 2, 3;
  Mesh mesh = untextured(V, F);
  mesh.UV = V.leftCols(2);
  mesh.FUV = F;
  const int size = cells * texels_per_cell;
  cv::Mat texture(size, size, CV_8UC4);
  for (int row = 0; row < size; ++row) {
    for (int col = 0; col < size; ++col) {
      const int i = col / texels_per_cell;
      const int j = (size - 1 - row) / texels_per_cell;  // v grows upwards, rows downwards
      const Eigen::Vector4f c = checker_color(i + j) * 255.0f;
      texture.at<cv::Vec4b>(row, col) = cv::Vec4b(cv::saturate_cast<uchar>(c[0]), cv::saturate_cast<uchar>(c[1]),
                                                  cv::saturate_cast<uchar>(c[2]), cv::saturate_cast<uchar>(c[3]));
    }
  }
  mesh.materials[0].texture = texture;
  return mesh;
}

Mesh box(const Eigen::Vector3d& lo, const Eigen::Vector3d& hi) {
  Eigen::MatrixXd V(8, 3);
  for (int i = 0; i < 8; ++i) {
    V.row(i) << (i & 1 ? hi.x() : lo.x()), (i & 2 ? hi.y() : lo.y()), (i & 4 ? hi.z() : lo.z());
  }
  Eigen::MatrixXi F(12, 3);
  F << 0, 2, 1, 1, 2, 3,   // z = lo
       4, 5, 6, 5, 7, 6,   // z = hi
       0, 1, 4, 1, 5, 4,   // y = lo
       2, 6, 3, 3, 6, 7,   // y = hi
       0, 4, 2, 2, 4, 6,   // x = lo
       1, 3, 5, 3, 7, 5;   // x = hi
  return untextured(V, F);
}

Mesh cube_with_textured_top(int texels_per_cell) {
  Mesh cube = box(Eigen::Vector3d::Zero(), Eigen::Vector3d::Ones());
  cube.materials[0].diffuse = Eigen::Vector4f(128, 128, 128, 255) / 255.0f;  // exact in 8 bits
  Material top;
  top.texture = checker_quad(2, texels_per_cell).materials[0].texture;
  cube.materials.push_back(top);
  cube.UV = cube.V.leftCols(2);  // used by the top face only
  cube.FUV = cube.F;
  cube.FM.segment(2, 2).setOnes();  // faces 2 and 3 are z = hi
  return cube;
}

geometry::PointCloud cloud_of(const std::vector<Sample>& samples) {
  geometry::PointCloud cloud;
  const auto n = static_cast<Eigen::Index>(samples.size());
  cloud.points.resize(n, 3);
  cloud.normals.resize(n, 3);
  for (Eigen::Index i = 0; i < n; ++i) {
    cloud.points.row(i) = samples[static_cast<size_t>(i)].p;
    cloud.normals.row(i) = samples[static_cast<size_t>(i)].n;
  }
  return cloud;
}

ScratchDir::ScratchDir() {
  static std::atomic<int> counter{0};
  path_ = std::filesystem::temp_directory_path() /
          ("auvnet-test-" + std::to_string(::getpid()) + "-" + std::to_string(counter++));
  std::filesystem::remove_all(path_);
  std::filesystem::create_directories(path_);
}

ScratchDir::~ScratchDir() {
  std::error_code ignored;
  std::filesystem::remove_all(path_, ignored);
}

void write_file(const std::filesystem::path& path, const std::string& text) {
  std::filesystem::create_directories(path.parent_path());
  std::ofstream(path, std::ios::binary) << text;
}

std::string read_file(const std::filesystem::path& path) {
  std::ifstream in(path, std::ios::binary);
  return {std::istreambuf_iterator<char>(in), {}};
}

void write_plain_obj(const std::filesystem::path& path, const Mesh& mesh) {
  std::string text;
  for (Eigen::Index i = 0; i < mesh.V.rows(); ++i) {
    text += "v " + std::to_string(mesh.V(i, 0)) + " " + std::to_string(mesh.V(i, 1)) + " " +
            std::to_string(mesh.V(i, 2)) + "\n";
  }
  for (Eigen::Index f = 0; f < mesh.F.rows(); ++f) {
    text += "f " + std::to_string(mesh.F(f, 0) + 1) + " " + std::to_string(mesh.F(f, 1) + 1) + " " +
            std::to_string(mesh.F(f, 2) + 1) + "\n";
  }
  write_file(path, text);
}

std::filesystem::path shared_data() {
  const std::filesystem::path dir = AUVNET_SHARED_DATA_DIR;
  return std::filesystem::is_directory(dir / "cars-vdrift") ? dir : std::filesystem::path();
}

}  // namespace auvnet::test
