// Conversions with OpenCV.
#include "harness/eval/frame_images.h"

#include <algorithm>
#include <cmath>
#include <opencv2/imgproc.hpp>

#include "render/semantic.h"

namespace wrft::harness {

cv::Mat RgbImage(const render::CameraFrame& f) {
  cv::Mat rgb(f.height, f.width, CV_8UC3, const_cast<uint8_t*>(f.rgb.data()));
  cv::Mat bgr;
  cv::cvtColor(rgb, bgr, cv::COLOR_RGB2BGR);
  return bgr;
}

cv::Mat DepthImage(const render::CameraFrame& f) {
  cv::Mat gray(f.height, f.width, CV_8UC1, cv::Scalar(0));
  for (int i = 0; i < f.width * f.height && !f.depth_m.empty(); ++i) {
    const float d = f.depth_m[i];
    gray.data[i] =
        std::isfinite(d) ? static_cast<uint8_t>(255.0 * (1.0 - std::min(d, 80.0f) / 80.0)) : 0;
  }
  cv::Mat colour;
  cv::applyColorMap(gray, colour, cv::COLORMAP_INFERNO);
  return colour;
}

cv::Mat SemanticImage(const render::CameraFrame& f) {
  cv::Mat out(f.height, f.width, CV_8UC3, cv::Scalar(0, 0, 0));
  for (int i = 0; i < f.width * f.height && !f.semantic.empty(); ++i) {
    const auto& c =
        render::kSemanticPalette[std::min<int>(f.semantic[i], render::kNumSemanticClasses - 1)];
    out.data[3 * i] = c[2];
    out.data[3 * i + 1] = c[1];
    out.data[3 * i + 2] = c[0];
  }
  return out;
}

cv::Mat Mosaic(const std::vector<const render::CameraFrame*>& frames) {
  std::vector<cv::Mat> rows;
  int width = 0;
  for (const render::CameraFrame* f : frames) {
    cv::Mat row;
    cv::hconcat(std::vector<cv::Mat>{RgbImage(*f), DepthImage(*f), SemanticImage(*f)}, row);
    cv::putText(row, f->name, {6, 18}, cv::FONT_HERSHEY_SIMPLEX, 0.5, {255, 255, 255}, 2);
    cv::putText(row, f->name, {6, 18}, cv::FONT_HERSHEY_SIMPLEX, 0.5, {0, 0, 0}, 1);
    width = std::max(width, row.cols);
    rows.push_back(row);
  }
  for (cv::Mat& r : rows) {
    if (r.cols < width) cv::copyMakeBorder(r, r, 0, 0, 0, width - r.cols, cv::BORDER_CONSTANT);
  }
  cv::Mat out;
  cv::vconcat(rows, out);
  return out;
}

}  // namespace wrft::harness
