#pragma once
// The training-set preparation of the paper's Sec. 4: a textured mesh (any game mesh: several
// shells, open boundaries, duplicated faces) -> one closed, 2-manifold, simplified surface with a
// fresh atlas whose texture carries the original's colours and, as shading, the geometric detail
// the simplification removed.
//   alpha wrap (wrap.h) -> edge collapse (simplify.h) -> atlas (atlas.h) -> bake (bake.h)
#include "auvnet/geometry/mesh.h"

namespace auvnet::geometry {

struct SimplifyOptions {
  int target_faces = 20000;        // as the reference's simplified ShapeNet sets
  // Lengths relative to the bounding-box diagonal d, in CGAL's convention: alpha = d / relative_alpha.
  double relative_alpha = 150.0;   // wrap follows cavities wider than about d / 150 (3 cm on a car)
  double relative_offset = 1500.0; // wrap sits about d / 1500 outside the input
  double relative_reach = 50.0;    // the original is searched within d / 50 of the new surface
  int texture_size = 1024;         // atlas texels per side
  int chart_margin = 4;            // free texels around every chart
  int gutter = 3;                  // of them, texels filled outwards from the chart
  double detail_strength = 0.5;    // see BakeOptions::detail_strength; 0: colours only
  int threads = 0;                 // baking threads, 0: all
};

// Seconds per stage.
struct SimplifyTimes {
  double wrap = 0, simplify = 0, atlas = 0, bake = 0;
  double total() const { return wrap + simplify + atlas + bake; }
};

struct SimplifyResult {
  // V, F (closed, 2-manifold, outward, #F <= target_faces), UV, FUV; no normals; FM all 0 and
  // one material "baked" whose texture is the texture_size^2 CV_8UC4 RGBA atlas.
  Mesh mesh;
  int wrap_faces = 0;  // faces of the wrap before simplification
  int charts = 0;
  SimplifyTimes times;
};

// Throws GeometryError naming `what` (the file) when the mesh cannot be used (no faces, NaN,
// bad indices: check_mesh) or the options are invalid.
SimplifyResult simplify_and_bake(const Mesh& input, const SimplifyOptions& options = {},
                                 const std::string& what = "mesh");

}  // namespace auvnet::geometry
