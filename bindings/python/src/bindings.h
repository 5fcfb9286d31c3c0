#pragma once
// What the three translation units of the `auvnet` extension module share: the NumPy image
// conversions, the Python callbacks called from C++ (with the GIL taken back, and the first Python
// error kept for the caller), and one binding function per layer.
//   module.cpp  the module, the exception hierarchy, geometry and datasets (no Torch headers)
//   run.cpp     a trained run: map points, export, transfer, evaluate (no Torch headers)
//   fit.cpp     training and the run's preset (the one file that includes LibTorch's headers)
#include <pybind11/numpy.h>
#include <pybind11/pybind11.h>
#include <pybind11/stl.h>

#include <filesystem>
#include <functional>
#include <memory>
#include <optional>
#include <opencv2/core.hpp>
#include <string>
#include <utility>

namespace auvnet::python {

namespace py = pybind11;

// An H x W x C uint8 array copied from a CV_8UC1/3/4 image (channels as the library keeps them:
// R, G, B, A). An empty image gives None.
py::object image_to_numpy(const cv::Mat& image);

// An H x W x 4 CV_8UC4 RGBA image from an H x W, H x W x 3 or H x W x 4 uint8 array (alpha 255
// where none is given). Throws ValueError naming `what` for any other shape or type.
cv::Mat image_from_numpy(const py::array& array, const std::string& what);

// The first Python error raised by any callback of one library call. The library's work goes on
// on its own threads (or between training steps) without the GIL; once a callback has failed,
// later ones are skipped, `failed()` asks training to stop, and the caller re-raises the error
// after the library call has returned (when no C++ frame of the library is left between it and
// Python).
class CallbackErrors {
 public:
  bool failed() const { return static_cast<bool>(error_); }
  // Runs `call` with the GIL held; a Python exception it raises is kept, not thrown.
  template <typename Call>
  void run(Call&& call) {
    if (failed()) return;
    py::gil_scoped_acquire gil;
    try {
      call();
    } catch (py::error_already_set& e) {
      error_ = std::make_shared<py::error_already_set>(std::move(e));
    }
  }
  // Raises the kept error, if any (with the GIL held).
  void rethrow() {
    if (error_) {
      std::shared_ptr<py::error_already_set> error = std::move(error_);
      throw *error;
    }
  }

 private:
  std::shared_ptr<py::error_already_set> error_;
};

// A callback argument: a Python callable, or None (Optional[Callable] in the signatures).
using Callback = std::optional<py::function>;

// `callback` as a std::function that the library can call from any of its threads; None gives an
// empty function, so the library skips the call. The function holds a pointer, not a reference
// count: the library copies it without the GIL, and `callback` (an argument of the binding)
// outlives the library call.
template <typename... Args>
std::function<void(Args...)> python_callback(const Callback& callback, CallbackErrors& errors) {
  if (!callback) return {};
  return [call = &*callback, errors = &errors](Args... args) { errors->run([&] { (*call)(args...); }); };
}

// The side of the voxel grid the run's model encodes (its preset's [model] voxel_resolution).
// Throws LearnError naming the run's preset file.
int run_voxel_resolution(const std::filesystem::path& run);

void bind_geometry(py::module_& m);
void bind_datasets(py::module_& m);
void bind_run(py::module_& m);
void bind_fit(py::module_& m);

}  // namespace auvnet::python
