#include "auvnet/geometry/preprocess.h"

#include <nlohmann/json.hpp>

#include "auvnet/geometry/dataset.h"
#include "auvnet/geometry/error.h"
#include "auvnet/geometry/neighbours.h"
#include "auvnet/geometry/prior.h"
#include "auvnet/geometry/sample.h"
#include "auvnet/geometry/shape_mesh.h"
#include "auvnet/geometry/voxelize.h"
#include "auvnet/common/random.h"
#include "auvnet/common/stopwatch.h"

namespace auvnet::geometry {

std::string PreprocessSettings::to_json() const {
  if (points <= 0) throw GeometryError("the point count must be positive");
  if (voxel_resolution <= 0) throw GeometryError("the voxel resolution must be positive");
  if (!(neighbour_radius > 0.0f)) throw GeometryError("the neighbour radius must be positive");
  // With no neighbours the smoothness loss is silently 0: refused rather than stored.
  if (neighbours_per_point < 1) throw GeometryError("the neighbours per point must be at least 1");
  if (simplify_faces < 0) throw GeometryError("the simplification face count must not be negative");
  const nlohmann::json json = {
      {"source_up", axis_name(source.up)}, {"source_front", axis_name(source.front)},
      {"up", axis_name(target.up)},        {"front", axis_name(target.front)},
      {"points", points},                  {"voxel_resolution", voxel_resolution},
      {"neighbour_radius", neighbour_radius}, {"neighbours_per_point", neighbours_per_point},
      {"seed", seed},                      {"prior", prior},
      {"texture", texture.string()},        {"simplify_faces", simplify_faces}};
  return json.dump();
}

PreprocessSettings PreprocessSettings::from_json(const std::string& text) {
  PreprocessSettings s;
  try {
    const nlohmann::json json = nlohmann::json::parse(text);
    s.source = make_frame(json.at("source_up").get<std::string>(), json.at("source_front").get<std::string>());
    s.target = make_frame(json.at("up").get<std::string>(), json.at("front").get<std::string>());
    s.points = json.at("points").get<int>();
    s.voxel_resolution = json.at("voxel_resolution").get<int>();
    s.neighbour_radius = json.at("neighbour_radius").get<float>();
    s.neighbours_per_point = json.at("neighbours_per_point").get<int>();
    s.seed = json.at("seed").get<std::uint64_t>();
    s.prior = json.at("prior").get<std::string>();
    s.texture = json.at("texture").get<std::string>();
    s.simplify_faces = json.at("simplify_faces").get<int>();
  } catch (const nlohmann::json::exception& e) {
    throw GeometryError(std::string("not a record of preprocessing settings (") + e.what() + ")");
  }
  return s;
}

StageTimes preprocess_shape(const ShapeSource& source, const std::filesystem::path& dataset,
                            const PreprocessSettings& settings,
                            const std::function<void(const std::string&)>& warn) {
  StageTimes times;
  Stopwatch clock;
  ShapeRecord record;
  record.name = source.name;
  record.source = std::filesystem::absolute(source.mesh).lexically_normal();  // usable from anywhere
  record.settings = settings.to_json();

  Mesh mesh = load_source_mesh(source.mesh, settings.texture, warn);
  times.load = clock.lap();

  if (settings.simplify_faces > 0) mesh = simplify_source_mesh(mesh, settings.simplify_faces, source.mesh);
  times.simplify = clock.lap();

  record.material_count = static_cast<int>(mesh.materials.size());
  record.transform = unit_cube_transform(mesh, settings.source, settings.target);
  transform_mesh(mesh, record.transform);
  times.load += clock.lap();

  const std::uint64_t seed = derive_seed(settings.seed, source.name);
  record.cloud = sample_surface(mesh, settings.points, seed);
  times.sample = clock.lap();

  record.voxels = voxelize(record.cloud, settings.voxel_resolution);
  times.voxelise = clock.lap();

  record.neighbours = find_neighbours(record.cloud.points, settings.neighbour_radius,
                                      settings.neighbours_per_point, seed + 1);
  times.neighbours = clock.lap();

  if (!settings.prior.empty()) {
    record.prior = settings.prior;
    record.prior_targets = find_prior(settings.prior).compute(record.cloud, source.name);
    if (!record.prior_targets.note.empty()) warn("prior " + settings.prior + ": " + record.prior_targets.note);
  }
  times.prior = clock.lap();

  write_shape(shape_file(dataset, source.name), record);
  times.write = clock.lap();
  return times;
}

}  // namespace auvnet::geometry
