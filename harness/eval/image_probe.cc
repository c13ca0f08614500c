// OpenCV PNG round trip.
#include "harness/eval/image_probe.h"

#include <filesystem>
#include <opencv2/core.hpp>
#include <opencv2/imgcodecs.hpp>

namespace wrft::harness {

ProbeResult ProbeOpenCv(const std::string& work_dir) {
  ProbeResult r{"opencv", false, ""};
  const std::string path = (std::filesystem::path(work_dir) / "doctor.png").string();
  try {
    cv::Mat image(32, 32, CV_8UC3);
    for (int v = 0; v < image.rows; ++v) {
      for (int u = 0; u < image.cols; ++u) image.at<cv::Vec3b>(v, u) = cv::Vec3b(u * 8, v * 8, 128);
    }
    if (!cv::imwrite(path, image)) return {"opencv", false, "cv::imwrite failed for " + path};
    const cv::Mat back = cv::imread(path, cv::IMREAD_COLOR);
    r.ok = !back.empty() && back.size() == image.size() && cv::norm(back, image, cv::NORM_INF) == 0;
    r.detail = r.ok ? "wrote and read back " + path : "PNG read back differs from what was written";
  } catch (const std::exception& e) {
    r.detail = e.what();
  }
  return r;
}

std::string OpenCvVersion() { return CV_VERSION; }

}  // namespace wrft::harness
