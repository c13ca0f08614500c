// YAML -> RigSpec with crop/scale folded into the intrinsics.
#include "render/rig.h"

#include "core/name_or_path.h"

#include <yaml-cpp/yaml.h>

#include <cmath>
#include <filesystem>

namespace wrft::render {

namespace fs = std::filesystem;

int RigSpec::StitchedWidth() const {
  int w = 0;
  for (const Camera& c : rig.cameras) w += c.width_px;
  return w;
}

int RigSpec::StitchedHeight() const {
  int h = 0;
  for (const Camera& c : rig.cameras) h = std::max(h, c.height_px);
  return h + pad_top_px + pad_bottom_px;
}

std::string RigsDir() { return WRFT_RIGS_DIR; }

namespace {

[[noreturn]] void Fail(const std::string& source, const YAML::Node& at, const std::string& field,
                       const std::string& what) {
  std::string where = source;
  if (at.IsDefined() && at.Mark().line >= 0) where += ":" + std::to_string(at.Mark().line + 1);
  throw RigError(where + ": " + field + ": " + what);
}

std::vector<double> Numbers(const std::string& src, const YAML::Node& n, const std::string& field,
                            size_t count) {
  if (!n.IsDefined()) Fail(src, n, field, "missing (required field)");
  if (!n.IsSequence() || n.size() != count) {
    Fail(src, n, field, "expected a list of " + std::to_string(count) + " numbers");
  }
  std::vector<double> out;
  for (size_t i = 0; i < count; ++i) {
    try {
      out.push_back(n[i].as<double>());
    } catch (const YAML::Exception&) {
      Fail(src, n[i], field + "[" + std::to_string(i) + "]",
           "expected a number, got '" + n[i].Scalar() + "'");
    }
  }
  return out;
}

double Number(const std::string& src, const YAML::Node& map, const std::string& key,
              const std::string& path, double fallback) {
  const YAML::Node n = map[key];
  if (!n.IsDefined()) return fallback;
  try {
    return n.as<double>();
  } catch (const YAML::Exception&) {
    Fail(src, n, path + "." + key, "expected a number, got '" + n.Scalar() + "'");
  }
}

}  // namespace

RigSpec LoadRigUnchecked(const std::string& name_or_path, double scale_override);

RigSpec LoadRig(const std::string& name_or_path, double scale_override) {
  try {
    return LoadRigUnchecked(name_or_path, scale_override);
  } catch (const YAML::Exception& e) {  // a conversion the checks below did not foresee
    throw RigError(name_or_path + ": " + e.what());
  }
}

RigSpec LoadRigUnchecked(const std::string& name_or_path, double scale_override) {
  const bool is_path = LooksLikePath(name_or_path);
  const std::string path =
      is_path ? name_or_path : (fs::path(RigsDir()) / (name_or_path + ".yaml")).string();
  if (!fs::is_regular_file(path)) {
    throw RigError(is_path ? "rig file '" + name_or_path + "' does not exist or is not a file"
                           : "unknown rig '" + name_or_path +
                                 "': not a shipped rig (navsim, nuscenes, bev); a rig file is a "
                                 "path with a '/' or ending in .yaml");
  }
  YAML::Node doc;
  try {
    doc = YAML::LoadFile(path);
  } catch (const YAML::Exception& e) {
    throw RigError(path + ": malformed YAML: " + e.what());
  }
  RigSpec spec;
  spec.source = path;
  spec.rig.name = doc["name"] ? doc["name"].as<std::string>() : fs::path(path).stem().string();
  const YAML::Node stitch = doc["stitch"];
  double scale = 1.0;
  if (stitch.IsDefined()) {
    spec.stitched = stitch["concatenate"] ? stitch["concatenate"].as<bool>() : true;
    scale = Number(path, stitch, "scale", "stitch", 1.0);
    if (stitch["pad"]) {
      const std::vector<double> pad = Numbers(path, stitch["pad"], "stitch.pad", 2);
      spec.pad_top_px = static_cast<int>(pad[0]);
      spec.pad_bottom_px = static_cast<int>(pad[1]);
    }
  }
  if (scale_override > 0.0) scale = scale_override;
  if (!(scale > 0.0)) Fail(path, stitch["scale"], "stitch.scale", "must be > 0");
  const YAML::Node cams = doc["cameras"];
  if (!cams.IsSequence() || cams.size() == 0)
    Fail(path, cams, "cameras", "expected a non-empty list");
  for (size_t i = 0; i < cams.size(); ++i) {
    const std::string p = "cameras[" + std::to_string(i) + "]";
    const YAML::Node& c = cams[i];
    Camera cam;
    if (!c["name"]) Fail(path, c, p + ".name", "missing (required field)");
    cam.name = c["name"].as<std::string>();
    const std::vector<double> image = Numbers(path, c["image"], p + ".image", 2);
    const std::vector<double> k = Numbers(path, c["intrinsics"], p + ".intrinsics", 4);
    const std::vector<double> pos = Numbers(path, c["position_m"], p + ".position_m", 3);
    std::vector<double> crop{0, 0, 0, 0};
    if (c["crop"]) crop = Numbers(path, c["crop"], p + ".crop", 4);  // top, bottom, left, right
    const double yaw = Number(path, c, "yaw_deg", p, 0.0) * 3.14159265358979323846 / 180.0;
    const double pitch = Number(path, c, "pitch_deg", p, 0.0) * 3.14159265358979323846 / 180.0;
    if (!(image[0] > 0 && image[1] > 0)) Fail(path, c["image"], p + ".image", "must be positive");
    if (!(k[0] > 0 && k[1] > 0))
      Fail(path, c["intrinsics"], p + ".intrinsics", "fx, fy must be > 0");
    const double cropped_w = image[0] - crop[2] - crop[3], cropped_h = image[1] - crop[0] - crop[1];
    if (!(cropped_w > 0 && cropped_h > 0))
      Fail(path, c["crop"], p + ".crop", "removes the whole image");
    cam.width_px = static_cast<int>(std::lround(cropped_w * scale));
    cam.height_px = static_cast<int>(std::lround(cropped_h * scale));
    if (cam.width_px < 1 || cam.height_px < 1) Fail(path, c, p, "scaled to less than one pixel");
    // Pixel centres map as u' = (u - left + 0.5) * s - 0.5.
    cam.K = {k[0] * scale, k[1] * scale, (k[2] - crop[2] + 0.5) * scale - 0.5,
             (k[3] - crop[0] + 0.5) * scale - 0.5};
    cam.X_EC = MakeCameraPose(Vec3{pos[0], pos[1], pos[2]}, yaw, pitch);
    spec.rig.cameras.push_back(cam);
  }
  return spec;
}

}  // namespace wrft::render
