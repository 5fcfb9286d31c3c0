#pragma once
// Private to the importer: a PLY header states its element counts, and Assimp's reader trusts
// them: a header that declares 100 million faces in a file of a few hundred bytes sets it
// reserving and scanning for minutes. The counts are checked against the file's size first.
#include <filesystem>

namespace auvnet::geometry {

// Throws GeometryError naming the file when its header is malformed or declares more elements
// than the bytes after it could hold (each property takes at least one byte in a binary file,
// two in an ASCII one).
void check_ply_header(const std::filesystem::path& ply);

}  // namespace auvnet::geometry
