#pragma once
// The SVR network's input: a photograph-like image of one shape as a square RGB tensor. The
// training views (auv-svr render) have alpha 0 off the shape; every image is laid over white, so
// a photograph cut out on a white background and a rendered view look alike to the network.
#include <filesystem>
#include <string>

#include <opencv2/core.hpp>
#include <torch/torch.h>

namespace auvnet::svr {

// `image` (as cv::imread(IMREAD_UNCHANGED) gives it: 8 or 16 bits; grey, grey + alpha, BGR or
// BGRA) -> [3, size, size] float32 RGB in [0, 1]: laid over white where it has alpha, padded with
// white to a square around its middle, then resized (area averaging down, bilinear up). Throws
// SvrError naming `what` for an empty image or another depth or channel count.
torch::Tensor input_image(const cv::Mat& image, int size, const std::string& what);

// The same from an image file. Throws SvrError naming the file when it cannot be read as an image.
torch::Tensor read_input_image(const std::filesystem::path& file, int size);

}  // namespace auvnet::svr
