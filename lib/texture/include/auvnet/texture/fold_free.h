#pragma once
// Fold-free charts: every chart of an aligned mesh untangled on its own (geometry/untangle.h), so
// that no UV triangle is flipped or collapsed and each texel of a chart image shows one surface
// place, while the UVs stay as close as they can to the learned ones (and so aligned).
#include <Eigen/Core>
#include <vector>

#include "auvnet/geometry/untangle.h"
#include "auvnet/texture/seams.h"

namespace auvnet::texture {

struct FoldFreeReport {
  std::vector<geometry::UntangleReport> charts;  // one per chart
  long cut_edges = 0, opened = 0;                // geometry/uv_cuts.h, all charts together
  double seconds = 0;                            // wall time of the whole step
};

// Untangles each chart's texture coordinates. Charts are independent sub-problems (each chart's
// faces with their FUV rows; split_seams gives every chart its own UV rows) and run in parallel.
// Each chart is first cut where no injective map can exist (geometry/uv_cuts.h: non-manifold and
// inconsistently oriented edges, bow-tie vertices, closed components), which adds UV rows; then
// untangled (geometry/untangle.h). A chart may have any number of components and holes: the
// untangling has a free boundary.
// Coordinates are kept inside the chart image, [0, 1]^2 (a penalty, see UntangleOptions::box_*,
// which this function sets).
//   V, F        #V by 3 positions, #F by 3 faces of the mesh
//   UV, FUV     #UV by 2 texture coordinates in their chart's image, #F by 3 indices into UV; no UV
//               row may be used by faces of two charts
//   face_chart  #F chart of each face, 0 .. charts-1
//   options     the untangling settings (box_lo and box_hi are replaced by [0, 1]^2)
//   threads     threads in all: charts run side by side, each gets its share of the rest
//   report      optional: per chart what happened, and the time
//   returns     the untangled coordinates: UV = the given rows (moved), then the rows the cuts
//               added; FUV = #F by 3, as given but for the corners moved onto those added rows
// Throws geometry::GeometryError for inconsistent inputs (naming the chart).
ChartUvs fold_free_charts(const Eigen::MatrixXd& V, const Eigen::MatrixXi& F, const Eigen::MatrixXd& UV,
                                 const Eigen::MatrixXi& FUV, const Eigen::VectorXi& face_chart, int charts,
                                 const geometry::UntangleOptions& options, int threads,
                                 FoldFreeReport* report = nullptr);

}  // namespace auvnet::texture
