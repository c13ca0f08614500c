// Config YAML with strict keys; the field table is the one list of fields.
#include "model/config.h"

#include <yaml-cpp/yaml.h>

#include <filesystem>
#include <fstream>
#include <functional>
#include <sstream>
#include <vector>

namespace wrft::model {

namespace {

struct Field {
  const char* name;
  std::function<void(WorldRftConfig&, const YAML::Node&)> read;
  std::function<void(const WorldRftConfig&, YAML::Emitter&)> write;
};

template <typename T>
Field MakeField(const char* name, T WorldRftConfig::*member) {
  return {name, [member](WorldRftConfig& c, const YAML::Node& n) { c.*member = n.as<T>(); },
          [member, name](const WorldRftConfig& c, YAML::Emitter& e) {
            e << YAML::Key << name << YAML::Value << c.*member;
          }};
}

const std::vector<Field>& Fields() {
  static const std::vector<Field> fields = {
      MakeField("rig", &WorldRftConfig::rig),
      MakeField("rig_scale", &WorldRftConfig::rig_scale),
      MakeField("resnet_depth", &WorldRftConfig::resnet_depth),
      MakeField("width_multiplier", &WorldRftConfig::width_multiplier),
      MakeField("dim", &WorldRftConfig::dim),
      MakeField("heads", &WorldRftConfig::heads),
      MakeField("latent_mode", &WorldRftConfig::latent_mode),
      MakeField("queries_per_view", &WorldRftConfig::queries_per_view),
      MakeField("num_semantic_classes", &WorldRftConfig::num_semantic_classes),
      MakeField("geometry_encoder", &WorldRftConfig::geometry_encoder),
      MakeField("geometry_dim", &WorldRftConfig::geometry_dim),
      MakeField("use_target", &WorldRftConfig::use_target),
      MakeField("use_path", &WorldRftConfig::use_path),
      MakeField("path_points", &WorldRftConfig::path_points),
      MakeField("path_spacing_m", &WorldRftConfig::path_spacing_m),
      MakeField("traj_points", &WorldRftConfig::traj_points),
      MakeField("traj_interval_s", &WorldRftConfig::traj_interval_s),
      MakeField("refinement_iterations", &WorldRftConfig::refinement_iterations),
      MakeField("refinement_alpha", &WorldRftConfig::refinement_alpha),
      MakeField("sampling_offsets", &WorldRftConfig::sampling_offsets),
      MakeField("deep_supervision", &WorldRftConfig::deep_supervision),
      MakeField("use_world_model", &WorldRftConfig::use_world_model),
      MakeField("world_decoder_layers", &WorldRftConfig::world_decoder_layers),
      MakeField("weight_semantic", &WorldRftConfig::weight_semantic),
      MakeField("weight_reconstruction", &WorldRftConfig::weight_reconstruction),
      MakeField("weight_target", &WorldRftConfig::weight_target),
      MakeField("weight_trajectory", &WorldRftConfig::weight_trajectory),
      MakeField("weight_path", &WorldRftConfig::weight_path),
      MakeField("log_std_min", &WorldRftConfig::log_std_min),
      MakeField("log_std_max", &WorldRftConfig::log_std_max),
      MakeField("grpo_clip_eps", &WorldRftConfig::grpo_clip_eps),
      MakeField("kl_coef", &WorldRftConfig::kl_coef),
      MakeField("reference_coef", &WorldRftConfig::reference_coef),
      MakeField("entropy_coef", &WorldRftConfig::entropy_coef),
      MakeField("group_size", &WorldRftConfig::group_size),
      MakeField("ego_acceleration_input", &WorldRftConfig::ego_acceleration_input),
      MakeField("ego_speed_input", &WorldRftConfig::ego_speed_input),
      MakeField("trajectory_prior", &WorldRftConfig::trajectory_prior),
      MakeField("previous_frame_input", &WorldRftConfig::previous_frame_input),
      MakeField("lead_head", &WorldRftConfig::lead_head),
      MakeField("weight_lead", &WorldRftConfig::weight_lead),
  };
  return fields;
}

}  // namespace

bool IsTrainingOnlyField(const std::string& field) {
  static const char* const kFields[] = {
      "weight_semantic", "weight_reconstruction", "weight_target", "weight_trajectory",
      "grpo_clip_eps",   "kl_coef",               "reference_coef", "entropy_coef",
      "group_size",      "deep_supervision",      "weight_lead",    "weight_path"};
  for (const char* f : kFields) {
    if (field == f) return true;
  }
  return false;
}

void WorldRftConfig::ValidateOrThrow() const {
  auto demand = [](bool ok, const std::string& what) {
    if (!ok) throw ConfigError("WorldRftConfig." + what);
  };
  demand(resnet_depth == 18 || resnet_depth == 34 || resnet_depth == 50,
         "resnet_depth must be 18, 34 or 50, not " + std::to_string(resnet_depth));
  demand(width_multiplier > 0.0 && width_multiplier <= 4.0, "width_multiplier must be in (0, 4]");
  demand(dim > 0 && heads > 0 && dim % heads == 0, "dim must be a positive multiple of heads");
  demand(latent_mode == "view_queries" || latent_mode == "all_tokens",
         "latent_mode must be view_queries or all_tokens, not '" + latent_mode + "'");
  demand(queries_per_view > 0, "queries_per_view must be > 0");
  demand(num_semantic_classes > 1, "num_semantic_classes must be > 1");
  demand(geometry_dim > 0, "geometry_dim must be > 0");
  demand(path_points > 0 && traj_points > 0, "path_points and traj_points must be > 0");
  demand(path_spacing_m > 0.0 && traj_interval_s > 0.0, "path_spacing_m, traj_interval_s > 0");
  demand(refinement_iterations >= 0, "refinement_iterations must be >= 0");
  demand(sampling_offsets > 0, "sampling_offsets must be > 0");
  demand(world_decoder_layers > 0, "world_decoder_layers must be > 0");
  demand(log_std_min < log_std_max, "log_std_min must be < log_std_max");
  demand(grpo_clip_eps > 0.0 && grpo_clip_eps < 1.0, "grpo_clip_eps must be in (0, 1)");
  demand(weight_lead >= 0.0, "weight_lead must be >= 0");
  demand(weight_path >= 0.0, "weight_path must be >= 0");
  demand(group_size >= 2, "group_size must be >= 2");
  demand(rig_scale > 0.0, "rig_scale must be > 0");
  demand(trajectory_prior == "straight" || trajectory_prior == "path",
         "trajectory_prior must be straight or path, not '" + trajectory_prior + "'");
  demand(trajectory_prior != "path" || use_path,
         "trajectory_prior path needs use_path: true (without a path use straight)");
}

WorldRftConfig ParseConfigYaml(const std::string& text, const std::string& source) {
  YAML::Node doc;
  try {
    doc = YAML::Load(text);
  } catch (const YAML::Exception& e) {
    throw ConfigError(source + ": malformed YAML: " + e.what());
  }
  WorldRftConfig c;
  if (doc.IsNull()) return c;
  if (!doc.IsMap()) throw ConfigError(source + ": expected a mapping of config fields");
  for (const auto& kv : doc) {
    const std::string key = kv.first.as<std::string>();
    const Field* field = nullptr;
    for (const Field& f : Fields()) {
      if (key == f.name) field = &f;
    }
    if (!field) throw ConfigError(source + ": unknown config field '" + key + "'");
    try {
      field->read(c, kv.second);
    } catch (const YAML::Exception&) {
      throw ConfigError(source + ":" + std::to_string(kv.second.Mark().line + 1) + ": " + key +
                        ": wrong type ('" + kv.second.Scalar() + "')");
    }
  }
  try {
    c.ValidateOrThrow();
  } catch (const ConfigError& e) {
    throw ConfigError(source + ": " + e.what());
  }
  return c;
}

WorldRftConfig LoadConfigFile(const std::string& path) {
  std::ifstream in(path);
  if (!in) throw ConfigError(path + ": cannot open config file");
  std::stringstream buf;
  buf << in.rdbuf();
  return ParseConfigYaml(buf.str(), path);
}

std::string ConfigToYaml(const WorldRftConfig& c) {
  YAML::Emitter e;
  e << YAML::BeginMap;
  for (const Field& f : Fields()) f.write(c, e);
  e << YAML::EndMap;
  return std::string(e.c_str()) + "\n";
}

std::string ConfigsDir() { return WRFT_MODEL_CONFIGS_DIR; }

WorldRftConfig LoadConfig(const std::string& name_or_path) {
  if (std::filesystem::exists(name_or_path)) return LoadConfigFile(name_or_path);
  const std::string shipped = ConfigsDir() + "/" + name_or_path + ".yaml";
  if (std::filesystem::exists(shipped)) return LoadConfigFile(shipped);
  throw ConfigError("unknown model config '" + name_or_path +
                    "' (shipped: tiny, tiny_previous_frame, tiny_previous_frame_lead, paper)");
}

}  // namespace wrft::model
