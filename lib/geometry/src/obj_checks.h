#pragma once
// Private to the importer: what Assimp's OBJ reader lets through. It reads "vt nan nan" and
// "v inf 0 0" as numbers (or as 0), accepts a file cut off in the middle of its last face, and
// only logs, unseen, an `mtllib` whose file is missing (the mesh then turns grey, or takes the
// materials of the MTL file of the OBJ's own name); its MTL reader crashes on a texture statement
// that comes before any material. Lines are split where Assimp splits them (also at '\r', '\f', NUL).
#include <filesystem>
#include <functional>
#include <string>

namespace auvnet::geometry {

// Reads the OBJ's text once. Throws GeometryError naming the file and line for a coordinate that
// is not a finite number, for a last face cut short and for a material library with a texture
// before its first material (in the libraries named, or in the one Assimp falls back to); warns
// (through `warn`, when set) for each material library that does not exist.
void check_obj_text(const std::filesystem::path& obj, const std::function<void(const std::string&)>& warn);

}  // namespace auvnet::geometry
