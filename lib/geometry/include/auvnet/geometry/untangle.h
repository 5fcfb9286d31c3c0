#pragma once
// Untangling a UV map: moves texture coordinates as little as it can so that no triangle is flipped
// or collapsed (a locally injective map), by minimising a regularised Winslow energy (Garanzha et
// al. 2021, "Foldover-free maps in 50 lines of code") plus a term that holds every vertex near its
// given UV.
//
// Method. Per triangle, with J the 2 x 2 Jacobian from a reference triangle to its UV triangle,
//   f_eps(J) = (1 - theta) tr(J^T J) / chi(det J, eps) + theta (det^2 J + 1) / chi(det J, eps),
//   chi(D, eps) = (D + sqrt(eps^2 + D^2)) / 2,
// weighted by the reference area, plus fidelity * sum_v m_v |u_v - u_v^given|^2 / h^2 (m_v a third
// of the reference area around v, h^2 the mean reference area). eps starts at 1 and shrinks over
// the outer iterations as in the paper (but at least by eps_decay each time), each minimised with
// L-BFGS; it stops when no triangle is flipped and the energy has settled. The reference of a triangle is its given UV triangle when that
// one is well oriented and well shaped (so the parts of the map that are already fine sit at a
// minimum and do not move), else its 3D triangle scaled to the map's UV / 3D area ratio (an
// equilateral triangle of the same mean edge length when either is a sliver).
//
// Only a neighbourhood of the bad (flipped or collapsed) triangles moves: `rings` rings of vertices
// around them, doubled while bad triangles remain, then the whole map. Everything else keeps its
// UV exactly.
//
// Boundary: FREE. Nothing is pinned; the fidelity term anchors the map, so the faces may form any
// number of components, with any number of holes, and need not be discs: no boundary is fixed or
// even looked for. Orientation: a triangle is flipped when its UV orientation disagrees with the
// prevailing one (the sign of the total signed UV area) of the whole map or of its connected
// component (UntangleOptions::orientation). Faces whose UV corners repeat an index can never have
// area, and faces without area in 3D (at most 1e-14 of the total) have no direction to keep: both
// are left out (counted in UntangleReport::degenerate) and may stay collapsed.
#include <Eigen/Core>
#include <limits>

namespace auvnet::geometry {

enum class UntangleOrientation {
  // Every triangle agrees with the whole map's prevailing orientation: a component mirrored
  // against it is first reflected across its principal axis, then untangled with the rest.
  map,
  component,  // each connected component (faces sharing UV vertices) keeps its own prevailing orientation
};

struct UntangleOptions {
  double fidelity = 3.0;        // weight of the term that holds vertices at their given UV
  double theta = 1.0 / 128.0;   // share of the area term in f_eps (the paper's value)
  double max_aspect = 10.0;     // reference triangles more elongated than this become equilateral
  int rings = 2;                // vertex rings around bad triangles free to move in the first attempt
  int attempts = 5;             // region growths (rings doubled each time; the last frees everything)
  int outer_iterations = 30;    // eps steps per attempt
  int inner_iterations = 100;   // L-BFGS iterations per eps step
  double eps_decay = 0.5;       // eps shrinks at least by this factor per step (the paper's rule may shrink it more)
  double settle = 1e-4;         // relative energy change below which the map has settled
  UntangleOrientation orientation = UntangleOrientation::map;
  // An optional box the UVs should stay in (e.g. [0, 1]^2 of a texture): a quadratic penalty of
  // weight box_weight on the distance outside it. Off when lo > hi (the default).
  Eigen::Vector2d box_lo = Eigen::Vector2d::Constant(std::numeric_limits<double>::infinity());
  Eigen::Vector2d box_hi = Eigen::Vector2d::Constant(-std::numeric_limits<double>::infinity());
  double box_weight = 100.0;
  // A bound on the time: face terms evaluated in all (about 25 ns each on one core, so 2e8 is some
  // 5 s); folds still left then stay (UntangleReport::bad_after).
  double work_limit = 2e8;
  int threads = 1;  // threads over triangles for one energy evaluation (the result does not depend on it)
};

struct UntangleReport {
  long faces = 0;              // faces given
  long degenerate = 0;         // left out: a repeated UV index, or no area in 3D
  long reflected = 0;          // UV rows of components reflected to agree with the map's orientation
  long bad_before = 0;         // flipped or collapsed faces before (after any reflection)
  long bad_after = 0;          // ... and after (0 on success)
  long moved_vertices = 0;     // vertices that were free to move in the last attempt
  int attempts = 0, outer_iterations = 0, evaluations = 0;
  double max_displacement = 0, mean_displacement = 0;  // |u - u_given| over the referenced UV rows
};

// Untangles the UVs of the faces.
//   V        #V by 3 vertex positions (the reference shapes of badly mapped triangles)
//   F        #F by 3 indices into V
//   UV       #UV by 2 texture coordinates (rows not used by FUV are returned as they are)
//   FUV      #F by 3 indices into UV
//   options  see UntangleOptions
//   report   optional: what happened
//   returns  #UV by 2 untangled texture coordinates
// Throws GeometryError when the shapes do not match, an index is out of range or a used position
// or texture coordinate is not finite.
Eigen::MatrixXd untangle_uv(const Eigen::MatrixXd& V, const Eigen::MatrixXi& F, const Eigen::MatrixXd& UV,
                            const Eigen::MatrixXi& FUV, const UntangleOptions& options = {},
                            UntangleReport* report = nullptr);

// Twice the signed area of each UV triangle (positive: counter-clockwise).
//   returns  #F list
Eigen::VectorXd signed_uv_areas(const Eigen::MatrixXd& UV, const Eigen::MatrixXi& FUV);

}  // namespace auvnet::geometry
