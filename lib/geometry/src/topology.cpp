#include "auvnet/geometry/topology.h"

#include <cstdint>
#include <numeric>
#include <unordered_map>
#include <unordered_set>
#include <vector>

namespace auvnet::geometry {

namespace {

class UnionFind {
 public:
  explicit UnionFind(size_t n) : parent_(n) { std::iota(parent_.begin(), parent_.end(), 0); }
  int find(int i) {
    while (parent_[i] != i) i = parent_[i] = parent_[parent_[i]];  // path halving
    return i;
  }
  void unite(int a, int b) { parent_[find(a)] = find(b); }

 private:
  std::vector<int> parent_;
};

std::uint64_t edge_key(int a, int b) {
  if (a > b) std::swap(a, b);
  return (static_cast<std::uint64_t>(a) << 32) | static_cast<std::uint32_t>(b);
}

}  // namespace

Topology mesh_topology(const Eigen::MatrixXi& F, Eigen::Index vertex_count) {
  Topology topology;
  // Per undirected edge: the corners (3 f + k) whose edge it is, corner k running F(f,k) -> F(f,k+1).
  std::unordered_map<std::uint64_t, std::vector<int>> edges;
  edges.reserve(static_cast<size_t>(F.rows()) * 2);
  for (Eigen::Index f = 0; f < F.rows(); ++f) {
    for (int k = 0; k < 3; ++k) edges[edge_key(F(f, k), F(f, (k + 1) % 3))].push_back(static_cast<int>(3 * f + k));
  }
  // Corners around one vertex are joined when their faces share an edge at that vertex; a
  // manifold vertex ends with a single fan. Corner c of face f sits at vertex F(f, c % 3).
  UnionFind fans(static_cast<size_t>(F.rows()) * 3);
  UnionFind parts(static_cast<size_t>(vertex_count));
  for (const auto& [key, corners] : edges) {
    if (corners.size() == 1) ++topology.boundary_edges;
    if (corners.size() > 2) ++topology.non_manifold_edges;
    if (corners.size() == 2) {
      const int f0 = corners[0] / 3, k0 = corners[0] % 3, f1 = corners[1] / 3, k1 = corners[1] % 3;
      const bool opposite = F(f0, k0) == F(f1, (k1 + 1) % 3);
      if (!opposite) ++topology.misoriented_edges;
      // The edge's two endpoints: join the corners of both faces at each of them.
      for (int end = 0; end < 2; ++end) {
        const int v = end == 0 ? F(f0, k0) : F(f0, (k0 + 1) % 3);
        int c0 = -1, c1 = -1;
        for (int k = 0; k < 3; ++k) {
          if (F(f0, k) == v) c0 = 3 * f0 + k;
          if (F(f1, k) == v) c1 = 3 * f1 + k;
        }
        fans.unite(c0, c1);
      }
    }
    parts.unite(static_cast<int>(key >> 32), static_cast<int>(key & 0xffffffffu));
  }
  std::vector<std::unordered_set<int>> fans_at(static_cast<size_t>(vertex_count));
  std::unordered_set<int> roots;
  for (Eigen::Index f = 0; f < F.rows(); ++f) {
    for (int k = 0; k < 3; ++k) {
      fans_at[static_cast<size_t>(F(f, k))].insert(fans.find(static_cast<int>(3 * f + k)));
      roots.insert(parts.find(F(f, k)));
    }
  }
  for (const auto& fan_roots : fans_at) topology.non_manifold_vertices += fan_roots.size() > 1;
  topology.components = static_cast<int>(roots.size());
  return topology;
}

}  // namespace auvnet::geometry
