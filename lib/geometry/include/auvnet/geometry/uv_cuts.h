#pragma once
// Cutting a UV map's connectivity where no locally injective map can exist: faces are separated
// (their shared texture coordinates duplicated, positions unchanged) across
//   - edges used by more than two faces (non-manifold edges),
//   - edges whose two faces run the same way along them (the orientation disagrees),
//   - vertices whose faces form several fans (bow ties: what the two rules above leave joined
//     only through a vertex is split there too),
// and every component that is closed (no boundary edge: a sphere cannot lie flat without folds)
// has one face cut loose, which opens it into a disc (or a surface with one more hole).
#include <Eigen/Core>
#include <vector>

namespace auvnet::geometry {

struct UvCut {
  Eigen::MatrixXd UV;       // #UV' by 2: the given rows, then the copies
  Eigen::MatrixXi FUV;      // #F by 3 indices into UV
  std::vector<int> source;  // #UV' the given row each row copies
  long cut_edges = 0;       // edges cut for being non-manifold or inconsistently oriented
  long opened = 0;          // closed components opened by cutting one face loose
};

// The cut map (texture coordinates unchanged, only shared less).
//   UV    #UV by 2 texture coordinates
//   FUV   #F by 3 indices into UV
// Throws GeometryError for an index out of range or a UV with other than 2 columns.
UvCut cut_for_injectivity(const Eigen::MatrixXd& UV, const Eigen::MatrixXi& FUV);

}  // namespace auvnet::geometry
