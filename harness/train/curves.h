// Training curves: one CSV row per logged step, and a PNG of chosen columns (OpenCV) for a glance.
#pragma once

#include <map>
#include <string>
#include <vector>

namespace wrft::train {

class CurveLog {
 public:
  // Appends to csv_path when resuming (rows at or after resume_step are dropped first).
  CurveLog(std::string csv_path, std::vector<std::string> columns, bool resume, int64_t resume_step);
  void Add(int64_t step, const std::map<std::string, double>& values);
  // A PNG with one panel per column (x: step), written atomically.
  void Plot(const std::string& png_path, const std::string& title) const;

 private:
  std::string csv_path_;
  std::vector<std::string> columns_;
  std::vector<int64_t> steps_;
  std::vector<std::vector<double>> rows_;
};

}  // namespace wrft::train
