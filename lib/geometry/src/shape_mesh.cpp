#include "auvnet/geometry/shape_mesh.h"

#include <nlohmann/json.hpp>

#include "auvnet/geometry/error.h"
#include "auvnet/geometry/frame.h"
#include "auvnet/geometry/import.h"
#include "auvnet/geometry/simplify_and_bake.h"

namespace auvnet::geometry {

Mesh load_source_mesh(const std::filesystem::path& file, const std::filesystem::path& texture, const Warn& warn) {
  ImportOptions import;
  import.texture_override = texture;
  import.warn = warn;
  return load_mesh(file, import);
}

Mesh simplify_source_mesh(const Mesh& mesh, int faces, const std::filesystem::path& file) {
  SimplifyOptions simplify;
  simplify.target_faces = faces;
  simplify.threads = 1;  // callers run shapes in parallel already
  return simplify_and_bake(mesh, simplify, file.string()).mesh;
}

Mesh load_shape_mesh(const ShapeRecord& record, const Warn& warn) {
  std::string texture;
  int simplify_faces = 0;
  try {
    const nlohmann::json settings = nlohmann::json::parse(record.settings);
    texture = settings.value("texture", std::string());
    simplify_faces = settings.value("simplify_faces", 0);
  } catch (const nlohmann::json::exception& e) {
    throw GeometryError("shape " + record.name + ": its stored settings are not readable (" + e.what() + ")");
  }
  Mesh mesh = load_source_mesh(record.source, texture, warn);
  if (simplify_faces > 0) mesh = simplify_source_mesh(mesh, simplify_faces, record.source);
  transform_mesh(mesh, record.transform);
  return mesh;
}

}  // namespace auvnet::geometry
