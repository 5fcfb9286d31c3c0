// OBJ + MTL through load_mesh: our own checks (lib/geometry/src/obj_checks.cpp), Assimp's OBJ and
// MTL readers, the material and texture conversion and the welding of import.cpp.
// Input: the OBJ text, then optionally a line "#--- model.mtl" and the MTL text. The OBJ is
// written as model.obj beside model.mtl and a small texture.png, so "mtllib model.mtl" and
// "map_Kd texture.png" resolve (the seeds say so).
#include <opencv2/core.hpp>

#include "auvnet/geometry/error.h"
#include "auvnet/geometry/export.h"
#include "auvnet/geometry/import.h"
#include "fuzz_support.h"

using namespace auvnet;

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, size_t size) {
  static const bool texture_written = [] {
    geometry::write_png_rgba(fuzz::scratch_folder() / "texture.png", cv::Mat(4, 4, CV_8UC4, cv::Scalar(200, 80, 40, 255)));
    return true;
  }();
  (void)texture_written;
  const auto [obj, mtl] = fuzz::split_at(fuzz::as_text(data, size), "\n#--- model.mtl\n");
  fuzz::write_scratch("model.mtl", mtl);
  geometry::ImportOptions options;
  options.warn = [](const std::string&) {};  // warnings are expected on bad input; errors are thrown
  try {
    fuzz::check_mesh_contract(geometry::load_mesh(fuzz::write_scratch("model.obj", obj), options));
  } catch (const geometry::GeometryError&) {
  }
  return 0;
}
