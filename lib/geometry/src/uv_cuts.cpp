#include "auvnet/geometry/uv_cuts.h"

#include <algorithm>
#include <numeric>
#include <string>
#include <tuple>

#include "auvnet/geometry/error.h"

namespace auvnet::geometry {

namespace {

int find_root(std::vector<int>& parent, int v) {
  while (parent[static_cast<size_t>(v)] != v) {
    parent[static_cast<size_t>(v)] = parent[static_cast<size_t>(parent[static_cast<size_t>(v)])];
    v = parent[static_cast<size_t>(v)];
  }
  return v;
}

void join(std::vector<int>& parent, int a, int b) { parent[static_cast<size_t>(find_root(parent, a))] = find_root(parent, b); }

struct HalfEdge {
  long long key;  // the unordered pair of UV rows
  int face, edge;  // edge k runs from corner k to corner k + 1
};

}  // namespace

UvCut cut_for_injectivity(const Eigen::MatrixXd& UV, const Eigen::MatrixXi& FUV) {
  if (UV.cols() != 2) throw GeometryError("cut_for_injectivity: UV has " + std::to_string(UV.cols()) + " columns, not 2");
  if (FUV.cols() != 3) throw GeometryError("cut_for_injectivity: FUV has " + std::to_string(FUV.cols()) + " columns, not 3");
  if (FUV.size() > 0 && (FUV.minCoeff() < 0 || FUV.maxCoeff() >= UV.rows())) {
    throw GeometryError("cut_for_injectivity: FUV names texture coordinates outside 0 .. " +
                        std::to_string(UV.rows() - 1));
  }
  const int faces = static_cast<int>(FUV.rows());
  auto row = [&](int f, int k) { return FUV(f, k % 3); };
  std::vector<HalfEdge> half;
  half.reserve(static_cast<size_t>(faces) * 3);
  for (int f = 0; f < faces; ++f) {
    for (int k = 0; k < 3; ++k) {
      const long long a = row(f, k), b = row(f, k + 1);
      half.push_back({std::min(a, b) * (UV.rows() + 1) + std::max(a, b), f, k});
    }
  }
  std::sort(half.begin(), half.end(),
            [](const HalfEdge& x, const HalfEdge& y) { return std::tie(x.key, x.face, x.edge) < std::tie(y.key, y.face, y.edge); });
  // Good edges: exactly two faces, running opposite ways along it.
  UvCut cut;
  std::vector<std::pair<HalfEdge, HalfEdge>> good;
  std::vector<char> open_edge(static_cast<size_t>(faces) * 3, 1);  // face edge not joined to another face
  for (size_t begin = 0; begin < half.size();) {
    size_t end = begin;
    while (end < half.size() && half[end].key == half[begin].key) ++end;
    const HalfEdge& x = half[begin];
    if (end - begin == 2) {
      const HalfEdge& y = half[begin + 1];
      const bool opposite = row(x.face, x.edge) == row(y.face, y.edge + 1) && row(x.face, x.edge + 1) == row(y.face, y.edge);
      if (opposite && x.face != y.face && row(x.face, x.edge) != row(x.face, x.edge + 1)) {
        good.emplace_back(x, y);
        open_edge[static_cast<size_t>(3 * x.face + x.edge)] = 0;
        open_edge[static_cast<size_t>(3 * y.face + y.edge)] = 0;
      } else {
        ++cut.cut_edges;
      }
    } else if (end - begin > 2) {
      ++cut.cut_edges;
    }
    begin = end;
  }
  // Closed components (every edge good): cut one face loose.
  std::vector<int> parent(static_cast<size_t>(faces));
  std::iota(parent.begin(), parent.end(), 0);
  for (const auto& [x, y] : good) join(parent, x.face, y.face);
  std::vector<char> has_boundary(static_cast<size_t>(faces), 0);
  for (int f = 0; f < faces; ++f) {
    for (int k = 0; k < 3; ++k) {
      if (open_edge[static_cast<size_t>(3 * f + k)]) has_boundary[static_cast<size_t>(find_root(parent, f))] = 1;
    }
  }
  std::vector<char> loose(static_cast<size_t>(faces), 0);
  for (int f = 0; f < faces; ++f) {
    const int r = find_root(parent, f);
    if (!has_boundary[static_cast<size_t>(r)]) {
      has_boundary[static_cast<size_t>(r)] = 1;  // this component's first face goes
      loose[static_cast<size_t>(f)] = 1;
      ++cut.opened;
    }
  }
  // Corners joined across the good edges that remain; each class of corners is one UV row.
  std::vector<int> corner(static_cast<size_t>(faces) * 3);
  std::iota(corner.begin(), corner.end(), 0);
  for (const auto& [x, y] : good) {
    if (loose[static_cast<size_t>(x.face)] || loose[static_cast<size_t>(y.face)]) continue;
    join(corner, 3 * x.face + x.edge, 3 * y.face + (y.edge + 1) % 3);
    join(corner, 3 * x.face + (x.edge + 1) % 3, 3 * y.face + y.edge);
  }
  std::vector<int> row_of_class(corner.size(), -1);
  std::vector<char> row_taken(static_cast<size_t>(UV.rows()), 0);
  cut.source.resize(static_cast<size_t>(UV.rows()));
  std::iota(cut.source.begin(), cut.source.end(), 0);
  cut.FUV.resize(faces, 3);
  for (int f = 0; f < faces; ++f) {
    for (int k = 0; k < 3; ++k) {
      const int r = find_root(corner, 3 * f + k);
      int& out = row_of_class[static_cast<size_t>(r)];
      if (out < 0) {
        const int given = FUV(f, k);
        if (!row_taken[static_cast<size_t>(given)]) {
          row_taken[static_cast<size_t>(given)] = 1;
          out = given;
        } else {
          out = static_cast<int>(cut.source.size());
          cut.source.push_back(given);
        }
      }
      cut.FUV(f, k) = out;
    }
  }
  cut.UV.resize(static_cast<Eigen::Index>(cut.source.size()), 2);
  for (size_t i = 0; i < cut.source.size(); ++i) cut.UV.row(static_cast<Eigen::Index>(i)) = UV.row(cut.source[i]);
  return cut;
}

}  // namespace auvnet::geometry
