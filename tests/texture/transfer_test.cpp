// Texture transfer between exports whose textures are known: two hand-made aligned shapes with one
// UV layout (the checker quad, each face its own chart) written as auv-export writes them.
#include "auvnet/texture/transfer.h"

#include <gtest/gtest.h>

#include "auvnet/geometry/import.h"
#include "auvnet/geometry/surface_point.h"
#include "auvnet/texture/export_files.h"
#include "test_meshes.h"

namespace fs = std::filesystem;

namespace auvnet::texture {
namespace {

// The checker quad (32 x 32 texels) scaled by `scale`, its colours inverted when `inverted`: face
// f in chart f, identity UVs in both, each chart's image resampled at the texture's own size (so
// the texels of its face are the texture's own, exactly: ChartTexture.ResamplingAtTheSourceSizeIsExact).
struct HandMadeExport {
  geometry::Mesh original;
  AlignedShape aligned;
};

HandMadeExport hand_made_export(double scale, bool inverted) {
  HandMadeExport made;
  made.original = test::checker_quad(4, 8);
  made.original.V *= scale;
  if (inverted) {
    cv::Mat& texture = made.original.materials[0].texture;
    for (auto texel = texture.begin<cv::Vec4b>(); texel != texture.end<cv::Vec4b>(); ++texel)
      for (int c = 0; c < 3; ++c) (*texel)[c] = static_cast<uchar>(255 - (*texel)[c]);
  }
  const Eigen::VectorXi face_chart = Eigen::Vector2i(0, 1);
  TextureOptions options;
  options.size = 32;
  geometry::Mesh& mesh = made.aligned.mesh;
  mesh = made.original;
  mesh.FM = face_chart;
  // A texture coordinate belongs to one chart: each face gets its own three.
  mesh.UV.resize(6, 2);
  for (int f = 0; f < 2; ++f)
    for (int c = 0; c < 3; ++c) mesh.UV.row(3 * f + c) = made.original.UV.row(made.original.FUV(f, c));
  mesh.FUV.resize(2, 3);
  mesh.FUV << 0, 1, 2, 3, 4, 5;
  mesh.materials.clear();
  for (int k = 0; k < 2; ++k) {
    made.aligned.charts.push_back(chart_texture(made.original, made.original.UV, made.original.FUV, face_chart, k, options));
    geometry::Material material;
    material.name = "chart" + std::to_string(k);
    material.texture = made.aligned.charts.back().rgba;
    material.texture_path = chart_image_name(k);
    mesh.materials.push_back(material);
  }
  return made;
}

bool same_pixels(const cv::Mat& a, const cv::Mat& b) {
  if (a.size() != b.size() || a.type() != b.type()) return false;
  cv::Mat difference;
  cv::absdiff(a, b, difference);
  return cv::countNonZero(difference.reshape(1)) == 0;
}

// Barycentric points of a face, each coordinate at least 0.2: at least 0.14 (4.5 texels) inside
// each of the face's edges in UV space, so a bilinear read there touches only the face's own
// texels, never the gutter beside it.
std::vector<Eigen::Vector3d> inner_points() {
  std::vector<Eigen::Vector3d> points;
  for (int i = 1; i < 8; ++i)
    for (int j = 1; i + j < 8; ++j) {
      const Eigen::Vector3d b(i / 8.0, j / 8.0, 1 - (i + j) / 8.0);
      if (b.minCoeff() >= 0.2) points.push_back(b);
    }
  return points;
}

// The face of `mesh` whose corners are `corners` (in any rotation), matched by position: the
// importer may reorder faces and vertices.
Eigen::Index face_with_corners(const geometry::Mesh& mesh, const Eigen::Matrix3d& corners, int* rotation) {
  for (Eigen::Index f = 0; f < mesh.F.rows(); ++f)
    for (int r = 0; r < 3; ++r) {
      bool same = true;
      for (int c = 0; c < 3; ++c) same = same && mesh.V.row(mesh.F(f, (c + r) % 3)).isApprox(corners.row(c), 1e-6);
      if (same) {
        *rotation = r;
        return f;
      }
    }
  return -1;
}

// Every inner point of every face of `geometry_original`: the colour that `hybrid` (the geometry's
// exported mesh with some shape's chart images) shows there against `texture_original`'s colour at
// the same barycentric point of the same face. The bound: the OBJ stores UVs to 6 digits, a shift
// of at most 1e-6 of the 32-texel image, so a bilinear read moves by at most 32e-6 of the largest
// step between texels (1 in [0, 1] units): 1e-4 holds it.
void expect_colours_of(const geometry::Mesh& hybrid, const geometry::Mesh& geometry_original,
                       const geometry::Mesh& texture_original) {
  for (Eigen::Index f = 0; f < geometry_original.F.rows(); ++f) {
    Eigen::Matrix3d corners;
    for (int c = 0; c < 3; ++c) corners.row(c) = geometry_original.V.row(geometry_original.F(f, c));
    int rotation = 0;
    const Eigen::Index g = face_with_corners(hybrid, corners, &rotation);
    ASSERT_GE(g, 0) << "face " << f << " is not in the transferred mesh";
    for (const Eigen::Vector3d& b : inner_points()) {
      Eigen::Vector3d rotated;
      for (int c = 0; c < 3; ++c) rotated[(c + rotation) % 3] = b[c];
      const Eigen::Vector4f shown = geometry::surface_color(hybrid, g, rotated);
      const Eigen::Vector4f wanted = geometry::surface_color(texture_original, f, b);
      EXPECT_LT((shown - wanted).cwiseAbs().maxCoeff(), 1e-4f) << "face " << f << " at " << b.transpose() << ": "
                                                              << shown.transpose() << " vs " << wanted.transpose();
    }
  }
}

class Transfer : public ::testing::Test {
 protected:
  void SetUp() override {
    write_aligned_shape(dir / "quad", quad.aligned, ExportFrame::normalised, Eigen::Matrix4d::Identity());
    write_aligned_shape(dir / "big", big.aligned, ExportFrame::normalised, Eigen::Matrix4d::Identity());
  }
  test::ScratchDir dir;
  const HandMadeExport quad = hand_made_export(1, false), big = hand_made_export(2, true);
};

TEST_F(Transfer, OntoItselfReproducesItsTextureAndOntoAnotherShowsTheOthers) {
  const geometry::Mesh exported = geometry::load_mesh(dir / "quad/model.obj");
  const geometry::Mesh itself = transfer(dir.path(), "quad", "quad");
  expect_colours_of(itself, quad.original, quad.original);

  // The quad's geometry and UVs as exported, the big quad's chart images, chart for chart.
  const geometry::Mesh hybrid = transfer(dir.path(), "quad", "big");
  EXPECT_TRUE(hybrid.V.isApprox(exported.V));
  EXPECT_EQ(hybrid.F, exported.F);
  EXPECT_TRUE(hybrid.UV.isApprox(exported.UV));
  EXPECT_EQ(hybrid.FUV, exported.FUV);
  EXPECT_EQ(hybrid.FM, exported.FM);
  ASSERT_EQ(hybrid.materials.size(), exported.materials.size());
  for (const geometry::Material& material : hybrid.materials) {
    const std::string image = material.texture_path.filename().string();
    ASSERT_TRUE(image == "chart-0.png" || image == "chart-1.png") << image;
    EXPECT_EQ(material.texture_path, dir / "big" / image);
    EXPECT_TRUE(same_pixels(material.texture, big.aligned.charts[image == "chart-1.png"].rgba)) << image;
  }
  // The colours the big quad has at each point of its surface, shown at the same point of the quad
  // (the other's colours are the checker's inverted: far from the quad's own).
  expect_colours_of(hybrid, quad.original, big.original);
}

// Row r, column c of the grid: geometry r with texture c, moved by 1.25 x 2 (the big quad's side,
// the largest extent) per column to the right and per row down; each texture's two chart images
// are in the grid once, shared by its column.
TEST_F(Transfer, TheGridPutsEachHybridInItsCellWithItsColumnsImages) {
  const std::vector<std::string> names{"quad", "big"};
  const geometry::Mesh grid = transfer_grid(dir.path(), names, names);
  const geometry::Mesh one[2] = {geometry::load_mesh(dir / "quad/model.obj"), geometry::load_mesh(dir / "big/model.obj")};
  ASSERT_EQ(grid.F.rows(), 4 * 2);
  ASSERT_EQ(grid.V.rows(), 4 * one[0].V.rows());
  ASSERT_EQ(grid.materials.size(), 4u);
  const double spacing = 2.5;
  const HandMadeExport* made[2] = {&quad, &big};
  for (int r = 0; r < 2; ++r) {
    for (int c = 0; c < 2; ++c) {
      const Eigen::Index cell = 2 * r + c, v0 = cell * one[r].V.rows();
      const Eigen::RowVector3d offset(spacing * c, -spacing * r, 0);
      EXPECT_TRUE(grid.V.middleRows(v0, one[r].V.rows()).isApprox(one[r].V.rowwise() + offset)) << r << " " << c;
      for (Eigen::Index f = 0; f < 2; ++f) {
        const Eigen::Index g = 2 * cell + f;
        EXPECT_EQ(grid.F.row(g), (one[r].F.row(f).array() + static_cast<int>(v0)).matrix()) << r << " " << c;
        const geometry::Material& material = grid.materials[static_cast<size_t>(grid.FM[g])];
        // The chart a face is in, by the image its exported material names.
        const std::string image = one[r].materials[static_cast<size_t>(one[r].FM[f])].texture_path.filename().string();
        const int chart = image == chart_image_name(1) ? 1 : 0;
        EXPECT_EQ(material.texture_path, fs::path(names[c] + "-" + chart_image_name(chart)));
        EXPECT_TRUE(same_pixels(material.texture, made[c]->aligned.charts[static_cast<size_t>(chart)].rgba))
            << "cell " << r << " " << c << " face " << f;
      }
    }
  }
}

}  // namespace
}  // namespace auvnet::texture
