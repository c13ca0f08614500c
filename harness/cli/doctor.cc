// Doctor orchestration: each probe lives in the module owning its dependency.
#include "harness/cli/doctor.h"

#include <unistd.h>

#include <filesystem>
#include <iomanip>
#include <ostream>

#include "harness/eval/image_probe.h"
#include "harness/sim/sumo_probe.h"
#include "harness/eval/version.h"
#include "model/torch_probe.h"
#include "render/gl_probe.h"
#include "scoring/geometry_probe.h"

namespace wrft::harness {

std::vector<ProbeResult> RunDoctorProbes() {
  namespace fs = std::filesystem;
  const fs::path work_dir =
      fs::temp_directory_path() / ("wrft-doctor-" + std::to_string(::getpid()));
  fs::create_directories(work_dir);
  std::vector<ProbeResult> results;
  results.push_back(ProbeSumo(work_dir.string()));
  results.push_back(ProbeSumoOverTraci(work_dir.string()));
  results.push_back(render::ProbeOsmesa());
  results.push_back(model::ProbeTorch());
  results.push_back(model::ProbeBlas());
  results.push_back(scoring::ProbeFcl());
  results.push_back(scoring::ProbeGeos());
  results.push_back(ProbeOpenCv(work_dir.string()));
  std::error_code ignored;
  fs::remove_all(work_dir, ignored);
  return results;
}

int PrintDoctorReport(const std::vector<ProbeResult>& results, std::ostream& out) {
  int failures = 0;
  for (const ProbeResult& r : results) {
    out << (r.ok ? "ok    " : "FAIL  ") << std::left << std::setw(10) << r.name << r.detail << "\n";
    failures += r.ok ? 0 : 1;
  }
  out << (failures == 0 ? "all " + std::to_string(results.size()) + " checks passed"
                        : std::to_string(failures) + " of " + std::to_string(results.size()) +
                              " checks failed")
      << "\n";
  return failures;
}

std::vector<ComponentVersion> CollectVersions() {
  std::vector<ComponentVersion> v = {{"wrft", WrftVersion()},
                                     {"git revision", GitRevision()},
                                     {"SUMO", SumoVersion()},
                                     {"LibTorch", model::TorchVersion()},
                                     {"BLAS", model::BlasLibraryPath()},
                                     {"OpenCV", OpenCvVersion()}};
  for (const ComponentVersion& g : scoring::GeometryVersions()) v.push_back(g);
  v.push_back({"GL renderer", render::GlRendererDescription()});
  return v;
}

}  // namespace wrft::harness
