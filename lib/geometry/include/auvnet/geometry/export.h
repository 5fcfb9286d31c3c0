#pragma once
// Writing textured meshes for viewers and other tools: Wavefront OBJ + MTL + PNG, and binary glTF
// 2.0 (GLB) with its textures embedded. Every file is written to a temporary name and renamed.
#include <filesystem>

#include "auvnet/geometry/mesh.h"

namespace auvnet::geometry {

// Writes `obj` (positions, UVs when the mesh has them, normals when it has them, one `usemtl`
// group per material), the MTL beside it with the same stem, and each textured material's texture
// as a PNG beside it, named by the file name of material.texture_path (or "<stem>-<k>.png" when
// that is empty). Throws GeometryError naming the file that could not be written.
void write_obj(const std::filesystem::path& obj, const Mesh& mesh);

// Writes `glb`: one glTF primitive per material, the textures as embedded PNGs, base colour factor
// = the diffuse colour, alpha blending where the material or its texture is translucent,
// double-sided (scanned and game meshes have open shells). Throws GeometryError naming the file.
void write_glb(const std::filesystem::path& glb, const Mesh& mesh);

// The PNG bytes of an RGBA texture (CV_8UC4, R first), for writers and tests.
std::vector<unsigned char> encode_png_rgba(const cv::Mat& rgba);

// Writes an RGBA texture as a PNG, atomically. Throws GeometryError naming the file.
void write_png_rgba(const std::filesystem::path& png, const cv::Mat& rgba);

}  // namespace auvnet::geometry
