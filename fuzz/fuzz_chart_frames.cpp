// RUN/chart_frames.json through read_chart_frames (lib/texture/src/chart_frames_file.cpp), and
// the texture coordinates the frames then give (to_texture).
#include <cmath>

#include "auvnet/texture/chart_frames.h"
#include "auvnet/texture/error.h"
#include "fuzz_support.h"

using namespace auvnet;

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, size_t size) {
  try {
    const texture::ChartFrames frames = texture::read_chart_frames(fuzz::write_scratch("chart_frames.json", fuzz::as_text(data, size)));
    for (int k = 0; k < frames.charts(); ++k) {
      // Every UV must land on a texel: texture coordinates in [0, 1], never NaN.
      for (const Eigen::Vector2d& uv : {frames.lo[k], frames.hi[k], Eigen::Vector2d(0.5 * (frames.lo[k] + frames.hi[k]))}) {
        const Eigen::Vector2d t = frames.to_texture(k, uv);
        if (!(t.array() >= 0).all() || !(t.array() <= 1).all()) fuzz::broken_contract("texture coordinates outside [0, 1]");
      }
    }
  } catch (const texture::TextureError&) {
  }
  return 0;
}
