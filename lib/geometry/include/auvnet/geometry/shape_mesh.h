#pragma once
// The mesh behind a dataset shape: what auv-preprocess loaded, and what export and evaluation
// read again to put textures on it.
#include <filesystem>
#include <functional>
#include <string>

#include "auvnet/geometry/dataset.h"
#include "auvnet/geometry/mesh.h"

namespace auvnet::geometry {

using Warn = std::function<void(const std::string&)>;

// Loads a mesh file as auv-preprocess does, with `texture` (may be empty) for materials that
// name none. Recoverable problems go to `warn`. Throws GeometryError naming the file.
Mesh load_source_mesh(const std::filesystem::path& file, const std::filesystem::path& texture, const Warn& warn);

// auv-preprocess's optional simplification of a loaded mesh to `faces` faces: wrapped, simplified
// and baked (simplify_and_bake.h) on one thread. `file` names the mesh in errors.
Mesh simplify_source_mesh(const Mesh& mesh, int faces, const std::filesystem::path& file);

// The shape's mesh in the dataset's normalised frame: record.source loaded with the settings the
// record was made with, then record.transform applied. Throws GeometryError naming the file.
Mesh load_shape_mesh(const ShapeRecord& record, const Warn& warn);

}  // namespace auvnet::geometry
