// Texture images through load_texture_rgba (import.cpp: OpenCV's decoders, then the conversion
// of grey, RGB, RGBA and 16-bit images to RGBA8). OpenCV picks the decoder by the content.
#include "auvnet/geometry/error.h"
#include "auvnet/geometry/import.h"
#include "fuzz_support.h"

using namespace auvnet;

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, size_t size) {
  try {
    const cv::Mat rgba = geometry::load_texture_rgba(fuzz::write_scratch("texture.img", fuzz::as_text(data, size)));
    if (rgba.empty() || rgba.type() != CV_8UC4) fuzz::broken_contract("a texture that is not RGBA8");
  } catch (const geometry::GeometryError&) {
  }
  return 0;
}
