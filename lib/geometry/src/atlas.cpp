#include "auvnet/geometry/atlas.h"

#include <Eigen/Geometry>
#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <deque>
#include <numeric>
#include <unordered_map>
#include <vector>

#include "auvnet/geometry/error.h"

namespace auvnet::geometry {

namespace {

using Triangle2 = std::array<Eigen::Vector2d, 3>;

// The chart plane of signed axis a (0..5: +x, +y, +z, -x, -y, -z): the two other coordinates,
// ordered so that a face whose normal points along the axis is counter-clockwise.
Eigen::Vector2d project(const Eigen::Vector3d& p, int a) {
  const int k = a % 3, i = (k + 1) % 3, j = (k + 2) % 3;
  return a < 3 ? Eigen::Vector2d(p[i], p[j]) : Eigen::Vector2d(p[j], p[i]);
}

Eigen::Vector3d axis_vector(int a) {
  Eigen::Vector3d e = Eigen::Vector3d::Zero();
  e[a % 3] = a < 3 ? 1.0 : -1.0;
  return e;
}

int dominant_axis(const Eigen::Vector3d& n) {
  int k;
  n.cwiseAbs().maxCoeff(&k);
  return n[k] >= 0.0 ? k : k + 3;
}

// True when the interiors of two triangles overlap (separating-axis test). Triangles that only
// share an edge or a vertex do not: their projections on the separating axis just touch.
bool interiors_overlap(const Triangle2& a, const Triangle2& b, double tolerance) {
  for (const Triangle2* t : {&a, &b}) {
    for (int e = 0; e < 3; ++e) {
      const Eigen::Vector2d edge = (*t)[(e + 1) % 3] - (*t)[e];
      const Eigen::Vector2d axis = Eigen::Vector2d(-edge.y(), edge.x()).normalized();
      double a_lo = INFINITY, a_hi = -INFINITY, b_lo = INFINITY, b_hi = -INFINITY;
      for (int k = 0; k < 3; ++k) {
        a_lo = std::min(a_lo, axis.dot(a[k])), a_hi = std::max(a_hi, axis.dot(a[k]));
        b_lo = std::min(b_lo, axis.dot(b[k])), b_hi = std::max(b_hi, axis.dot(b[k]));
      }
      if (a_hi <= b_lo + tolerance || b_hi <= a_lo + tolerance) return false;
    }
  }
  return true;
}

// The projected triangles of one chart, bucketed in a uniform grid for overlap queries.
class ChartGrid {
 public:
  explicit ChartGrid(double cell) : cell_(cell) {}

  bool overlaps(const Triangle2& t) const {
    bool hit = false;
    visit(t, [&](std::int64_t key) {
      const auto it = cells_.find(key);
      if (it == cells_.end()) return;
      for (const int i : it->second) hit = hit || interiors_overlap(t, triangles_[i], 1e-9 * cell_);
    });
    return hit;
  }

  void add(const Triangle2& t) {
    const int index = static_cast<int>(triangles_.size());
    triangles_.push_back(t);
    visit(t, [&](std::int64_t key) { cells_[key].push_back(index); });
  }

 private:
  template <typename F>
  void visit(const Triangle2& t, F&& f) const {
    const Eigen::Vector2d lo = t[0].cwiseMin(t[1]).cwiseMin(t[2]) / cell_;
    const Eigen::Vector2d hi = t[0].cwiseMax(t[1]).cwiseMax(t[2]) / cell_;
    for (auto x = static_cast<std::int64_t>(std::floor(lo.x())); x <= static_cast<std::int64_t>(std::floor(hi.x())); ++x) {
      for (auto y = static_cast<std::int64_t>(std::floor(lo.y())); y <= static_cast<std::int64_t>(std::floor(hi.y())); ++y) {
        f((x << 32) ^ (y & 0xffffffff));
      }
    }
  }

  double cell_;
  std::vector<Triangle2> triangles_;
  std::unordered_map<std::int64_t, std::vector<int>> cells_;
};

// Face neighbours across each edge (-1 on a boundary), from matching opposite half-edges.
Eigen::MatrixXi edge_neighbours(const Eigen::MatrixXi& F) {
  std::unordered_map<std::uint64_t, int> half_edge;
  auto key = [](int a, int b) { return (static_cast<std::uint64_t>(a) << 32) | static_cast<std::uint32_t>(b); };
  for (Eigen::Index f = 0; f < F.rows(); ++f) {
    for (int k = 0; k < 3; ++k) half_edge[key(F(f, k), F(f, (k + 1) % 3))] = static_cast<int>(f);
  }
  Eigen::MatrixXi neighbour(F.rows(), 3);
  for (Eigen::Index f = 0; f < F.rows(); ++f) {
    for (int k = 0; k < 3; ++k) {
      const auto it = half_edge.find(key(F(f, (k + 1) % 3), F(f, k)));
      neighbour(f, k) = it == half_edge.end() ? -1 : it->second;
    }
  }
  return neighbour;
}

struct Chart {
  int axis = 0;
  std::vector<int> faces;
  Eigen::Vector2d lo, hi;  // bounding box in the chart plane
  bool rotated = false;    // turned a quarter so that it is wider than tall (packs in shelves)
  Eigen::Vector2d origin;  // lower-left corner of its box in the atlas, in texels
};

// Grows charts breadth-first from the lowest unassigned face, over edges, while faces look
// along the seed's axis and do not overlap the chart's projection.
std::vector<Chart> grow_charts(const Eigen::MatrixXd& V, const Eigen::MatrixXi& F, double min_cosine,
                               Eigen::VectorXi& chart_of) {
  const Eigen::MatrixXi neighbour = edge_neighbours(F);
  std::vector<Eigen::Vector3d> normal(static_cast<size_t>(F.rows()));
  double edge_sum = 0.0;
  for (Eigen::Index f = 0; f < F.rows(); ++f) {
    const Eigen::Vector3d a = V.row(F(f, 0)), b = V.row(F(f, 1)), c = V.row(F(f, 2));
    normal[f] = (b - a).cross(c - a).normalized();
    edge_sum += (b - a).norm();
  }
  const double cell = 2.0 * std::max(edge_sum / std::max<Eigen::Index>(F.rows(), 1), 1e-12);
  auto projected = [&](int f, int axis) {
    return Triangle2{project(V.row(F(f, 0)), axis), project(V.row(F(f, 1)), axis), project(V.row(F(f, 2)), axis)};
  };

  chart_of = Eigen::VectorXi::Constant(F.rows(), -1);
  std::vector<Chart> charts;
  // Faces in order, then those a chart turned away for overlap, each seeding a chart if still free.
  std::vector<int> seeds(static_cast<size_t>(F.rows()));
  std::iota(seeds.begin(), seeds.end(), 0);
  for (size_t s = 0; s < seeds.size(); ++s) {
    const int seed = seeds[s];
    if (chart_of[seed] >= 0) continue;
    Chart chart;
    // A degenerate face (NaN normal) still needs a chart: any axis will do.
    chart.axis = normal[seed].allFinite() ? dominant_axis(normal[seed]) : 2;
    const Eigen::Vector3d axis = axis_vector(chart.axis);
    const int id = static_cast<int>(charts.size());
    ChartGrid grid(cell);
    std::deque<int> queue{seed};
    chart_of[seed] = id;
    while (!queue.empty()) {
      const int f = queue.front();
      queue.pop_front();
      const Triangle2 t = projected(f, chart.axis);
      if (f != seed && grid.overlaps(t)) {
        chart_of[f] = -1;
        seeds.push_back(f);
        continue;
      }
      grid.add(t);
      chart.faces.push_back(f);
      for (int k = 0; k < 3; ++k) {
        const int g = neighbour(f, k);
        if (g < 0 || chart_of[g] >= 0 || !(normal[g].dot(axis) >= min_cosine)) continue;
        chart_of[g] = id;  // queued: no other face queues it again
        queue.push_back(g);
      }
    }
    charts.push_back(std::move(chart));
  }
  return charts;
}

// Shelf packing of the charts' boxes (tallest first) at `density` texels per unit; false when
// they do not fit in size x size.
bool pack(std::vector<Chart>& charts, const std::vector<int>& order, double density, int size, int margin) {
  double x = 0.0, y = 0.0, shelf = 0.0;
  for (const int c : order) {
    Chart& chart = charts[c];
    const Eigen::Vector2d box = (chart.hi - chart.lo) * density + Eigen::Vector2d::Constant(2.0 * margin + 1.0);
    const double w = std::ceil(box.x()), h = std::ceil(box.y());
    if (w > size) return false;
    if (x + w > size) x = 0.0, y += shelf, shelf = 0.0;
    if (y + h > size) return false;
    chart.origin = Eigen::Vector2d(x, y);
    x += w;
    shelf = std::max(shelf, h);
  }
  return true;
}

}  // namespace

Atlas make_atlas(const Eigen::MatrixXd& V, const Eigen::MatrixXi& F, const AtlasOptions& options) {
  if (options.size <= 2 * options.margin + 1 || options.margin < 0) throw GeometryError("atlas: the size is too small for the margin");
  Atlas atlas;
  std::vector<Chart> charts = grow_charts(V, F, options.min_cosine, atlas.chart);
  atlas.chart_count = static_cast<int>(charts.size());

  // Corner positions in each chart's plane, turned so that every chart is at least as wide as tall.
  Eigen::MatrixXd corner(F.rows() * 3, 2);
  double area = 0.0;
  for (Chart& chart : charts) {
    chart.lo = Eigen::Vector2d::Constant(INFINITY), chart.hi = Eigen::Vector2d::Constant(-INFINITY);
    for (const int f : chart.faces) {
      for (int k = 0; k < 3; ++k) {
        const Eigen::Vector2d q = project(V.row(F(f, k)), chart.axis);
        corner.row(3 * f + k) = q;
        chart.lo = chart.lo.cwiseMin(q), chart.hi = chart.hi.cwiseMax(q);
      }
    }
    chart.rotated = chart.hi.y() - chart.lo.y() > chart.hi.x() - chart.lo.x();
    if (chart.rotated) {  // a quarter turn, (x, y) -> (-y, x), keeps the winding
      for (const int f : chart.faces) {
        for (int k = 0; k < 3; ++k) corner.row(3 * f + k) = Eigen::RowVector2d(-corner(3 * f + k, 1), corner(3 * f + k, 0));
      }
      const Eigen::Vector2d lo = chart.lo, hi = chart.hi;
      chart.lo = Eigen::Vector2d(-hi.y(), lo.x()), chart.hi = Eigen::Vector2d(-lo.y(), hi.x());
    }
    area += (chart.hi - chart.lo).prod();
  }

  std::vector<int> order(charts.size());
  std::iota(order.begin(), order.end(), 0);
  std::stable_sort(order.begin(), order.end(), [&](int a, int b) {
    return charts[a].hi.y() - charts[a].lo.y() > charts[b].hi.y() - charts[b].lo.y();
  });
  // The densest packing that fits: bisection between 0 and the density at which the boxes'
  // area alone would fill the image.
  double fits = 0.0, fails = options.size / std::sqrt(std::max(area, 1e-300));
  for (int step = 0; step < 40; ++step) {
    const double density = 0.5 * (fits + fails);
    (pack(charts, order, density, options.size, options.margin) ? fits : fails) = density;
  }
  if (!(fits > 0.0) || !pack(charts, order, fits, options.size, options.margin)) {
    throw GeometryError("atlas: " + std::to_string(charts.size()) + " charts do not fit in " +
                        std::to_string(options.size) + "^2 texels");
  }
  atlas.texels_per_unit = fits;

  // One texture coordinate per (chart, vertex): faces of a chart share them, seams split them.
  std::unordered_map<std::uint64_t, int> uv_index;
  std::vector<Eigen::Vector2d> uvs;
  atlas.FUV.resize(F.rows(), 3);
  for (size_t c = 0; c < charts.size(); ++c) {
    const Chart& chart = charts[c];
    for (const int f : chart.faces) {
      for (int k = 0; k < 3; ++k) {
        const std::uint64_t key = (static_cast<std::uint64_t>(c) << 32) | static_cast<std::uint32_t>(F(f, k));
        const auto [it, inserted] = uv_index.emplace(key, static_cast<int>(uvs.size()));
        if (inserted) {
          const Eigen::Vector2d texel = chart.origin + Eigen::Vector2d::Constant(options.margin + 0.5) +
                                        (Eigen::Vector2d(corner.row(3 * f + k)) - chart.lo) * fits;
          uvs.push_back(texel / options.size);
        }
        atlas.FUV(f, k) = it->second;
      }
    }
  }
  atlas.UV.resize(static_cast<Eigen::Index>(uvs.size()), 2);
  for (size_t i = 0; i < uvs.size(); ++i) atlas.UV.row(static_cast<Eigen::Index>(i)) = uvs[i];
  return atlas;
}

}  // namespace auvnet::geometry
