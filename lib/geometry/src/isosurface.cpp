// Marching tetrahedra, hand-written rather than a library's marching cubes: Debian 12 packages no
// light one (libigl is not packaged; VTK and OpenVDB are large dependencies for one function), and
// CGAL's Mesh_3 refines a Delaunay mesh of a gray image, which is not marching cubes and is much
// slower. Tetrahedra need no 256-case table and are watertight by construction: every cube is split
// the same way around its main diagonal, so neighbouring cubes split their common face alike, and a
// tetrahedron's piece of surface (0, 1 or 2 triangles) follows from its four corners' signs alone.
#include "auvnet/geometry/isosurface.h"

#include <array>
#include <cmath>
#include <cstdint>
#include <string>
#include <unordered_map>
#include <utility>

#include "auvnet/geometry/error.h"

namespace auvnet::geometry {
namespace {

// A cube's corners as bit sets: bit 0 is +x, bit 1 +y, bit 2 +z. Its six tetrahedra (Kuhn's split)
// are the paths 0 -> e_a -> e_a + e_b -> 7 over the orders (a, b, c) of the axes; in the last three,
// the odd orders, two corners are swapped so that all six are positively oriented.
constexpr int kKuhnTetrahedra[6][4] = {{0, 1, 3, 7}, {0, 2, 6, 7}, {0, 4, 5, 7},
                                       {0, 5, 1, 7}, {0, 3, 2, 7}, {0, 6, 4, 7}};

Eigen::Vector3i cube_corner(int bits) { return {bits & 1, (bits >> 1) & 1, (bits >> 2) & 1}; }

// The tetrahedron's corners (0..3) reordered to an even permutation by swapping the last two. For a
// positively oriented tetrahedron (a, b, c, d), the triangle of the points on edges ab, ac, ad faces
// away from a, and the quad on ac, ad, bd, bc faces away from a and b.
std::array<int, 4> even_permutation(std::array<int, 4> order) {
  int inversions = 0;
  for (int i = 0; i < 4; ++i) {
    for (int j = i + 1; j < 4; ++j) inversions += order[i] > order[j];
  }
  if (inversions % 2 == 1) std::swap(order[2], order[3]);
  return order;
}

// The cubes of the grid padded with one layer of outside points (coordinates -1 and resolution), so
// that the surface closes at the border.
class TetrahedraMesher {
 public:
  TetrahedraMesher(const std::vector<float>& values, int resolution, float level)
      : values_(values), n_(resolution), level_(level) {}

  Mesh run() {
    for (int x = -1; x < n_; ++x) {
      for (int y = -1; y < n_; ++y) {
        for (int z = -1; z < n_; ++z) {
          const Eigen::Vector3i cube(x, y, z);
          std::array<bool, 8> in;
          int count = 0;
          for (int c = 0; c < 8; ++c) count += in[c] = inside(cube + cube_corner(c));
          if (count == 0 || count == 8) continue;  // most cubes: no crossing, skipped cheaply
          for (const auto& tetrahedron : kKuhnTetrahedra) add_tetrahedron(cube, tetrahedron, in);
        }
      }
    }
    Mesh mesh;
    mesh.V.resize(static_cast<Eigen::Index>(positions_.size()), 3);
    for (size_t i = 0; i < positions_.size(); ++i) mesh.V.row(static_cast<Eigen::Index>(i)) = positions_[i].transpose();
    mesh.F.resize(static_cast<Eigen::Index>(faces_.size()), 3);
    for (size_t i = 0; i < faces_.size(); ++i) mesh.F.row(static_cast<Eigen::Index>(i)) = faces_[i];
    mesh.FM = Eigen::VectorXi::Zero(mesh.F.rows());
    mesh.materials.emplace_back();  // Mesh's contract: at least one
    return mesh;
  }

 private:
  bool in_grid(const Eigen::Vector3i& p) const { return (p.array() >= 0).all() && (p.array() < n_).all(); }
  double value(const Eigen::Vector3i& p) const {
    return values_[(static_cast<size_t>(p.x()) * n_ + p.y()) * n_ + p.z()];
  }
  bool inside(const Eigen::Vector3i& p) const { return in_grid(p) && value(p) > level_; }

  void add_tetrahedron(const Eigen::Vector3i& cube, const int (&corners)[4], const std::array<bool, 8>& in) {
    int count = 0;
    for (int c : corners) count += in[c];
    if (count == 0 || count == 4) return;
    // Each vertex is looked up in its own statement: argument order would make the numbering compiler-dependent.
    auto edge = [&](int a, int b) { return vertex(cube, corners[a], corners[b]); };
    std::array<int, 4> order;
    if (count == 2) {  // a quad between the inside pair (a, b) and the outside pair (c, d)
      int inside_slot = 0, outside_slot = 2;
      for (int k = 0; k < 4; ++k) order[in[corners[k]] ? inside_slot++ : outside_slot++] = k;
      const auto [a, b, c, d] = even_permutation(order);
      const int ac = edge(a, c), ad = edge(a, d), bd = edge(b, d), bc = edge(b, c);
      faces_.emplace_back(ac, ad, bd);
      faces_.emplace_back(ac, bd, bc);
      return;
    }
    // One corner alone on its side: the triangle around it faces away from it, which is outwards
    // when that corner is the inside one.
    const bool alone_inside = count == 1;
    int other_slot = 1;
    for (int k = 0; k < 4; ++k) order[in[corners[k]] == alone_inside ? 0 : other_slot++] = k;
    const auto [a, b, c, d] = even_permutation(order);
    const int ab = edge(a, b), ac = edge(a, c), ad = edge(a, d);
    faces_.emplace_back(ab, alone_inside ? ac : ad, alone_inside ? ad : ac);
  }

  // The vertex on the edge between two corners of a cube, made once and shared by every face on it.
  int vertex(const Eigen::Vector3i& cube, int corner0, int corner1) {
    // Kuhn's tetrahedra only join corners whose bit sets nest: the edge runs from `low` up to `high`,
    // and the lower point with the offset between them names it whichever cube it is seen from.
    const int low = corner0 & corner1, high = corner0 | corner1;
    const Eigen::Vector3i a = cube + cube_corner(low), b = cube + cube_corner(high);
    const std::int64_t m = n_ + 2;
    const std::int64_t key = ((((a.x() + 1) * m + a.y() + 1) * m + a.z() + 1) << 3) | (high - low);
    const auto [found, added] = vertices_.try_emplace(key, static_cast<int>(positions_.size()));
    if (added) {
      // Towards a point beyond the grid the surface stops where the voxels end, halfway to it.
      const double t = in_grid(a) && in_grid(b) ? (level_ - value(a)) / (value(b) - value(a)) : 0.5;
      const Eigen::Vector3d grid_point = a.cast<double>() + t * (b - a).cast<double>();
      positions_.emplace_back(((grid_point.array() + 0.5) / n_ - 0.5).matrix());
    }
    return found->second;
  }

  const std::vector<float>& values_;
  const int n_;
  const double level_;
  std::unordered_map<std::int64_t, int> vertices_;  // edge key -> vertex; only looked up, never iterated
  std::vector<Eigen::Vector3d> positions_;
  std::vector<Eigen::RowVector3i> faces_;
};

}  // namespace

Mesh isosurface(const std::vector<float>& values, int resolution, float level) {
  if (resolution < 2) throw GeometryError("isosurface: resolution " + std::to_string(resolution) + " is below 2");
  const auto n = static_cast<std::uint64_t>(resolution);
  if (values.size() % (n * n) != 0 || values.size() / (n * n) != n) {
    throw GeometryError("isosurface: " + std::to_string(values.size()) + " values for a grid of " +
                        std::to_string(resolution) + "^3");
  }
  if (!std::isfinite(level)) throw GeometryError("isosurface: the level is NaN or infinite");
  for (size_t i = 0; i < values.size(); ++i) {
    if (!std::isfinite(values[i])) {
      throw GeometryError("isosurface: value " + std::to_string(i) + " is NaN or infinite");
    }
  }
  return TetrahedraMesher(values, resolution, level).run();
}

}  // namespace auvnet::geometry
