#include "harness/train/curves.h"

#include <cmath>
#include <filesystem>
#include <fstream>
#include <iomanip>
#include <limits>
#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>
#include <sstream>

namespace wrft::train {

CurveLog::CurveLog(std::string csv_path, std::vector<std::string> columns, bool resume,
                   int64_t resume_step)
    : csv_path_(std::move(csv_path)), columns_(std::move(columns)) {
  if (resume && std::filesystem::exists(csv_path_)) {
    std::ifstream in(csv_path_);
    std::string line;
    std::getline(in, line);  // header
    while (std::getline(in, line)) {
      std::istringstream ls(line);
      std::string cell;
      std::getline(ls, cell, ',');
      const int64_t step = std::stoll(cell);
      if (step >= resume_step) break;
      std::vector<double> row;
      while (std::getline(ls, cell, ',')) row.push_back(cell.empty() ? NAN : std::stod(cell));
      row.resize(columns_.size(), NAN);
      steps_.push_back(step);
      rows_.push_back(row);
    }
  }
  std::ofstream out(csv_path_, std::ios::trunc);
  out << "step";
  for (const std::string& c : columns_) out << "," << c;
  out << "\n";
  for (size_t i = 0; i < rows_.size(); ++i) {
    out << steps_[i];
    for (double v : rows_[i]) out << "," << std::setprecision(9) << v;
    out << "\n";
  }
}

void CurveLog::Add(int64_t step, const std::map<std::string, double>& values) {
  std::vector<double> row;
  for (const std::string& c : columns_) {
    auto it = values.find(c);
    row.push_back(it == values.end() ? NAN : it->second);
  }
  std::ofstream out(csv_path_, std::ios::app);
  out << step;
  for (double v : row) {
    out << ",";
    if (std::isfinite(v)) out << std::setprecision(9) << v;
  }
  out << "\n";
  steps_.push_back(step);
  rows_.push_back(row);
}

void CurveLog::Plot(const std::string& png_path, const std::string& title) const {
  const int panel_w = 420, panel_h = 220, cols = 3;
  const int n = static_cast<int>(columns_.size());
  const int rows = (n + cols - 1) / cols;
  cv::Mat img(40 + rows * panel_h, cols * panel_w, CV_8UC3, cv::Scalar(255, 255, 255));
  cv::putText(img, title, {10, 26}, cv::FONT_HERSHEY_SIMPLEX, 0.7, {0, 0, 0}, 2);
  for (int c = 0; c < n; ++c) {
    const int x0 = (c % cols) * panel_w + 50, y0 = 40 + (c / cols) * panel_h + 25;
    const int w = panel_w - 70, h = panel_h - 60;
    double lo = std::numeric_limits<double>::max(), hi = -lo;
    for (const auto& r : rows_) {
      if (std::isfinite(r[c])) {
        lo = std::min(lo, r[c]);
        hi = std::max(hi, r[c]);
      }
    }
    cv::rectangle(img, {x0, y0}, {x0 + w, y0 + h}, {200, 200, 200});
    std::ostringstream label;
    label << columns_[c];
    if (lo <= hi) label << "  [" << std::setprecision(3) << lo << ", " << hi << "]";
    cv::putText(img, label.str(), {x0, y0 - 6}, cv::FONT_HERSHEY_SIMPLEX, 0.45, {0, 0, 0}, 1);
    if (!(lo <= hi) || steps_.empty()) continue;
    if (hi - lo < 1e-12) hi = lo + 1e-12;
    const double s0 = static_cast<double>(steps_.front()),
                 s1 = std::max(s0 + 1, static_cast<double>(steps_.back()));
    cv::Point prev(-1, -1);
    for (size_t i = 0; i < rows_.size(); ++i) {
      if (!std::isfinite(rows_[i][c])) continue;
      const cv::Point p(x0 + static_cast<int>((steps_[i] - s0) / (s1 - s0) * w),
                        y0 + h - static_cast<int>((rows_[i][c] - lo) / (hi - lo) * h));
      if (prev.x >= 0) cv::line(img, prev, p, {180, 80, 20}, 1, cv::LINE_AA);
      prev = p;
    }
    cv::putText(img, std::to_string(steps_.front()), {x0, y0 + h + 15}, cv::FONT_HERSHEY_SIMPLEX,
                0.4, {90, 90, 90}, 1);
    cv::putText(img, std::to_string(steps_.back()), {x0 + w - 40, y0 + h + 15},
                cv::FONT_HERSHEY_SIMPLEX, 0.4, {90, 90, 90}, 1);
  }
  const std::string tmp = png_path + ".tmp.png";
  cv::imwrite(tmp, img);
  std::filesystem::rename(tmp, png_path);
}

}  // namespace wrft::train
