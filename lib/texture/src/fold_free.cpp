#include "auvnet/texture/fold_free.h"

#include <algorithm>
#include <exception>
#include <string>
#include <thread>

#include "auvnet/common/stopwatch.h"
#include "auvnet/geometry/error.h"
#include "auvnet/geometry/uv_cuts.h"

namespace auvnet::texture {

namespace {

// Chart k's faces and the UV rows they use, renumbered from 0.
struct ChartProblem {
  Eigen::MatrixXi F, FUV;
  Eigen::MatrixXd UV;
  std::vector<int> rows;   // local UV row -> row of the whole mesh's UV
  std::vector<int> faces;  // local face -> face of the whole mesh
};

// What one chart's step gives: its cut (more UV rows, shared less) and untangled coordinates.
struct ChartResult {
  Eigen::MatrixXi FUV;  // local faces, indices into UV
  Eigen::MatrixXd UV;   // the chart's rows, then the copies the cut made
  long cut_edges = 0, opened = 0;
};

ChartProblem chart_problem(const Eigen::MatrixXi& F, const Eigen::MatrixXd& UV, const Eigen::MatrixXi& FUV,
                           const Eigen::VectorXi& face_chart, int chart) {
  ChartProblem p;
  const Eigen::Index faces = (face_chart.array() == chart).count();
  p.F.resize(faces, 3);
  p.FUV.resize(faces, 3);
  std::vector<int> local(static_cast<size_t>(UV.rows()), -1);
  Eigen::Index row = 0;
  for (Eigen::Index f = 0; f < F.rows(); ++f) {
    if (face_chart[f] != chart) continue;
    p.F.row(row) = F.row(f);
    p.faces.push_back(static_cast<int>(f));
    for (int c = 0; c < 3; ++c) {
      const int uv = FUV(f, c);
      if (uv < 0 || uv >= UV.rows()) {
        throw geometry::GeometryError("fold-free charts: face " + std::to_string(f) + " names texture coordinate " +
                                      std::to_string(uv) + " of " + std::to_string(UV.rows()));
      }
      int& l = local[static_cast<size_t>(uv)];
      if (l < 0) {
        l = static_cast<int>(p.rows.size());
        p.rows.push_back(uv);
      }
      p.FUV(row, c) = l;
    }
    ++row;
  }
  p.UV.resize(static_cast<Eigen::Index>(p.rows.size()), 2);
  for (size_t i = 0; i < p.rows.size(); ++i) p.UV.row(static_cast<Eigen::Index>(i)) = UV.row(p.rows[i]);
  return p;
}

}  // namespace

ChartUvs fold_free_charts(const Eigen::MatrixXd& V, const Eigen::MatrixXi& F, const Eigen::MatrixXd& UV,
                                 const Eigen::MatrixXi& FUV, const Eigen::VectorXi& face_chart, int charts,
                                 const geometry::UntangleOptions& options, int threads, FoldFreeReport* report) {
  Stopwatch clock;
  if (FUV.rows() != F.rows() || face_chart.size() != F.rows() || UV.cols() != 2) {
    throw geometry::GeometryError("fold-free charts: " + std::to_string(F.rows()) + " faces but " +
                                  std::to_string(FUV.rows()) + " UV faces, " + std::to_string(face_chart.size()) +
                                  " face charts and " + std::to_string(UV.cols()) + " UV columns (want 2)");
  }
  // Every UV row must belong to one chart, or two charts would pull it their own ways.
  std::vector<int> owner(static_cast<size_t>(UV.rows()), -1);
  for (Eigen::Index f = 0; f < F.rows(); ++f) {
    for (int c = 0; c < 3; ++c) {
      const int uv = FUV(f, c);
      if (uv < 0 || uv >= UV.rows()) continue;  // reported by chart_problem
      int& o = owner[static_cast<size_t>(uv)];
      if (o >= 0 && o != face_chart[f]) {
        throw geometry::GeometryError("fold-free charts: texture coordinate " + std::to_string(uv) +
                                      " is used by charts " + std::to_string(o) + " and " +
                                      std::to_string(face_chart[f]) + " (split the seams first)");
      }
      o = face_chart[f];
    }
  }
  geometry::UntangleOptions chart_options = options;
  chart_options.box_lo = Eigen::Vector2d::Zero();
  chart_options.box_hi = Eigen::Vector2d::Ones();
  chart_options.threads = std::max(1, threads / std::max(1, charts));

  std::vector<geometry::UntangleReport> reports(static_cast<size_t>(std::max(0, charts)));
  std::vector<ChartProblem> problems(reports.size());
  std::vector<ChartResult> results(reports.size());
  std::vector<std::exception_ptr> errors(reports.size());
  auto run = [&](int k) {
    try {
      ChartProblem& p = problems[static_cast<size_t>(k)];
      p = chart_problem(F, UV, FUV, face_chart, k);
      const geometry::UvCut cut = geometry::cut_for_injectivity(p.UV, p.FUV);
      ChartResult& r = results[static_cast<size_t>(k)];
      r.UV = geometry::untangle_uv(V, p.F, cut.UV, cut.FUV, chart_options, &reports[static_cast<size_t>(k)]);
      r.FUV = cut.FUV;
      r.cut_edges = cut.cut_edges;
      r.opened = cut.opened;
    } catch (const geometry::GeometryError& e) {
      errors[static_cast<size_t>(k)] =
          std::make_exception_ptr(geometry::GeometryError("chart " + std::to_string(k) + ": " + e.what()));
    } catch (...) {
      errors[static_cast<size_t>(k)] = std::current_exception();
    }
  };
  // Charts side by side (each writes only its own slots), at most `threads` at a time.
  const int parallel = std::max(1, std::min(threads, charts));
  for (int first = 0; first < charts; first += parallel) {
    std::vector<std::thread> workers;
    for (int k = first + 1; k < std::min(charts, first + parallel); ++k) workers.emplace_back(run, k);
    run(first);
    for (std::thread& worker : workers) worker.join();
  }
  for (const std::exception_ptr& error : errors) {
    if (error) std::rethrow_exception(error);
  }
  // The charts' rows back in place; the copies from the cuts after all given rows.
  ChartUvs out;
  out.FUV = FUV;
  Eigen::Index rows = UV.rows();
  for (const ChartResult& r : results) rows += r.UV.rows();
  out.UV.resize(rows, 2);
  out.UV.topRows(UV.rows()) = UV;
  rows = UV.rows();
  long cut_edges = 0, opened = 0;
  for (size_t k = 0; k < results.size(); ++k) {
    const ChartProblem& p = problems[k];
    const ChartResult& r = results[k];
    std::vector<int> global(static_cast<size_t>(r.UV.rows()));
    for (Eigen::Index i = 0; i < r.UV.rows(); ++i) {
      global[static_cast<size_t>(i)] = i < static_cast<Eigen::Index>(p.rows.size()) ? p.rows[static_cast<size_t>(i)]
                                                                                    : static_cast<int>(rows++);
      out.UV.row(global[static_cast<size_t>(i)]) = r.UV.row(i);
    }
    for (size_t j = 0; j < p.faces.size(); ++j) {
      for (int c = 0; c < 3; ++c) out.FUV(p.faces[j], c) = global[static_cast<size_t>(r.FUV(static_cast<Eigen::Index>(j), c))];
    }
    cut_edges += r.cut_edges;
    opened += r.opened;
  }
  out.UV.conservativeResize(rows, 2);
  if (report) {
    report->cut_edges = cut_edges;
    report->opened = opened;
    report->charts = std::move(reports);
    report->seconds = clock.elapsed();
  }
  return out;
}

}  // namespace auvnet::texture
