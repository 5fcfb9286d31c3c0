#pragma once
// Private to the importer: Assimp's PLY reader trusts what a file says. A header that declares
// 100 million faces in a file of a few hundred bytes sets it reserving and scanning for minutes;
// a face that names a vertex that is not there, or a list count of billions, runs it into a bus
// error or out of memory. The header is checked against PLY's grammar and the file's size, and
// the body is read once as the header declares it.
#include <filesystem>

namespace auvnet::geometry {

// Throws GeometryError naming the file when its header is malformed or declares more elements
// than the bytes after it could hold (each property takes at least one byte in a binary file,
// two in an ASCII one), has a vertex element without x, y or z, or a control character in a line;
// or when its body ends early, holds a word that is no number or an element line with more values
// than its properties (ASCII), a list of more than a million items, a face of fewer than three
// corners or a face vertex index outside the vertices.
void check_ply(const std::filesystem::path& ply);

}  // namespace auvnet::geometry
