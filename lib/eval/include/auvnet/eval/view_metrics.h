#pragma once
// Scores for single-view 3D reconstruction: the textured result rendered through the true views'
// cameras (texture::render_view) against the true renderings, and the predicted shape's points
// against the true ones. All throw EvalError for inputs of the wrong type, size or shape.
#include <Eigen/Core>
#include <opencv2/core.hpp>

namespace auvnet::eval {

// A CV_8UC4 BGRA view (alpha 0 off the shape, as render_view writes it) laid over white: a CV_8UC3
// BGR image with c * a + 255 * (1 - a), a = alpha / 255, rounded to the nearest integer. A CV_8UC3
// image comes back as a copy; any other type throws.
cv::Mat over_white(const cv::Mat& bgra);

// SSIM (Wang et al. 2004: 11 x 11 Gaussian window, sigma 1.5; OpenCV's cv::quality::QualitySSIM),
// as Texture Fields and AUV-Net score rendered views: the mean over the B, G, R channels of the
// mean SSIM map, 1 for identical images. a and b: non-empty, of one size, each CV_8UC4 (laid
// over white first, so the background counts as white) or CV_8UC3.
double ssim(const cv::Mat& a, const cv::Mat& b);

// Intersection over union of the silhouettes (alpha > 0) of two CV_8UC4 images of one size; 1 when
// both silhouettes are empty.
double silhouette_iou(const cv::Mat& a, const cv::Mat& b);

// Symmetric Chamfer distance of A (#A by 3) and B (#B by 3), both non-empty and finite:
//   (mean over a in A of |a - nearest(a, B)| + mean over b in B of |b - nearest(b, A)|) / 2
// with Euclidean, not squared, distances, and the two one-sided means averaged, not summed. Papers
// that report squared distances or the sum of the two means give other numbers for the same shapes.
double chamfer_distance(const Eigen::MatrixXd& A, const Eigen::MatrixXd& B);

}  // namespace auvnet::eval
