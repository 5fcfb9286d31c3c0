#include "auvnet/geometry/untangle.h"

#include <Eigen/Dense>
#include <algorithm>
#include <cmath>
#include <deque>
#include <numeric>
#include <string>
#include <thread>
#include <vector>

#include "auvnet/geometry/error.h"

namespace auvnet::geometry {

namespace {

double cross2(const Eigen::Vector2d& a, const Eigen::Vector2d& b) { return a.x() * b.y() - a.y() * b.x(); }

// chi(D, eps) of the paper, in a form that loses no digits for D < 0.
double chi(double d, double eps) {
  const double r = std::sqrt(eps * eps + d * d);
  return d > 0 ? 0.5 * (d + r) : 0.5 * eps * eps / (r - d);
}

double chi_deriv(double d, double eps) { return 0.5 + 0.5 * d / std::sqrt(eps * eps + d * d); }

// Longest edge times perimeter over 4 sqrt(3) times the area: 1 for an equilateral triangle,
// infinite for a flipped or flat one.
double aspect(const Eigen::Vector2d& a, const Eigen::Vector2d& b, const Eigen::Vector2d& c) {
  const double area = 0.5 * cross2(b - a, c - a);
  if (!(area > 0)) return std::numeric_limits<double>::infinity();
  const double l1 = (b - a).norm(), l2 = (c - b).norm(), l3 = (a - c).norm();
  return std::max({l1, l2, l3}) * (l1 + l2 + l3) / (4.0 * std::sqrt(3.0) * area);
}

struct Face {
  int v[3] = {0, 0, 0};  // local vertex indices
  Eigen::Matrix2d G;     // inverse of the reference edge matrix: J = [u1 - u0, u2 - u0] G
  double weight = 0;     // reference area
};

// Equilateral triangle of edge length `edge`, counter-clockwise.
Eigen::Matrix2d equilateral_edges(double edge) {
  Eigen::Matrix2d E;
  E << edge, 0.5 * edge, 0.0, 0.5 * std::sqrt(3.0) * edge;
  return E;
}

// The sub-problem in normalised coordinates: every used UV row is a local vertex, centred, divided
// by the mean UV face size and mirrored where its component's (or the map's) orientation is
// clockwise, so that every face should end up counter-clockwise.
struct Problem {
  std::vector<int> rows;                 // local vertex -> UV row
  std::vector<Face> faces;               // faces with distinct UV corners
  std::vector<Eigen::Vector2d> target;   // the given UVs, normalised
  std::vector<double> sign;              // +1 or -1 (x mirrored) per local vertex
  std::vector<char> reflected;           // in a component reflected to agree with the map
  std::vector<double> mass;              // a third of the reference area around each vertex
  std::vector<std::vector<int>> vertex_faces;
  Eigen::Vector2d centre = Eigen::Vector2d::Zero();
  double scale = 1;                      // UV units per normalised unit
  long degenerate = 0;

  Eigen::Vector2d normalise(int v, const Eigen::Vector2d& uv) const {
    Eigen::Vector2d p = (uv - centre) / scale;
    p.x() *= sign[static_cast<size_t>(v)];
    return p;
  }
  Eigen::Vector2d restore(int v, Eigen::Vector2d p) const {
    p.x() *= sign[static_cast<size_t>(v)];
    return p * scale + centre;
  }
};

void check_inputs(const Eigen::MatrixXd& V, const Eigen::MatrixXi& F, const Eigen::MatrixXd& UV,
                  const Eigen::MatrixXi& FUV) {
  const std::string what = "untangle_uv: ";
  if (V.cols() != 3) throw GeometryError(what + "V has " + std::to_string(V.cols()) + " columns, not 3");
  if (F.cols() != 3) throw GeometryError(what + "F has " + std::to_string(F.cols()) + " columns, not 3");
  if (UV.cols() != 2) throw GeometryError(what + "UV has " + std::to_string(UV.cols()) + " columns, not 2");
  if (FUV.cols() != 3 || FUV.rows() != F.rows()) {
    throw GeometryError(what + "FUV is " + std::to_string(FUV.rows()) + " by " + std::to_string(FUV.cols()) +
                        ", not " + std::to_string(F.rows()) + " (the faces of F) by 3");
  }
  for (Eigen::Index f = 0; f < F.rows(); ++f) {
    for (int c = 0; c < 3; ++c) {
      if (F(f, c) < 0 || F(f, c) >= V.rows()) {
        throw GeometryError(what + "face " + std::to_string(f) + " names vertex " + std::to_string(F(f, c)) +
                            " of " + std::to_string(V.rows()));
      }
      if (FUV(f, c) < 0 || FUV(f, c) >= UV.rows()) {
        throw GeometryError(what + "face " + std::to_string(f) + " names texture coordinate " +
                            std::to_string(FUV(f, c)) + " of " + std::to_string(UV.rows()));
      }
      if (!V.row(F(f, c)).allFinite()) {
        throw GeometryError(what + "vertex " + std::to_string(F(f, c)) + " (face " + std::to_string(f) +
                            ") is not finite");
      }
      if (!UV.row(FUV(f, c)).allFinite()) {
        throw GeometryError(what + "texture coordinate " + std::to_string(FUV(f, c)) + " (face " +
                            std::to_string(f) + ") is not finite");
      }
    }
  }
}

// Union-find root with path halving.
int root(std::vector<int>& parent, int v) {
  while (parent[static_cast<size_t>(v)] != v) {
    parent[static_cast<size_t>(v)] = parent[static_cast<size_t>(parent[static_cast<size_t>(v)])];
    v = parent[static_cast<size_t>(v)];
  }
  return v;
}

Problem build_problem(const Eigen::MatrixXd& V, const Eigen::MatrixXi& F, const Eigen::MatrixXd& UV,
                      const Eigen::MatrixXi& FUV, const UntangleOptions& options) {
  Problem p;
  std::vector<int> local(static_cast<size_t>(UV.rows()), -1);
  Eigen::MatrixXi L(F.rows(), 3);
  for (Eigen::Index f = 0; f < F.rows(); ++f) {
    for (int c = 0; c < 3; ++c) {
      int& l = local[static_cast<size_t>(FUV(f, c))];
      if (l < 0) {
        l = static_cast<int>(p.rows.size());
        p.rows.push_back(FUV(f, c));
      }
      L(f, c) = l;
    }
  }
  const size_t n = p.rows.size();
  // Components: faces joined by shared UV vertices.
  std::vector<int> parent(n);
  std::iota(parent.begin(), parent.end(), 0);
  for (Eigen::Index f = 0; f < F.rows(); ++f) {
    for (int c = 1; c < 3; ++c) parent[static_cast<size_t>(root(parent, L(f, c)))] = root(parent, L(f, 0));
  }
  std::vector<int> component(n);
  for (size_t v = 0; v < n; ++v) component[v] = root(parent, static_cast<int>(v));
  // Orientation: the sign of the signed UV area, of each component and of the whole map.
  std::vector<double> signed_area(n, 0.0);
  double map_signed = 0, uv_area = 0, area3 = 0;
  for (Eigen::Index f = 0; f < F.rows(); ++f) {
    const Eigen::Vector2d a = UV.row(FUV(f, 0)), b = UV.row(FUV(f, 1)), c = UV.row(FUV(f, 2));
    const double a2 = cross2(b - a, c - a);
    signed_area[static_cast<size_t>(component[static_cast<size_t>(L(f, 0))])] += a2;
    map_signed += a2;
    uv_area += 0.5 * std::abs(a2);
    const Eigen::Vector3d p0 = V.row(F(f, 0)), p1 = V.row(F(f, 1)), p2 = V.row(F(f, 2));
    area3 += 0.5 * (p1 - p0).cross(p2 - p0).norm();
  }
  const double map_sign = map_signed < 0 ? -1.0 : 1.0;
  std::vector<Eigen::Vector2d> given(n);
  for (size_t v = 0; v < n; ++v) given[v] = UV.row(p.rows[v]).transpose();
  p.sign.resize(n);
  p.reflected.assign(n, 0);
  if (options.orientation == UntangleOrientation::component) {
    for (size_t v = 0; v < n; ++v) p.sign[v] = signed_area[static_cast<size_t>(component[v])] < 0 ? -1.0 : 1.0;
  } else {
    // A component mirrored against the map is first reflected across its own principal axis (the
    // line through its centroid that the reflection moves its vertices least from), so that it
    // need not be pulled through itself.
    std::vector<Eigen::Vector2d> mean(n, Eigen::Vector2d::Zero());
    std::vector<Eigen::Matrix2d> moment(n, Eigen::Matrix2d::Zero());
    std::vector<double> count(n, 0.0);
    for (size_t v = 0; v < n; ++v) {
      const size_t k = static_cast<size_t>(component[v]);
      mean[k] += given[v];
      moment[k] += given[v] * given[v].transpose();
      count[k] += 1;
    }
    std::vector<Eigen::Matrix2d> reflection(n, Eigen::Matrix2d::Identity());
    for (size_t k = 0; k < n; ++k) {
      if (count[k] == 0 || (signed_area[k] < 0 ? -1.0 : 1.0) == map_sign || signed_area[k] == 0) continue;
      mean[k] /= count[k];
      const Eigen::Matrix2d covariance = moment[k] / count[k] - mean[k] * mean[k].transpose();
      const double angle = 0.5 * std::atan2(2.0 * covariance(0, 1), covariance(0, 0) - covariance(1, 1));
      const Eigen::Vector2d axis(std::cos(angle), std::sin(angle));
      reflection[k] = 2.0 * axis * axis.transpose() - Eigen::Matrix2d::Identity();
    }
    for (size_t v = 0; v < n; ++v) {
      const size_t k = static_cast<size_t>(component[v]);
      p.sign[v] = map_sign;
      if (reflection[k] != Eigen::Matrix2d::Identity()) {
        given[v] = mean[k] + reflection[k] * (given[v] - mean[k]);
        p.reflected[v] = 1;
      }
    }
  }
  Eigen::Vector2d sum = Eigen::Vector2d::Zero();
  for (size_t v = 0; v < n; ++v) sum += given[v];
  p.centre = n > 0 ? Eigen::Vector2d(sum / static_cast<double>(n)) : Eigen::Vector2d::Zero();
  // Normalised units: the mean UV face has area 1 (the 3D faces' when the UVs have no area).
  const double faces = static_cast<double>(std::max<Eigen::Index>(1, F.rows()));
  const double mean_uv = uv_area / faces, mean_3d = area3 / faces;
  double scale3 = 1.0;  // 3D length -> normalised length
  if (mean_uv > 0) {
    p.scale = std::sqrt(mean_uv);
    scale3 = area3 > 0 ? std::sqrt(uv_area / area3) / p.scale : 1.0;
  } else if (mean_3d > 0) {
    p.scale = std::sqrt(mean_3d);
  }
  p.target.resize(n);
  for (size_t v = 0; v < n; ++v) p.target[v] = p.normalise(static_cast<int>(v), given[v]);

  const double fallback_edge = std::sqrt(4.0 / std::sqrt(3.0));  // equilateral of area 1
  p.mass.assign(n, 0.0);
  p.vertex_faces.assign(n, {});
  for (Eigen::Index f = 0; f < F.rows(); ++f) {
    // No area to give a direction: a repeated corner, or no area in 3D (as uv_distortion leaves out).
    const Eigen::Vector3d q0 = V.row(F(f, 0)), q1 = V.row(F(f, 1)), q2 = V.row(F(f, 2));
    if (L(f, 0) == L(f, 1) || L(f, 1) == L(f, 2) || L(f, 0) == L(f, 2) ||
        0.5 * (q1 - q0).cross(q2 - q0).norm() <= 1e-14 * area3) {
      ++p.degenerate;
      continue;
    }
    Face face;
    for (int c = 0; c < 3; ++c) face.v[c] = L(f, c);
    const Eigen::Vector2d a = p.target[static_cast<size_t>(face.v[0])], b = p.target[static_cast<size_t>(face.v[1])],
                          c = p.target[static_cast<size_t>(face.v[2])];
    Eigen::Matrix2d E;  // reference edges as columns
    if (aspect(a, b, c) <= options.max_aspect) {
      E.col(0) = b - a;
      E.col(1) = c - a;
    } else {
      const Eigen::Vector3d p0 = V.row(F(f, 0)), p1 = V.row(F(f, 1)), p2 = V.row(F(f, 2));
      const Eigen::Vector3d e1 = (p1 - p0) * scale3, e2 = (p2 - p0) * scale3;
      const double l1 = e1.norm();
      bool usable = l1 > 0;
      if (usable) {
        const Eigen::Vector3d x = e1 / l1;
        E << l1, e2.dot(x), 0.0, (e2 - e2.dot(x) * x).norm();
        usable = aspect(Eigen::Vector2d::Zero(), E.col(0), E.col(1)) <= options.max_aspect;
      }
      if (!usable) {
        const double mean_edge = (e1.norm() + e2.norm() + (e2 - e1).norm()) / 3.0;
        E = equilateral_edges(mean_edge > 1e-9 ? mean_edge : fallback_edge);
      }
    }
    face.weight = 0.5 * E.determinant();
    face.G = E.inverse();
    const int index = static_cast<int>(p.faces.size());
    for (int c = 0; c < 3; ++c) {
      p.mass[static_cast<size_t>(face.v[c])] += face.weight / 3.0;
      p.vertex_faces[static_cast<size_t>(face.v[c])].push_back(index);
    }
    p.faces.push_back(face);
  }
  return p;
}

// Determinant of each face's Jacobian at positions X (2 per local vertex).
double face_det(const Face& face, const std::vector<Eigen::Vector2d>& X) {
  const Eigen::Vector2d& u0 = X[static_cast<size_t>(face.v[0])];
  return cross2(X[static_cast<size_t>(face.v[1])] - u0, X[static_cast<size_t>(face.v[2])] - u0) * face.G.determinant();
}

// The energy over the faces that touch a free vertex, with the fidelity and box terms of the free
// vertices. x holds the free vertices' coordinates (2 each, in `free` order).
class Energy {
 public:
  Energy(const Problem& problem, const UntangleOptions& options, std::vector<Eigen::Vector2d>& X,
         const std::vector<int>& free)
      : p_(problem), o_(options), X_(X), free_(free), slot_(X.size(), -1) {
    for (size_t k = 0; k < free.size(); ++k) slot_[static_cast<size_t>(free[k])] = static_cast<int>(k);
    std::vector<char> seen(p_.faces.size(), 0);
    for (int v : free) {
      for (int f : p_.vertex_faces[static_cast<size_t>(v)]) {
        if (!seen[static_cast<size_t>(f)]) {
          seen[static_cast<size_t>(f)] = 1;
          active_.push_back(f);
        }
      }
    }
    std::sort(active_.begin(), active_.end());
    box_ = o_.box_lo.x() <= o_.box_hi.x() && o_.box_lo.y() <= o_.box_hi.y();
  }

  Eigen::VectorXd get() const {
    Eigen::VectorXd x(2 * static_cast<Eigen::Index>(free_.size()));
    for (size_t k = 0; k < free_.size(); ++k) x.segment<2>(2 * static_cast<Eigen::Index>(k)) = X_[static_cast<size_t>(free_[k])];
    return x;
  }
  void set(const Eigen::VectorXd& x) {
    for (size_t k = 0; k < free_.size(); ++k) X_[static_cast<size_t>(free_[k])] = x.segment<2>(2 * static_cast<Eigen::Index>(k));
  }

  // Energy at x (which becomes the current positions); its gradient into g.
  double operator()(const Eigen::VectorXd& x, Eigen::VectorXd& g) {
    set(x);
    ++evaluations;
    g.setZero(x.size());
    const size_t faces = active_.size();
    // A fixed split into chunks, summed in chunk order: the same sums whatever the thread count.
    const int chunks = faces >= 8192 ? 8 : 1;
    const int threads = std::min(chunks, std::max(1, o_.threads));
    std::vector<Eigen::VectorXd> grads(static_cast<size_t>(chunks));
    std::vector<double> energy(static_cast<size_t>(chunks), 0.0), dmin(static_cast<size_t>(chunks), INFINITY);
    std::vector<long> inverted(static_cast<size_t>(chunks), 0);
    auto chunk = [&](int c) {
      Eigen::VectorXd& G = c == 0 ? g : grads[static_cast<size_t>(c)];
      if (c > 0) G.setZero(x.size());
      const size_t begin = faces * static_cast<size_t>(c) / static_cast<size_t>(chunks);
      const size_t end = faces * static_cast<size_t>(c + 1) / static_cast<size_t>(chunks);
      for (size_t i = begin; i < end; ++i) {
        energy[static_cast<size_t>(c)] += face_term(p_.faces[static_cast<size_t>(active_[i])], G,
                                                    &dmin[static_cast<size_t>(c)], &inverted[static_cast<size_t>(c)]);
      }
    };
    auto work = [&](int t) {
      for (int c = t; c < chunks; c += threads) chunk(c);
    };
    std::vector<std::thread> pool;
    for (int t = 1; t < threads; ++t) pool.emplace_back(work, t);
    work(0);
    for (std::thread& thread : pool) thread.join();
    for (int c = 1; c < chunks; ++c) g += grads[static_cast<size_t>(c)];
    double total = std::accumulate(energy.begin(), energy.end(), 0.0);
    detmin = *std::min_element(dmin.begin(), dmin.end());
    this->inverted = std::accumulate(inverted.begin(), inverted.end(), 0L);
    for (size_t k = 0; k < free_.size(); ++k) {
      const size_t v = static_cast<size_t>(free_[k]);
      const Eigen::Vector2d d = X_[v] - p_.target[v];
      const double m = o_.fidelity * p_.mass[v];
      total += m * d.squaredNorm();
      g.segment<2>(2 * static_cast<Eigen::Index>(k)) += 2.0 * m * d;
      if (box_) {
        const Eigen::Vector2d out = box_excess(static_cast<int>(v));
        total += o_.box_weight * p_.mass[v] * out.squaredNorm();
        g.segment<2>(2 * static_cast<Eigen::Index>(k)) += 2.0 * o_.box_weight * p_.mass[v] * out;
      }
    }
    return total;
  }

  double eps = 1.0;
  double detmin = INFINITY;
  long inverted = 0;
  int evaluations = 0;
  size_t active_faces() const { return active_.size(); }

 private:
  // Normalised distance outside the box (signed per axis, 0 inside).
  Eigen::Vector2d box_excess(int v) const {
    Eigen::Vector2d lo = (o_.box_lo - p_.centre) / p_.scale, hi = (o_.box_hi - p_.centre) / p_.scale;
    if (p_.sign[static_cast<size_t>(v)] < 0) {
      const double l = -hi.x();
      hi.x() = -lo.x();
      lo.x() = l;
    }
    const Eigen::Vector2d& u = X_[static_cast<size_t>(v)];
    return (u - u.cwiseMax(lo).cwiseMin(hi));
  }

  double face_term(const Face& face, Eigen::VectorXd& g, double* dmin, long* inverted) const {
    const Eigen::Vector2d& u0 = X_[static_cast<size_t>(face.v[0])];
    Eigen::Matrix2d U;
    U.col(0) = X_[static_cast<size_t>(face.v[1])] - u0;
    U.col(1) = X_[static_cast<size_t>(face.v[2])] - u0;
    const Eigen::Matrix2d J = U * face.G;
    const double d = J.determinant();
    *dmin = std::min(*dmin, d);
    if (d <= 0) ++*inverted;
    const double c = chi(d, eps), dc = chi_deriv(d, eps);
    const double trace = J.squaredNorm();
    const double theta = o_.theta;
    const double f_shape = trace / c, f_area = (d * d + 1.0) / c;
    Eigen::Matrix2d K;  // d det / d J
    K << J(1, 1), -J(1, 0), -J(0, 1), J(0, 0);
    const Eigen::Matrix2d dJ = face.weight * ((1.0 - theta) * (2.0 * J - f_shape * dc * K) / c +
                                              theta * (2.0 * d - f_area * dc) / c * K);
    const Eigen::Matrix2d dU = dJ * face.G.transpose();
    const Eigen::Vector2d grad[3] = {-(dU.col(0) + dU.col(1)), dU.col(0), dU.col(1)};
    for (int i = 0; i < 3; ++i) {
      const int s = slot_[static_cast<size_t>(face.v[i])];
      if (s >= 0) g.segment<2>(2 * s) += grad[i];
    }
    return face.weight * ((1.0 - theta) * f_shape + theta * f_area);
  }

  const Problem& p_;
  const UntangleOptions& o_;
  std::vector<Eigen::Vector2d>& X_;
  const std::vector<int>& free_;
  std::vector<int> slot_;
  std::vector<int> active_;
  bool box_ = false;
};

// L-BFGS (memory 8) with a backtracking Armijo line search; x is left at the best point found.
void minimise(Energy& energy, Eigen::VectorXd& x, int max_iterations, int max_evaluations) {
  constexpr int memory = 8;
  std::deque<Eigen::VectorXd> S, Y;
  std::deque<double> rho;
  Eigen::VectorXd g, g_new, x_new, d;
  double f = energy(x, g);
  int slow = 0;
  for (int it = 0; it < max_iterations && energy.evaluations < max_evaluations; ++it) {
    if (g.lpNorm<Eigen::Infinity>() < 1e-6) break;
    // Two-loop recursion.
    d = -g;
    std::vector<double> alpha(S.size());
    for (size_t i = S.size(); i-- > 0;) {
      alpha[i] = rho[i] * S[i].dot(d);
      d -= alpha[i] * Y[i];
    }
    if (S.empty()) {
      d *= 0.1 / std::max(1e-12, g.lpNorm<Eigen::Infinity>());  // first step: a tenth of an edge
    } else {
      d *= S.back().dot(Y.back()) / Y.back().squaredNorm();
    }
    for (size_t i = 0; i < S.size(); ++i) {
      const double beta = rho[i] * Y[i].dot(d);
      d += (alpha[i] - beta) * S[i];
    }
    double slope = g.dot(d);
    if (!(slope < 0)) {  // not a descent direction: start the memory again
      S.clear();
      Y.clear();
      rho.clear();
      d = -g * (0.1 / std::max(1e-12, g.lpNorm<Eigen::Infinity>()));
      slope = g.dot(d);
    }
    double step = 1.0, f_new = f;
    bool accepted = false;
    for (int k = 0; k < 40; ++k, step *= 0.5) {
      x_new = x + step * d;
      f_new = energy(x_new, g_new);
      if (std::isfinite(f_new) && f_new <= f + 1e-4 * step * slope) {
        accepted = true;
        break;
      }
    }
    if (!accepted) {
      energy.set(x);  // back to the last good point
      if (S.empty()) break;
      S.clear();
      Y.clear();
      rho.clear();
      energy(x, g);
      continue;
    }
    const Eigen::VectorXd s = x_new - x, y = g_new - g;
    const double sy = s.dot(y);
    if (sy > 1e-12 * s.norm() * y.norm()) {
      S.push_back(s);
      Y.push_back(y);
      rho.push_back(1.0 / sy);
      if (static_cast<int>(S.size()) > memory) {
        S.pop_front();
        Y.pop_front();
        rho.pop_front();
      }
    }
    slow = (f - f_new) <= 1e-7 * std::abs(f) ? slow + 1 : 0;
    x.swap(x_new);
    g.swap(g_new);
    f = f_new;
    if (slow >= 3) break;
  }
  energy.set(x);
}

// Vertices within `rings` rings of the faces' corners.
std::vector<int> grow_region(const Problem& p, const std::vector<int>& seed_faces, int rings) {
  std::vector<int> depth(p.target.size(), -1);
  std::vector<int> region, frontier;
  for (int f : seed_faces) {
    for (int c = 0; c < 3; ++c) {
      const int v = p.faces[static_cast<size_t>(f)].v[c];
      if (depth[static_cast<size_t>(v)] < 0) {
        depth[static_cast<size_t>(v)] = 0;
        frontier.push_back(v);
      }
    }
  }
  region = frontier;
  for (int r = 1; r <= rings && !frontier.empty(); ++r) {
    std::vector<int> next;
    for (int v : frontier) {
      for (int f : p.vertex_faces[static_cast<size_t>(v)]) {
        for (int c = 0; c < 3; ++c) {
          const int w = p.faces[static_cast<size_t>(f)].v[c];
          if (depth[static_cast<size_t>(w)] < 0) {
            depth[static_cast<size_t>(w)] = r;
            next.push_back(w);
          }
        }
      }
    }
    region.insert(region.end(), next.begin(), next.end());
    frontier.swap(next);
  }
  std::sort(region.begin(), region.end());
  return region;
}

// Faces that are flipped or collapsed at X.
std::vector<int> bad_faces(const Problem& p, const std::vector<Eigen::Vector2d>& X) {
  std::vector<int> bad;
  for (size_t f = 0; f < p.faces.size(); ++f) {
    if (face_det(p.faces[f], X) <= 1e-6) bad.push_back(static_cast<int>(f));
  }
  return bad;
}

}  // namespace

Eigen::VectorXd signed_uv_areas(const Eigen::MatrixXd& UV, const Eigen::MatrixXi& FUV) {
  Eigen::VectorXd area(FUV.rows());
  for (Eigen::Index f = 0; f < FUV.rows(); ++f) {
    const Eigen::Vector2d a = UV.row(FUV(f, 0)), b = UV.row(FUV(f, 1)), c = UV.row(FUV(f, 2));
    area[f] = cross2(b - a, c - a);
  }
  return area;
}

Eigen::MatrixXd untangle_uv(const Eigen::MatrixXd& V, const Eigen::MatrixXi& F, const Eigen::MatrixXd& UV,
                            const Eigen::MatrixXi& FUV, const UntangleOptions& options, UntangleReport* report) {
  check_inputs(V, F, UV, FUV);
  UntangleReport local_report;
  UntangleReport& r = report ? *report : local_report;
  r = UntangleReport();
  r.faces = F.rows();
  Eigen::MatrixXd result = UV;
  if (F.rows() == 0) return result;
  const Problem p = build_problem(V, F, UV, FUV, options);
  r.degenerate = p.degenerate;
  r.reflected = std::count(p.reflected.begin(), p.reflected.end(), 1);
  std::vector<Eigen::Vector2d> X = p.target;
  const std::vector<int> initially_bad = bad_faces(p, X);
  // A face whose corners all sit on one point has no gradient to leave it (J = 0 is a saddle):
  // start its corners a little apart, along its reference shape.
  for (const Face& face : p.faces) {
    const Eigen::Vector2d& a = X[static_cast<size_t>(face.v[0])];
    if (a == X[static_cast<size_t>(face.v[1])] && a == X[static_cast<size_t>(face.v[2])]) {
      const Eigen::Matrix2d E = face.G.inverse();
      const Eigen::Vector2d centre = a - (E.col(0) + E.col(1)) * (1e-3 / 3.0);
      X[static_cast<size_t>(face.v[0])] = centre;
      X[static_cast<size_t>(face.v[1])] = centre + 1e-3 * E.col(0);
      X[static_cast<size_t>(face.v[2])] = centre + 1e-3 * E.col(1);
    }
  }
  r.bad_before = static_cast<long>(initially_bad.size());
  std::vector<int> bad = initially_bad;
  int rings = std::max(0, options.rings);
  double work = 0;   // face terms evaluated so far
  double eps = 1.0;  // carried from one attempt to the next: a larger region starts where the last stopped
  for (int attempt = 0; attempt < options.attempts && !bad.empty() && work < options.work_limit; ++attempt) {
    std::vector<int> free;
    if (attempt + 1 == options.attempts) {
      free.resize(X.size());
      std::iota(free.begin(), free.end(), 0);
    } else {
      std::vector<int> seeds = initially_bad;
      seeds.insert(seeds.end(), bad.begin(), bad.end());
      free = grow_region(p, seeds, rings);
      rings = std::max(1, rings * 2);
    }
    ++r.attempts;
    r.moved_vertices = static_cast<long>(free.size());
    Energy energy(p, options, X, free);
    Eigen::VectorXd x = energy.get(), g;
    // What is left of the work limit, in evaluations of this region's energy.
    const int budget = static_cast<int>(std::min<double>(
        1e9, std::max(0.0, options.work_limit - work) / static_cast<double>(std::max<size_t>(1, energy.active_faces()))));
    energy.eps = eps;
    long best_inverted = std::numeric_limits<long>::max();
    int stalled = 0;
    for (int outer = 0; outer < options.outer_iterations && energy.evaluations < budget; ++outer) {
      ++r.outer_iterations;
      const double before = energy(x, g);
      minimise(energy, x, options.inner_iterations, budget);
      const double after = energy(x, g);
      if (energy.inverted == 0 && std::abs(before - after) <= options.settle * std::abs(after)) break;
      // Folds that stay while eps is already small are for a larger region (or cannot be undone).
      stalled = energy.inverted < best_inverted ? 0 : stalled + 1;
      best_inverted = std::min(best_inverted, energy.inverted);
      if (energy.inverted > 0 && stalled >= 4 && energy.eps < 1e-3) break;
      // The paper's eps schedule (shrink eps by how much the energy still fell), at least halved.
      const double sigma = std::max(1.0 - after / before, 0.1);
      const double mu = (1.0 - sigma) * chi(energy.detmin, energy.eps);
      const double next = energy.detmin < mu ? std::max(1e-9, 2.0 * std::sqrt(mu * (mu - energy.detmin))) : 1e-9;
      energy.eps = std::max(1e-9, std::min(next, options.eps_decay * energy.eps));
    }
    energy.set(x);
    eps = energy.eps;
    r.evaluations += energy.evaluations;
    work += static_cast<double>(energy.evaluations) * static_cast<double>(energy.active_faces());
    bad = bad_faces(p, X);
  }
  r.bad_after = static_cast<long>(bad.size());
  double total = 0;
  for (size_t v = 0; v < X.size(); ++v) {
    if (X[v] == p.target[v] && !p.reflected[v]) continue;  // not moved: the given UV, without rounding
    const Eigen::Vector2d uv = p.restore(static_cast<int>(v), X[v]);
    const double moved = (uv - UV.row(p.rows[v]).transpose()).norm();
    r.max_displacement = std::max(r.max_displacement, moved);
    total += moved;
    result.row(p.rows[v]) = uv.transpose();
  }
  r.mean_displacement = X.empty() ? 0.0 : total / static_cast<double>(X.size());
  return result;
}

}  // namespace auvnet::geometry
