#include "auvnet/geometry/uv_cuts.h"

#include <gtest/gtest.h>

#include <set>

#include "auvnet/geometry/error.h"

namespace geo = auvnet::geometry;

namespace {

// Rows of UV that the faces use, per face.
std::set<int> rows_of(const Eigen::MatrixXi& FUV, int f) { return {FUV(f, 0), FUV(f, 1), FUV(f, 2)}; }

bool share_a_row(const Eigen::MatrixXi& FUV, int f, int g) {
  for (int a : rows_of(FUV, f)) {
    if (rows_of(FUV, g).count(a)) return true;
  }
  return false;
}

Eigen::MatrixXd square_uvs() {
  Eigen::MatrixXd UV(5, 2);
  UV << 0, 0, 1, 0, 1, 1, 0, 1, 0.5, -1;
  return UV;
}

}  // namespace

TEST(UvCuts, CleanDiscIsLeftAlone) {
  Eigen::MatrixXi FUV(2, 3);
  FUV << 0, 1, 2, 0, 2, 3;
  const geo::UvCut cut = geo::cut_for_injectivity(square_uvs(), FUV);
  EXPECT_EQ(cut.FUV, FUV);
  EXPECT_EQ(cut.UV, square_uvs());
  EXPECT_EQ(cut.cut_edges, 0);
  EXPECT_EQ(cut.opened, 0);
}

TEST(UvCuts, NonManifoldEdgeIsCut) {
  Eigen::MatrixXi FUV(3, 3);
  FUV << 0, 1, 2, 1, 0, 3, 1, 0, 4;  // three faces on edge 0-1
  const geo::UvCut cut = geo::cut_for_injectivity(square_uvs(), FUV);
  EXPECT_EQ(cut.cut_edges, 1);
  for (int f = 0; f < 3; ++f) {
    for (int g = f + 1; g < 3; ++g) EXPECT_FALSE(share_a_row(cut.FUV, f, g)) << f << " " << g;
  }
  // Copies keep the coordinates of the row they copy.
  for (Eigen::Index r = 0; r < cut.UV.rows(); ++r) EXPECT_EQ(cut.UV.row(r), square_uvs().row(cut.source[static_cast<size_t>(r)]));
  EXPECT_EQ(cut.UV.rows(), 5 + 4);
}

TEST(UvCuts, InconsistentOrientationIsCut) {
  Eigen::MatrixXi FUV(2, 3);
  FUV << 0, 1, 2, 0, 1, 4;  // both run 0 -> 1 along their shared edge
  const geo::UvCut cut = geo::cut_for_injectivity(square_uvs(), FUV);
  EXPECT_EQ(cut.cut_edges, 1);
  EXPECT_FALSE(share_a_row(cut.FUV, 0, 1));
}

TEST(UvCuts, BowTieVertexIsSplit) {
  Eigen::MatrixXd UV(5, 2);
  UV << 0, 0, 1, 0, 1, 1, -1, 0, -1, -1;
  Eigen::MatrixXi FUV(2, 3);
  FUV << 0, 1, 2, 0, 3, 4;  // two faces touching at vertex 0 only
  const geo::UvCut cut = geo::cut_for_injectivity(UV, FUV);
  EXPECT_NE(cut.FUV(0, 0), cut.FUV(1, 0));
  EXPECT_EQ(cut.cut_edges, 0);
}

TEST(UvCuts, ClosedComponentIsOpened) {
  // A tetrahedron's surface, consistently oriented: closed, so one face is cut loose.
  Eigen::MatrixXd UV(4, 2);
  UV << 0, 0, 1, 0, 0, 1, 0.3, 0.3;
  Eigen::MatrixXi FUV(4, 3);
  FUV << 0, 2, 1, 0, 1, 3, 1, 2, 3, 0, 3, 2;
  const geo::UvCut cut = geo::cut_for_injectivity(UV, FUV);
  EXPECT_EQ(cut.opened, 1);
  EXPECT_EQ(cut.cut_edges, 0);
  int loose = 0;
  for (int f = 0; f < 4; ++f) {
    bool alone = true;
    for (int g = 0; g < 4; ++g) {
      if (g != f && share_a_row(cut.FUV, f, g)) alone = false;
    }
    loose += alone;
  }
  EXPECT_EQ(loose, 1);
  EXPECT_EQ(cut.UV.rows(), 4 + 3);
}

TEST(UvCuts, RejectsBadInput) {
  Eigen::MatrixXi FUV(1, 3);
  FUV << 0, 1, 7;
  EXPECT_THROW(geo::cut_for_injectivity(square_uvs(), FUV), geo::GeometryError);
  EXPECT_THROW(geo::cut_for_injectivity(square_uvs().leftCols(1), FUV.leftCols(2)), geo::GeometryError);
}
