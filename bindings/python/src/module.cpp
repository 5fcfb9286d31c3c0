// The `auvnet._auvnet` extension module: the exception hierarchy, the image conversions, and the
// geometry layer (meshes, point clouds, priors, datasets) with NumPy arrays in and out. The
// package's __init__.py re-exports everything under `auvnet`.
#include <pybind11/eigen.h>
#include <pybind11/stl.h>
#include <pybind11/stl/filesystem.h>

#include <cstring>
#include <optional>
#include <opencv2/imgproc.hpp>

#include "auvnet/common/random.h"
#include "auvnet/eval/error.h"
#include "auvnet/geometry/dataset.h"
#include "auvnet/geometry/dataset_preset.h"
#include "auvnet/geometry/error.h"
#include "auvnet/geometry/export.h"
#include "auvnet/geometry/frame.h"
#include "auvnet/geometry/import.h"
#include "auvnet/geometry/neighbours.h"
#include "auvnet/geometry/preprocess_batch.h"
#include "auvnet/geometry/prior.h"
#include "auvnet/geometry/sample.h"
#include "auvnet/geometry/simplify_and_bake.h"
#include "auvnet/geometry/voxelize.h"
#include "auvnet/learn/error.h"
#include "auvnet/texture/error.h"
#include "bindings.h"

namespace auvnet::python {

namespace geo = auvnet::geometry;
namespace fs = std::filesystem;
using namespace pybind11::literals;

py::object image_to_numpy(const cv::Mat& image) {
  if (image.empty()) return py::none();
  if (image.depth() != CV_8U) throw geo::GeometryError("image of OpenCV type " + std::to_string(image.type()) + " is not 8-bit");
  const cv::Mat dense = image.isContinuous() ? image : image.clone();
  py::array_t<std::uint8_t> array({dense.rows, dense.cols, dense.channels()});
  std::memcpy(array.mutable_data(), dense.data, dense.total() * dense.elemSize());
  return std::move(array);
}

cv::Mat image_from_numpy(const py::array& array, const std::string& what) {
  if (!py::isinstance<py::array_t<std::uint8_t>>(array)) {
    throw py::value_error(what + ": expected a uint8 image, got dtype " + py::str(array.dtype()).cast<std::string>());
  }
  const int channels = array.ndim() == 2 ? 1 : array.ndim() == 3 ? static_cast<int>(array.shape(2)) : 0;
  if (channels != 1 && channels != 3 && channels != 4) {
    throw py::value_error(what + ": expected an H x W, H x W x 3 or H x W x 4 image, got " +
                          std::to_string(array.ndim()) + " dimensions");
  }
  const auto dense = py::array_t<std::uint8_t, py::array::c_style | py::array::forcecast>::ensure(array);
  const cv::Mat view(static_cast<int>(array.shape(0)), static_cast<int>(array.shape(1)), CV_8UC(channels),
                     const_cast<std::uint8_t*>(dense.data()));
  cv::Mat rgba;
  if (channels == 4) rgba = view.clone();
  if (channels == 3) cv::cvtColor(view, rgba, cv::COLOR_RGB2RGBA);
  if (channels == 1) cv::cvtColor(view, rgba, cv::COLOR_GRAY2RGBA);
  return rgba;
}

namespace {

// Issues each of the library's recoverable problems as a Python UserWarning.
void warn_all(const std::vector<std::string>& warnings) {
  if (warnings.empty()) return;
  const py::object warn = py::module_::import("warnings").attr("warn");
  for (const std::string& text : warnings) warn(text);
}

// The geometry layer's own check of a mesh that came from Python (its arrays may have been
// replaced one by one), before the library works on it.
const geo::Mesh& checked(const geo::Mesh& mesh) {
  geo::check_mesh(mesh, "mesh");
  return mesh;
}

geo::Mesh make_mesh(const Eigen::MatrixXd& V, const Eigen::MatrixXi& F, const std::optional<Eigen::MatrixXd>& UV,
                    const std::optional<Eigen::MatrixXi>& FUV, const std::optional<py::array>& texture) {
  geo::Mesh mesh;
  mesh.V = V;
  mesh.F = F;
  if (UV.has_value() != FUV.has_value()) throw geo::GeometryError("mesh: give both UV and FUV, or neither");
  if (UV) mesh.UV = *UV, mesh.FUV = *FUV;
  if (mesh.FUV.rows() > 0 && mesh.FUV.rows() != mesh.F.rows()) {
    throw geo::GeometryError("mesh: FUV has " + std::to_string(mesh.FUV.rows()) + " rows for " +
                             std::to_string(mesh.F.rows()) + " faces");
  }
  mesh.FM = Eigen::VectorXi::Zero(mesh.F.rows());
  geo::Material material;
  material.name = "material";
  if (texture) material.texture = image_from_numpy(*texture, "texture");
  mesh.materials.push_back(material);
  geo::check_mesh(mesh, "mesh");
  return mesh;
}

geo::PointCloud make_cloud(const geo::PointMatrix& points, const geo::PointMatrix& normals,
                           const std::optional<geo::ColorMatrix>& colors, const std::optional<Eigen::VectorXi>& face) {
  if (normals.rows() != points.rows()) {
    throw geo::GeometryError("point cloud: " + std::to_string(points.rows()) + " points but " +
                             std::to_string(normals.rows()) + " normals");
  }
  geo::PointCloud cloud;
  cloud.points = points;
  cloud.normals = normals;
  cloud.colors = colors ? *colors : geo::ColorMatrix::Ones(points.rows(), 4);
  cloud.face = face ? *face : Eigen::VectorXi::Constant(points.rows(), -1);
  if (cloud.colors.rows() != points.rows() || cloud.face.rows() != points.rows()) {
    throw geo::GeometryError("point cloud: colors and face need one row per point (" + std::to_string(points.rows()) + ")");
  }
  return cloud;
}

// A voxel grid as the R x R x R x 5 float32 array of the datasets' voxel_color.
py::array_t<float> voxels_to_numpy(const geo::VoxelGrid& grid) {
  const py::ssize_t r = grid.resolution;
  py::array_t<float> array({r, r, r, static_cast<py::ssize_t>(geo::VoxelGrid::kChannels)});
  std::copy(grid.values.begin(), grid.values.end(), array.mutable_data());
  return array;
}

// A read-write attribute that hands out a copy of the member and copies an assigned value in.
template <typename Class, typename Member>
void copied_property(py::class_<Class>& cls, const char* name, Member Class::*member, const char* doc) {
  cls.def_property(
      name, [member](const Class& object) { return Member(object.*member); },
      [member](Class& object, const Member& value) { object.*member = value; }, doc);
}

std::pair<geo::Mesh, Eigen::Matrix4d> normalise(const geo::Mesh& mesh, const std::string& up, const std::string& front, const std::string& target_up,
                    const std::string& target_front) {
  const geo::Frame source = geo::make_frame(up, front), target = geo::make_frame(target_up, target_front);
  geo::Mesh moved = checked(mesh);
  const Eigen::Matrix4d transform = geo::unit_cube_transform(moved, source, target);
  geo::transform_mesh(moved, transform);
  return {std::move(moved), transform};
}

// preprocess()'s keyword settings over the preset's, as auv-preprocess's options go over its
// --preset: up/front are the input files' axes, target_up/target_front the learner's frame.
geo::PreprocessSettings preprocess_settings(const std::optional<std::string>& preset, const py::kwargs& settings) {
  geo::PreprocessSettings s;
  if (preset) {
    const geo::DatasetPreset p = geo::load_dataset_preset(*preset);
    s.target = p.target;
    s.source = p.source.value_or(p.target);
    s.prior = p.prior;
  }
  std::string up = geo::axis_name(s.source.up), front = geo::axis_name(s.source.front);
  std::string target_up = geo::axis_name(s.target.up), target_front = geo::axis_name(s.target.front);
  for (const auto& [key_object, value] : settings) {
    const std::string key = key_object.cast<std::string>();
    if (key == "points") s.points = value.cast<int>();
    else if (key == "voxel_resolution") s.voxel_resolution = value.cast<int>();
    else if (key == "neighbour_radius") s.neighbour_radius = value.cast<float>();
    else if (key == "neighbours_per_point") s.neighbours_per_point = value.cast<int>();
    else if (key == "seed") s.seed = value.cast<std::uint64_t>();
    else if (key == "prior") s.prior = value.is_none() ? "" : value.cast<std::string>();
    else if (key == "texture") s.texture = value.is_none() ? fs::path() : value.cast<fs::path>();
    else if (key == "simplify_faces") s.simplify_faces = value.cast<int>();
    else if (key == "up") up = value.cast<std::string>();
    else if (key == "front") front = value.cast<std::string>();
    else if (key == "target_up") target_up = value.cast<std::string>();
    else if (key == "target_front") target_front = value.cast<std::string>();
    else {
      throw py::type_error("preprocess() got an unknown setting '" + key +
                           "'; the settings are points, voxel_resolution, neighbour_radius, neighbours_per_point, "
                           "seed, prior, texture, simplify_faces, up, front, target_up, target_front");
    }
  }
  s.source = geo::make_frame(up, front);
  s.target = geo::make_frame(target_up, target_front);
  s.to_json();  // throws GeometryError for a count or radius out of range, before any shape is read
  return s;
}

py::dict shape_result(const geo::ShapeResult& r) {
  static const char* const outcomes[] = {"processed", "skipped", "failed"};
  return py::dict("name"_a = r.source.name, "mesh"_a = r.source.mesh.string(),
                  "outcome"_a = outcomes[static_cast<int>(r.outcome)], "error"_a = r.error, "warnings"_a = r.warnings,
                  "seconds"_a = r.times.total());
}

py::list preprocess(const fs::path& input, const fs::path& output, const std::optional<std::string>& preset, int jobs,
                    const std::string& shard, const Callback& on_shape, const py::kwargs& settings) {
  const geo::PreprocessSettings s = preprocess_settings(preset, settings);
  if (jobs < 1) throw geo::GeometryError("preprocess: jobs must be at least 1, got " + std::to_string(jobs));
  CallbackErrors errors;
  std::vector<geo::ShapeResult> results;
  {
    py::gil_scoped_release release;
    const auto shapes = geo::select_shard(geo::find_shapes(input), geo::parse_shard(shard));
    size_t done = 0;
    results = geo::preprocess_batch(shapes, output, s, jobs, [&](const geo::ShapeResult& r) {
      ++done;  // on_done is called one shape at a time
      if (on_shape) errors.run([&] { (*on_shape)(shape_result(r), done, shapes.size()); });
    });
  }
  errors.rethrow();
  py::list list;
  for (const auto& r : results) list.append(shape_result(r));
  return list;
}

// A dataset made by preprocess() or auv-preprocess, read through the geometry layer's store.
class Dataset {
 public:
  explicit Dataset(const fs::path& folder) : folder_(folder), entries_(geo::read_manifest(folder)) {}

  const fs::path& folder() const { return folder_; }
  std::vector<std::string> shapes() const {
    std::vector<std::string> names;
    for (const auto& entry : entries_) names.push_back(entry.name);
    return names;
  }
  bool contains(const std::string& name) const { return find(name) != nullptr; }

  geo::ShapeRecord record(const std::string& name) const {
    const geo::ManifestEntry* entry = find(name);
    if (!entry) {
      std::string known;
      for (const auto& e : entries_) known += (known.empty() ? "" : ", ") + e.name;
      throw geo::GeometryError(folder_.string() + ": no shape '" + name + "' (it holds " + known + ")");
    }
    py::gil_scoped_release release;
    return geo::read_shape(folder_ / entry->file);
  }

 private:
  const geo::ManifestEntry* find(const std::string& name) const {
    for (const auto& entry : entries_) {
      if (entry.name == name) return &entry;
    }
    return nullptr;
  }

  fs::path folder_;
  std::vector<geo::ManifestEntry> entries_;
};

// A shape file's datasets by their HDF5 names (geometry/dataset.h), and its attributes.
py::dict record_arrays(const geo::ShapeRecord& r) {
  py::dict arrays("vertices"_a = r.cloud.points, "normals"_a = r.cloud.normals, "colors"_a = r.cloud.colors,
                  "faces"_a = r.cloud.face, "voxel_color"_a = voxels_to_numpy(r.voxels),
                  "neighbours"_a = r.neighbours.indices, "neighbour_counts"_a = r.neighbours.counts,
                  "transform"_a = r.transform);
  if (!r.prior.empty()) {
    arrays["prior_masks"] = r.prior_targets.masks;
    arrays["prior_uv"] = r.prior_targets.uv;
  }
  return arrays;
}

void bind_exceptions(py::module_& m) {
  // The base class of every library error; each layer's error type is a subclass, with the C++
  // message (the file or shape, and what is wrong) as its text.
  static py::handle base = PyErr_NewExceptionWithDoc(
      "auvnet.Error", "Base class of the errors of the auvnet library (one subclass per layer).", PyExc_Exception,
      nullptr);
  m.attr("Error") = base;
  py::register_exception<geo::GeometryError>(m, "GeometryError", base)
      .doc() = "Meshes, images, datasets, presets: the file or shape, and what is wrong with it.";
  py::register_exception<learn::LearnError>(m, "LearnError", base)
      .doc() = "Training: a bad dataset, preset or run folder, named.";
  py::register_exception<texture::TextureError>(m, "TextureError", base)
      .doc() = "A trained run's maps, exports and transfers: the run, shape or file, and the problem.";
  py::register_exception<eval::EvalError>(m, "EvalError", base)
      .doc() = "Evaluation: a bad label file, exemplar or shape name.";
}

}  // namespace

void bind_geometry(py::module_& m) {
  py::class_<geo::Material>(m, "Material", "A mesh material: a name, an RGBA diffuse colour and an optional texture.")
      .def(py::init<>())
      .def_readwrite("name", &geo::Material::name, "The material's name.")
      .def_property(
          "diffuse", [](const geo::Material& mat) { return Eigen::Vector4f(mat.diffuse); },
          [](geo::Material& mat, const Eigen::Vector4f& rgba) { mat.diffuse = rgba; },
          "RGBA in [0, 1] (float32, 4); multiplies the texture.")
      .def_property(
          "texture", [](const geo::Material& mat) { return image_to_numpy(mat.texture); },
          [](geo::Material& mat, const std::optional<py::array>& image) {
            mat.texture = image ? image_from_numpy(*image, "Material.texture") : cv::Mat();
          },
          "H x W x 4 uint8 RGBA image, row 0 at the top (v = 1); None when untextured.")
      .def_property(
          "texture_path", [](const geo::Material& mat) { return mat.texture_path.string(); },
          [](geo::Material& mat, const std::string& path) { mat.texture_path = path; },
          "Where the texture came from (file name of the PNG the writers make).")
      .def("__repr__", [](const geo::Material& mat) {
        return "<auvnet.Material '" + mat.name + "'" +
               (mat.texture.empty() ? "" : " " + std::to_string(mat.texture.cols) + "x" + std::to_string(mat.texture.rows) +
                                               " texture") + ">";
      });

  // Each array property returns a copy, and assigning one converts and copies it in, so no NumPy
  // view ever points into a mesh whose arrays are later reallocated.
  py::class_<geo::Mesh> mesh(m, "Mesh",
                             "A triangle mesh with materials, libigl-style: V (#V x 3 float64), F (#F x 3 int32), UV "
                             "(#UV x 2, v = 0 at the image's bottom row), FUV (#F x 3 or 0 rows), N, FN (normals), FM "
                             "(#F material per face) and materials. Every attribute is a copy: assign it back to change "
                             "the mesh.");
  mesh.def(py::init(&make_mesh), "V"_a, "F"_a, "UV"_a = py::none(), "FUV"_a = py::none(), "texture"_a = py::none(),
           "A mesh of one material from V (#V x 3), F (#F x 3 indices into V), optionally UV (#UV x 2) with FUV "
           "(#F x 3 indices into UV) and an H x W x 3 or 4 uint8 texture. Raises GeometryError for bad indices, NaN "
           "or zero area.");
  copied_property(mesh, "V", &geo::Mesh::V, "#V x 3 vertex positions (float64).");
  copied_property(mesh, "F", &geo::Mesh::F, "#F x 3 triangle indices into V (int32), counter-clockwise from outside.");
  copied_property(mesh, "UV", &geo::Mesh::UV, "#UV x 2 texture coordinates (float64), v = 0 at the bottom of the image.");
  copied_property(mesh, "FUV", &geo::Mesh::FUV, "#F x 3 indices into UV (int32), or 0 rows without UVs.");
  copied_property(mesh, "N", &geo::Mesh::N, "#N x 3 unit normals given by the file.");
  copied_property(mesh, "FN", &geo::Mesh::FN, "#F x 3 indices into N, or 0 rows without normals.");
  copied_property(mesh, "FM", &geo::Mesh::FM, "#F material index per face, into materials.");
  copied_property(mesh, "materials", &geo::Mesh::materials, "The list of Material (at least one).");
  mesh.def_property_readonly("has_uvs", &geo::Mesh::has_uvs, "Whether every face has texture coordinates.")
      .def("face_areas", &geo::face_areas, "#F list of triangle areas.")
      .def("__repr__", [](const geo::Mesh& mesh) {
        return "<auvnet.Mesh " + std::to_string(mesh.V.rows()) + " vertices, " + std::to_string(mesh.F.rows()) +
               " faces, " + std::to_string(mesh.materials.size()) + " materials" + (mesh.has_uvs() ? ", UVs" : "") + ">";
      });

  py::class_<geo::PointCloud> cloud(m, "PointCloud",
                                    "Coloured oriented surface points, the learner's input: points and normals (#P x 3 "
                                    "float32), colors (#P x 4 RGBA in [0, 1]), face (#P source face index). Every "
                                    "attribute is a copy.");
  cloud.def(py::init(&make_cloud), "points"_a, "normals"_a, "colors"_a = py::none(), "face"_a = py::none(),
            "A cloud from #P x 3 points and unit normals; colors default to white, face to -1.");
  copied_property(cloud, "points", &geo::PointCloud::points, "#P x 3 positions (float32).");
  copied_property(cloud, "normals", &geo::PointCloud::normals, "#P x 3 unit normals (float32).");
  copied_property(cloud, "colors", &geo::PointCloud::colors, "#P x 4 RGBA in [0, 1] (float32).");
  copied_property(cloud, "face", &geo::PointCloud::face, "#P index of the mesh face each point lies on.");
  cloud.def("__len__", &geo::PointCloud::size)
      .def("__repr__", [](const geo::PointCloud& c) { return "<auvnet.PointCloud " + std::to_string(c.size()) + " points>"; });

  m.def(
      "load_mesh",
      [](const fs::path& path, const std::optional<fs::path>& texture) {
        std::vector<std::string> warnings;
        geo::Mesh mesh;
        {
          py::gil_scoped_release release;
          geo::ImportOptions options;
          if (texture) options.texture_override = *texture;
          options.warn = [&](const std::string& text) { warnings.push_back(text); };
          mesh = geo::load_mesh(path, options);
        }
        warn_all(warnings);
        return mesh;
      },
      "path"_a, "texture"_a = py::none(),
      "Loads every triangle of a mesh file (OBJ+MTL, glTF/GLB, PLY, OFF, FBX, STL, ...) with its materials and "
      "textures. `texture`: an image for materials that name none. Recoverable problems (a missing texture) are "
      "issued as warnings; raises GeometryError naming the file when it cannot be read.");

  m.def("normalise", &normalise, "mesh"_a, "up"_a = "+y", "front"_a = "+x", "target_up"_a = "+y",
        "target_front"_a = "+x", py::call_guard<py::gil_scoped_release>(),
        "Rotates the mesh from its axes (`up`, `front`: 'x', '-z', ...) into the target frame, then centres its "
        "bounding box and scales its longest side to 1, as auv-preprocess does. Returns (mesh, transform): the moved "
        "copy and the 4 x 4 similarity (source -> normalised, on column vectors).");

  m.def(
      "sample_surface",
      [](const geo::Mesh& mesh, int count, std::uint64_t seed) {
        if (count < 1) throw geo::GeometryError("sample_surface: count must be positive, got " + std::to_string(count));
        return geo::sample_surface(checked(mesh), count, seed);
      },
      "mesh"_a, "count"_a, "seed"_a = 0, py::call_guard<py::gil_scoped_release>(),
      "Samples `count` points uniformly by area: positions, normals (the file's, interpolated, else the face's), "
      "texture colours and source faces. The same mesh, count and seed give the same points on every machine. "
      "auv-preprocess samples each shape with seed shape_seed(seed, name).");

  m.def("shape_seed", &derive_seed, "seed"_a, "name"_a,
        "The seed auv-preprocess (and preprocess()) samples the shape called `name` with, from the run's `seed`: "
        "independent of the order shapes are processed in.");

  m.def(
      "voxelize", [](const geo::PointCloud& cloud, int resolution) { return voxels_to_numpy(geo::voxelize(cloud, resolution)); },
      "cloud"_a, "resolution"_a,
      "The encoder's input: the points binned into a resolution^3 grid over [-0.5, 0.5]^3. Returns an R x R x R x 5 "
      "float32 array [x][y][z][channel]: occupancy (0 or 1), then the mean RGBA of the voxel's points (the "
      "datasets' voxel_color).");

  m.def(
      "neighbours",
      [](const geo::PointMatrix& points, float radius, int max_per_point, std::uint64_t seed) {
        geo::NeighbourLists lists = geo::find_neighbours(points, radius, max_per_point, seed);
        return std::make_pair(std::move(lists.indices), std::move(lists.counts));
      },
      "points"_a, "radius"_a, "max_per_point"_a = 16, "seed"_a = 0, py::call_guard<py::gil_scoped_release>(),
      "Neighbours of each point strictly within `radius` (a k-d tree). Returns (indices, counts): #P x K int32, up to "
      "K = max_per_point other points drawn at random among all of them (seeded), padded with -1; and #P int32, how "
      "many lie within the radius in all.");

  m.def(
      "prior",
      [](const std::string& name, const geo::PointMatrix& points, const geo::PointMatrix& normals) {
        const geo::Prior& prior = geo::find_prior(name);
        const geo::PointCloud cloud = make_cloud(points, normals, std::nullopt, std::nullopt);
        geo::PriorTargets targets = prior.compute(cloud, "points");
        return std::make_pair(std::move(targets.masks), std::move(targets.uv));
      },
      "name"_a, "points"_a, "normals"_a,
      "The prior targets of the prior called `name` (prior_names()) for #P x 3 points and unit normals in the "
      "dataset's normalised frame. Returns (masks, uv): #P x charts one-hot float32 chart masks and #P x 2 target "
      "UVs.");

  m.def(
      "prior_names",
      [] {
        std::vector<std::string> names;
        for (const geo::Prior& prior : geo::prior_table()) names.push_back(prior.name);
        return names;
      },
      "The names of the registered priors, in the table's order.");

  m.def(
      "write_obj", [](const fs::path& path, const geo::Mesh& mesh) { geo::write_obj(path, checked(mesh)); }, "path"_a,
      "mesh"_a, py::call_guard<py::gil_scoped_release>(),
      "Writes a Wavefront OBJ, its MTL and each textured material's PNG beside it (atomically). Raises GeometryError "
      "naming the file that could not be written.");
  m.def(
      "write_glb", [](const fs::path& path, const geo::Mesh& mesh) { geo::write_glb(path, checked(mesh)); }, "path"_a,
      "mesh"_a, py::call_guard<py::gil_scoped_release>(),
      "Writes binary glTF 2.0: one primitive per material, textures embedded as PNG, alpha blending where "
      "translucent. Raises GeometryError naming the file.");

  m.def(
      "simplify_and_bake",
      [](const geo::Mesh& mesh, int target_faces, int texture_size, double detail_strength, double relative_alpha,
         double relative_offset, int threads) {
        geo::SimplifyOptions options;
        options.target_faces = target_faces;
        options.relative_alpha = relative_alpha;
        options.relative_offset = relative_offset;
        options.texture_size = texture_size;
        options.detail_strength = detail_strength;
        options.threads = threads;
        geo::SimplifyResult result;
        {
          py::gil_scoped_release release;
          result = geo::simplify_and_bake(mesh, options, "mesh");
        }
        const py::dict info("wrap_faces"_a = result.wrap_faces, "charts"_a = result.charts,
                            "seconds"_a = result.times.total());
        return py::make_tuple(std::move(result.mesh), info);
      },
      "mesh"_a, "target_faces"_a = 20000, "texture_size"_a = 1024, "detail_strength"_a = 0.5,
      "relative_alpha"_a = 150.0, "relative_offset"_a = 1500.0, "threads"_a = 0,
      "The paper's training-set preparation: alpha-wrapped into one closed 2-manifold surface, simplified to at "
      "most `target_faces` faces, given a fresh atlas (texture_size^2) whose texture carries the original's colours "
      "and, as shading, the detail removed. The wrap follows cavities wider than d / relative_alpha and sits about "
      "d / relative_offset outside (d: the bounding-box diagonal). Returns (mesh, info) with info's wrap_faces, "
      "charts and seconds.");
}

void bind_datasets(py::module_& m) {
  m.def("preprocess", &preprocess, "input"_a, "output"_a, "preset"_a = py::none(), py::kw_only(), "jobs"_a = 1,
        "shard"_a = "0/1", "on_shape"_a = py::none(),
        "Turns a folder, .txt list or file of meshes into a dataset, as auv-preprocess does. `preset`: a preset name "
        "or .toml path giving the target frame, the input axes and the prior. Settings by keyword, over the preset's: "
        "points (100000), voxel_resolution (64), neighbour_radius (0.02), neighbours_per_point (16), seed (0), prior "
        "(None for none), texture, simplify_faces (0), up/front (the input files' axes), target_up/target_front. "
        "`on_shape(result, done, total)` is called as each shape finishes. A shape that fails does not stop the "
        "others; returns one dict per shape: name, mesh, outcome ('processed', 'skipped', 'failed'), error, warnings, "
        "seconds.");

  py::class_<Dataset>(m, "Dataset",
                      "A dataset made by preprocess() or auv-preprocess: its shapes, and each shape's arrays as "
                      "stored in DATASET/shapes/NAME/vertices_normals_colors_voxels.hdf5.")
      .def(py::init<const fs::path&>(), "folder"_a, "Reads DATASET/manifest.json; raises GeometryError naming it.")
      .def_static(
          "open", [](const fs::path& folder) { return Dataset(folder); }, "folder"_a,
          "The dataset in `folder` (same as Dataset(folder)).")
      .def_property_readonly(
          "folder", [](const Dataset& d) { return d.folder().string(); }, "The dataset folder.")
      .def_property_readonly("shapes", &Dataset::shapes, "The shape names, sorted.")
      .def("__len__", [](const Dataset& d) { return d.shapes().size(); })
      .def("__contains__", &Dataset::contains)
      .def("__iter__", [](const Dataset& d) { return py::iter(py::cast(d.shapes())); })
      .def(
          "arrays", [](const Dataset& d, const std::string& name) { return record_arrays(d.record(name)); }, "name"_a,
          "The shape's arrays by their HDF5 names: vertices, normals (#P x 3 float32), colors (#P x 4), faces (#P), "
          "voxel_color (R x R x R x 5), neighbours (#P x K, -1 padded), neighbour_counts, transform (4 x 4, source -> "
          "normalised) and, with a prior, prior_masks and prior_uv.")
      .def(
          "cloud", [](const Dataset& d, const std::string& name) { return d.record(name).cloud; }, "name"_a,
          "The shape's stored points as a PointCloud.")
      .def(
          "attributes",
          [](const Dataset& d, const std::string& name) {
            const geo::ShapeRecord r = d.record(name);
            return py::dict("name"_a = r.name, "source"_a = r.source.string(), "material_count"_a = r.material_count,
                            "prior"_a = r.prior, "settings"_a = r.settings);
          },
          "name"_a, "The shape's attributes: name, source mesh, material_count, prior and settings (JSON text).")
      .def("__repr__", [](const Dataset& d) {
        return "<auvnet.Dataset " + d.folder().string() + ", " + std::to_string(d.shapes().size()) + " shapes>";
      });
}

void bind_all(py::module_& m) {
  bind_exceptions(m);
  bind_geometry(m);
  bind_datasets(m);
  bind_run(m);
  bind_fit(m);
}

}  // namespace auvnet::python

PYBIND11_MODULE(_auvnet, m) {
  m.doc() = "The compiled part of the auvnet package (import auvnet instead).";
  // Classes and exceptions take their module from the scope's __name__: they are the package's
  // (auvnet.Mesh in signatures, reprs and tracebacks), the module keeps its own name for imports.
  m.attr("__name__") = "auvnet";
  auvnet::python::bind_all(m);
  m.attr("__name__") = "auvnet._auvnet";
}
