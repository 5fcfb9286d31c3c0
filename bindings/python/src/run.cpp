// A trained run from Python: its maps of surface points, its exports, texture transfer between
// exported shapes, and the auv-eval report. No Torch headers here (the texture and eval layers keep
// LibTorch behind their own interfaces); the run's preset is read in fit.cpp.
#include <pybind11/eigen.h>
#include <pybind11/stl.h>
#include <pybind11/stl/filesystem.h>

#include <optional>

#include "auvnet/eval/eval_run.h"
#include "auvnet/geometry/dataset.h"
#include "auvnet/texture/chart_frames.h"
#include "auvnet/texture/error.h"
#include "auvnet/texture/export_run.h"
#include "auvnet/texture/surface_mapper.h"
#include "auvnet/texture/transfer.h"
#include "bindings.h"

namespace auvnet::python {

namespace geo = auvnet::geometry;
namespace tex = auvnet::texture;
namespace fs = std::filesystem;
using namespace pybind11::literals;

namespace {

// A run folder made by fit() or auv-fit, loaded for inference on the CPU. Its chart frames (each
// chart's box in UV space, RUN/chart_frames.json) are read, or fitted and written as auv-export
// does, the first time texture coordinates are asked for.
class Run {
 public:
  Run(const fs::path& folder, int threads)
      : folder_(folder), threads_(threads), mapper_(folder, threads), resolution_(run_voxel_resolution(folder)) {}

  const fs::path& folder() const { return folder_; }
  int threads() const { return threads_; }
  int charts() const { return mapper_.charts(); }
  int voxel_resolution() const { return resolution_; }
  const fs::path& dataset() const { return mapper_.dataset(); }

  // Chart and UV of each point (GIL released by the caller).
  std::pair<Eigen::VectorXi, Eigen::MatrixXd> map_points(const geo::VoxelGrid& voxels, const Eigen::MatrixXd& points,
                                                         const Eigen::MatrixXd& normals, bool raw) {
    const tex::SurfaceMaps maps = mapper_.map(voxels, points, normals, tex::Wanted::both);
    Eigen::VectorXi chart = tex::chart_of(maps.masks);
    if (raw) return {chart, maps.uv};
    if (!frames_) frames_ = tex::run_chart_frames(mapper_, folder_);
    Eigen::MatrixXd coords(points.rows(), 2);
    for (Eigen::Index i = 0; i < points.rows(); ++i) {
      coords.row(i) = frames_->to_texture(chart[i], maps.uv.row(i).transpose());
    }
    return {chart, coords};
  }

 private:
  fs::path folder_;
  int threads_;
  tex::SurfaceMapper mapper_;
  int resolution_;
  std::optional<tex::ChartFrames> frames_;
};

geo::VoxelGrid voxels_from_numpy(const py::array_t<float, py::array::c_style | py::array::forcecast>& array) {
  const py::ssize_t r = array.ndim() == 4 ? array.shape(0) : 0;
  if (r == 0 || array.shape(1) != r || array.shape(2) != r || array.shape(3) != geo::VoxelGrid::kChannels) {
    throw tex::TextureError("voxels: expected an R x R x R x 5 array (voxelize(), or a dataset's voxel_color)");
  }
  geo::VoxelGrid grid;
  grid.resolution = static_cast<int>(r);
  grid.values.assign(array.data(), array.data() + array.size());
  return grid;
}

// map_points' arguments to the points, normals and voxel grid of one shape.
struct MapInput {
  Eigen::MatrixXd points, normals;
  geo::VoxelGrid voxels;
};

MapInput map_input(const Run& run, const py::object& points, const std::optional<Eigen::MatrixXd>& normals,
                   const std::optional<std::string>& shape, const std::optional<py::array>& voxels) {
  MapInput input;
  const bool is_cloud = py::isinstance<geo::PointCloud>(points);
  if (is_cloud) {
    const auto& cloud = points.cast<const geo::PointCloud&>();
    input.points = cloud.points.cast<double>();
    input.normals = cloud.normals.cast<double>();
    if (!shape && !voxels) input.voxels = geo::voxelize(cloud, run.voxel_resolution());
  } else {
    input.points = points.cast<Eigen::MatrixXd>();
    if (!normals) throw tex::TextureError("map_points: give the points' normals (the masker uses them), or a PointCloud");
    input.normals = *normals;
    if (!shape && !voxels) {
      throw tex::TextureError("map_points: give the shape (a dataset shape's name) or its voxels, or a PointCloud");
    }
  }
  if (input.points.cols() != 3 || input.normals.rows() != input.points.rows() || input.normals.cols() != 3) {
    throw tex::TextureError("map_points: expected #P x 3 points and normals, got " + std::to_string(input.points.rows()) +
                            " x " + std::to_string(input.points.cols()) + " and " +
                            std::to_string(input.normals.rows()) + " x " + std::to_string(input.normals.cols()));
  }
  if (shape) {
    const geo::ManifestEntry* found = nullptr;
    const std::vector<geo::ManifestEntry> entries = geo::read_manifest(run.dataset());
    for (const auto& entry : entries) found = entry.name == *shape ? &entry : found;
    if (!found) throw tex::TextureError(run.dataset().string() + ": no shape '" + *shape + "'");
    input.voxels = geo::read_shape(run.dataset() / found->file).voxels;
  }
  if (voxels) input.voxels = voxels_from_numpy(*voxels);
  return input;
}

std::vector<std::string> exported_folders(const Run& run, const std::vector<std::string>& shapes, const fs::path& out,
                                          int size, const std::string& frame, bool fold_free,
                                          const std::optional<fs::path>& dataset) {
  tex::ExportOptions options;
  options.run = run.folder();
  options.out = out;
  options.shapes = shapes;
  options.texture.size = size;
  options.texture.fold_free = fold_free;
  options.threads = run.threads();
  if (dataset) options.dataset = *dataset;
  if (frame != "normalised" && frame != "source") {
    throw tex::TextureError("export: frame must be 'normalised' or 'source', got '" + frame + "'");
  }
  options.frame = frame == "source" ? tex::ExportFrame::source : tex::ExportFrame::normalised;
  std::vector<tex::ExportedShapeReport> reports;
  {
    py::gil_scoped_release release;
    reports = tex::export_run(options, {});
  }
  std::vector<std::string> folders;
  for (const auto& report : reports) {
    if (!report.failure.empty()) throw tex::TextureError(report.failure);
    folders.push_back((out / report.name).string());
  }
  return folders;
}

py::object evaluate(const fs::path& run, const std::optional<fs::path>& dataset, const std::optional<fs::path>& labels_dir,
                    const std::string& labels_name, const std::vector<std::string>& exemplars, int exemplar_count,
                    const std::vector<std::string>& shapes, int points, std::uint64_t seed, int label_size,
                    int overlap_resolution, double overlap_distance, bool raw_uv, int threads,
                    const std::optional<fs::path>& images, const Callback& on_shape, const Callback& message) {
  eval::EvalOptions options;
  options.run = run;
  if (dataset) options.dataset = *dataset;
  if (labels_dir) options.labels_dir = *labels_dir;
  options.labels_name = labels_name;
  options.exemplars = exemplars;
  options.exemplar_count = exemplar_count;
  options.shapes = shapes;
  options.shape.points = points;
  options.shape.seed = seed;
  options.shape.label_size = label_size;
  options.shape.overlap_resolution = overlap_resolution;
  options.shape.overlap_distance = overlap_distance;
  options.shape.fold_free = !raw_uv;
  options.threads = threads;
  if (images) options.images = *images;
  CallbackErrors errors;
  eval::EvalCallbacks callbacks;
  callbacks.message = python_callback<const std::string&>(message, errors);
  callbacks.on_shape = python_callback<const std::string&, size_t, size_t>(on_shape, errors);
  std::string json;
  {
    py::gil_scoped_release release;
    json = eval::report_json(eval::evaluate_run(options, callbacks));
  }
  errors.rethrow();
  return py::module_::import("json").attr("loads")(json);
}

}  // namespace

void bind_run(py::module_& m) {
  py::class_<Run>(m, "Run",
                  "A trained run (a folder written by fit() or auv-fit) loaded for inference on the CPU: which chart "
                  "each surface point belongs to and where it lands in that chart's aligned texture, and the "
                  "run's exports.")
      .def(py::init<const fs::path&, int>(), "folder"_a, "threads"_a = 0,
           "Loads RUN/run.json, RUN/preset.toml and RUN/checkpoint.pt; `threads`: LibTorch's intra-op threads (0: "
           "leave as set). Raises TextureError naming the file and the problem.")
      .def_static(
          "open", [](const fs::path& folder, int threads) { return std::make_unique<Run>(folder, threads); },
          "folder"_a, "threads"_a = 0, "The run in `folder` (same as Run(folder, threads)).")
      .def_property_readonly(
          "folder", [](const Run& r) { return r.folder().string(); }, "The run folder.")
      .def_property_readonly(
          "dataset", [](const Run& r) { return r.dataset().string(); }, "The dataset the run was trained on.")
      .def_property_readonly("charts", &Run::charts, "The number of charts (basis generators).")
      .def_property_readonly("voxel_resolution", &Run::voxel_resolution, "The encoder's voxel grid side.")
      .def(
          "map_points",
          [](Run& run, const py::object& points, const std::optional<Eigen::MatrixXd>& normals,
             const std::optional<std::string>& shape, const std::optional<py::array>& voxels, bool raw) {
            const MapInput input = map_input(run, points, normals, shape, voxels);
            py::gil_scoped_release release;
            return run.map_points(input.voxels, input.points, input.normals, raw);
          },
          "points"_a, "normals"_a = py::none(), py::kw_only(), "shape"_a = py::none(), "voxels"_a = py::none(),
          "raw"_a = false,
          "Where the run puts surface points of one shape, in the dataset's normalised frame. `points`: a PointCloud "
          "(its normals used, and its voxel grid the shape's code unless `shape` or `voxels` is given), or #P x 3 "
          "points with #P x 3 `normals` and either `shape` (a name in the run's dataset, whose voxel grid is used) or "
          "`voxels` (R x R x R x 5, voxelize()). Returns (chart, uv): #P int32 chart of each point (the masker's "
          "largest) and #P x 2 texture coordinates in that chart's image ([0, 1], the run's chart frames, as the "
          "exports use them; `raw=True`: the UV mapper's own output).")
      .def(
          "export",
          [](const Run& run, const py::object& shape, const fs::path& out, int size, const std::string& frame,
             bool fold_free, const std::optional<fs::path>& dataset) -> py::object {
            const bool one = py::isinstance<py::str>(shape);
            const auto names = one ? std::vector<std::string>{shape.cast<std::string>()}
                                   : shape.cast<std::vector<std::string>>();
            const std::vector<std::string> folders = exported_folders(run, names, out, size, frame, fold_free, dataset);
            return one ? py::cast(folders.front()) : py::cast(folders);
          },
          "shape"_a, "out"_a, "size"_a = 1024, "frame"_a = "normalised", "fold_free"_a = true,
          "dataset"_a = py::none(),
          "Exports a dataset shape (a name, or a list of names) with the run's aligned UVs, as auv-export does: "
          "OUT/NAME/ holds model.obj + model.mtl + chart-K.png (size x size), model_atlas.obj + atlas.png and "
          "model.glb. `frame`: 'normalised' or 'source' (the mesh's own frame); fold_free=False keeps the learned UVs "
          "as they are. Returns the folder (or the list of folders); raises TextureError when a shape fails.")
      .def("__repr__", [](const Run& r) {
        return "<auvnet.Run " + r.folder().string() + ", " + std::to_string(r.charts()) + " charts>";
      });

  m.def("exported_shapes", [](const fs::path& exports) { return tex::exported_shapes(exports); }, "exports"_a,
        "The shapes exported into `exports` (its sub-folders holding a model.obj), sorted.");
  m.def(
      "transfer",
      [](const fs::path& exports, const std::string& geometry, const std::string& texture) {
        tex::check_exported(exports, {geometry, texture}, "transfer");
        return tex::transfer(exports, geometry, texture);
      },
      "exports"_a, "geometry"_a, "texture"_a, py::call_guard<py::gil_scoped_release>(),
      "Texture transfer: shape `geometry`'s exported mesh (EXPORTS/geometry/model.obj) dressed in the chart images "
      "of shape `texture`. Returns a Mesh (write it with write_glb or write_obj); raises TextureError naming an "
      "unknown shape or a missing file.");
  m.def("transfer_grid", &tex::transfer_grid, "exports"_a, "geometries"_a, "textures"_a,
        py::call_guard<py::gil_scoped_release>(),
        "Every geometry-texture hybrid in one Mesh: row r, column c holds geometries[r] in textures[c]'s texture "
        "(x to the right, y up), as auv-transfer --grid writes it.");

  m.def("evaluate", &evaluate, "run"_a, py::kw_only(), "dataset"_a = py::none(), "labels_dir"_a = py::none(),
        "labels_name"_a = "parts.json", "exemplars"_a = std::vector<std::string>{}, "exemplar_count"_a = 5,
        "shapes"_a = std::vector<std::string>{}, "points"_a = 16384, "seed"_a = 0, "label_size"_a = 512,
        "overlap_resolution"_a = 128, "overlap_distance"_a = 0.05, "raw_uv"_a = false, "threads"_a = 1,
        "images"_a = py::none(), "on_shape"_a = py::none(), "message"_a = py::none(),
        "Evaluates a run as auv-eval does (the same options, by keyword): one-shot part segmentation IoU of every "
        "method against the labelled shapes' parts, and the UV quality of the aligned meshes. Returns the report "
        "auv-eval --json writes, as a dict: part_names, methods, exemplars (per exemplar: mean per method, "
        "part_mean, shape_mean) and shapes (per shape: faces, distortion, flips, overlap, utilisation). "
        "`on_shape(name, done, total)` and `message(text)` report progress.");
}

}  // namespace auvnet::python
