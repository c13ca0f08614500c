// Rendered frames as OpenCV images for files, reports and videos: RGB, colour-mapped depth,
// palette semantics, and a labelled mosaic of camera views.
#pragma once

#include <opencv2/core.hpp>
#include <vector>

#include "render/renderer.h"

namespace wrft::harness {

cv::Mat RgbImage(const render::CameraFrame& frame);       // BGR 8-bit
cv::Mat DepthImage(const render::CameraFrame& frame);     // near bright, 0..80 m, sky black
cv::Mat SemanticImage(const render::CameraFrame& frame);  // render/semantic.h palette
// RGB | depth | semantic per row, one row per camera, each labelled with its name.
cv::Mat Mosaic(const std::vector<const render::CameraFrame*>& frames);

}  // namespace wrft::harness
