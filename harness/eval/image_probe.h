// `wrft doctor` check of OpenCV image I/O, used for camera mosaics, reports and videos.
#pragma once

#include <string>

#include "core/probe.h"

namespace wrft::harness {

// Writes a 32x32 colour gradient PNG into `work_dir` and reads it back unchanged.
ProbeResult ProbeOpenCv(const std::string& work_dir);
std::string OpenCvVersion();

}  // namespace wrft::harness
