#include "model/checkpoint.h"

#include <algorithm>
#include <filesystem>
#include <sstream>

namespace wrft::model {

namespace {

torch::Tensor StringTensor(const std::string& s) {
  return torch::from_blob(const_cast<char*>(s.data()), {static_cast<int64_t>(s.size())},
                          torch::kUInt8)
      .clone();
}

std::string TensorString(const torch::Tensor& t) {
  const torch::Tensor c = t.contiguous();
  return std::string(reinterpret_cast<const char*>(c.data_ptr<uint8_t>()), c.numel());
}

// FNV-1a over the named tensors' names and bytes (float data as stored), in name order.
int64_t TensorChecksum(const std::vector<std::pair<std::string, torch::Tensor>>& named) {
  uint64_t h = 1469598103934665603ull;
  auto mix = [&h](const void* data, size_t n) {
    const auto* b = static_cast<const unsigned char*>(data);
    for (size_t i = 0; i < n; ++i) h = (h ^ b[i]) * 1099511628211ull;
  };
  std::vector<std::pair<std::string, torch::Tensor>> sorted = named;
  std::sort(sorted.begin(), sorted.end(),
            [](const auto& a, const auto& b) { return a.first < b.first; });
  for (const auto& [name, t] : sorted) {
    mix(name.data(), name.size());
    const torch::Tensor c = t.detach().contiguous().cpu();
    mix(c.data_ptr(), c.numel() * c.element_size());
  }
  return static_cast<int64_t>(h & 0x7fffffffffffffffull);
}

std::vector<std::pair<std::string, torch::Tensor>> ModelTensors(WorldRft& model) {
  std::vector<std::pair<std::string, torch::Tensor>> out;
  for (const auto& p : model->named_parameters()) out.push_back({"param." + p.key(), p.value()});
  for (const auto& b : model->named_buffers()) out.push_back({"buffer." + b.key(), b.value()});
  return out;
}

torch::serialize::InputArchive OpenArchive(const std::string& path) {
  if (!std::filesystem::exists(path))
    throw CheckpointError(path + ": checkpoint file does not exist");
  if (!std::filesystem::is_regular_file(path))
    throw CheckpointError(path + ": not a regular file (a folder, FIFO or device)");
  torch::serialize::InputArchive archive;
  archive.load_from(path);  // LibTorch's errors: NamingTheCheckpoint, around every read
  torch::Tensor version;
  if (!archive.try_read("wrft_format_version", version)) {
    throw CheckpointError(path + ": not a wrft checkpoint (no format version)");
  }
  if (version.item<int64_t>() != kCheckpointFormatVersion) {
    throw CheckpointError(path + ": checkpoint format " + std::to_string(version.item<int64_t>()) +
                          ", this wrft reads format " + std::to_string(kCheckpointFormatVersion));
  }
  return archive;
}

// The lines of two config YAMLs that differ, "field: a vs b".
std::string ConfigDiff(const std::string& a, const std::string& b) {
  std::istringstream sa(a), sb(b);
  std::string la, lb, diff;
  while (std::getline(sa, la) && std::getline(sb, lb)) {
    if (IsTrainingOnlyField(la.substr(0, la.find(':')))) continue;
    if (la != lb)
      diff += (diff.empty() ? "" : "; ") + la + " (checkpoint) vs " + lb.substr(lb.find(':') + 2);
  }
  return diff;
}

}  // namespace

void SaveCheckpoint(const std::string& path, WorldRft& model, torch::optim::Optimizer* optimizer,
                    int64_t step) {
  torch::serialize::OutputArchive archive;
  if (optimizer) {
    torch::serialize::OutputArchive optim;
    optimizer->save(optim);
    archive.write("optimizer", optim);
  }
  archive.write("train_step", torch::tensor(step));
  archive.write("wrft_format_version", torch::tensor(kCheckpointFormatVersion));
  archive.write("config_yaml", StringTensor(ConfigToYaml(model->config)));
  for (const auto& p : model->named_parameters())
    archive.write("param." + p.key(), p.value().detach());
  for (const auto& b : model->named_buffers()) archive.write("buffer." + b.key(), b.value());
  archive.write("tensor_checksum", torch::tensor(TensorChecksum(ModelTensors(model))));
  const std::string tmp = path + ".tmp";
  archive.save_to(tmp);
  std::filesystem::rename(tmp, path);  // never leave a half-written checkpoint under `path`
}

namespace {

WorldRftConfig ReadCheckpointConfigUnchecked(const std::string& path) {
  torch::serialize::InputArchive archive = OpenArchive(path);
  torch::Tensor yaml;
  if (!archive.try_read("config_yaml", yaml)) throw CheckpointError(path + ": no config stored");
  return ParseConfigYaml(TensorString(yaml), path + " (embedded config)");
}

// The backbone's first convolution: the one parameter previous_frame_input widens.
constexpr const char* kStemWeight = "backbone.stem.0.weight";

// for_init (InitFromCheckpoint): the checkpoint may lack previous_frame_input where `model` has
// it (its stem weights then fill the current frame's 3 input channels and the difference
// channels start at zero), may lack lead_head (the head keeps its initial weights), and may
// differ in ego_speed_input (no parameter depends on it: the embedding's speed column is kept).
void LoadCheckpointIntoUnchecked(const std::string& path, WorldRft& model, bool for_init = false) {
  torch::serialize::InputArchive archive = OpenArchive(path);
  torch::Tensor yaml;
  if (!archive.try_read("config_yaml", yaml)) throw CheckpointError(path + ": no config stored");
  // Re-written from its parsed form, so a field newer than the checkpoint reads as its default.
  WorldRftConfig stored_config =
      ParseConfigYaml(TensorString(yaml), path + " (embedded config)");
  const bool widen = for_init && !stored_config.previous_frame_input &&
                     model->config.previous_frame_input;
  if (widen) stored_config.previous_frame_input = true;
  const bool add_lead_head =
      for_init && !stored_config.lead_head && model->config.lead_head;
  if (add_lead_head) stored_config.lead_head = true;
  if (for_init) stored_config.ego_speed_input = model->config.ego_speed_input;
  const std::string stored = ConfigToYaml(stored_config), mine = ConfigToYaml(model->config);
  if (!ConfigDiff(stored, mine).empty()) {
    throw CheckpointError(
        path + ": checkpoint was saved with another config: " + ConfigDiff(stored, mine));
  }
  torch::NoGradGuard no_grad;
  for (auto& p : model->named_parameters()) {
    torch::Tensor t;
    if (!archive.try_read("param." + p.key(), t)) {
      if (add_lead_head && p.key().rfind("lead_head.", 0) == 0) continue;
      throw CheckpointError(path + ": missing parameter " + p.key());
    }
    if (widen && p.key() == kStemWeight && t.dim() == 4 && p.value().dim() == 4 &&
        t.size(1) * 2 == p.value().size(1)) {
      p.value().zero_();
      p.value().narrow(1, 0, t.size(1)).copy_(t);
      continue;
    }
    if (!t.sizes().equals(p.value().sizes())) {
      if (p.key() == "position_embedding") {
        // One embedding per input token: a different count means another camera layout.
        throw CheckpointError(path + ": the checkpoint was trained for " +
                              std::to_string(t.size(1)) + " image tokens, this rig layout gives " +
                              std::to_string(p.value().size(1)) +
                              " (rig or rig_scale differ from the checkpoint's; render with its "
                              "rig: " + model->config.rig + ")");
      }
      throw CheckpointError(path + ": parameter " + p.key() + " has the wrong shape");
    }
    p.value().copy_(t);
  }
  for (auto& b : model->named_buffers()) {
    torch::Tensor t;
    if (!archive.try_read("buffer." + b.key(), t))
      throw CheckpointError(path + ": missing buffer " + b.key());
    b.value().copy_(t);
  }
  // Checkpoints written since the checksum exists carry it; older ones load unchecked (and a
  // widened model, or one with a new lead head, no longer holds the checkpoint's tensors).
  torch::Tensor checksum;
  if (!widen && !add_lead_head && archive.try_read("tensor_checksum", checksum) &&
      checksum.item<int64_t>() != TensorChecksum(ModelTensors(model))) {
    throw CheckpointError(path +
                          ": the weights do not match their checksum (the file was modified or "
                          "damaged after it was saved)");
  }
}

int64_t LoadOptimizerStateUnchecked(const std::string& path, torch::optim::Optimizer& optimizer) {
  torch::serialize::InputArchive archive = OpenArchive(path);
  torch::serialize::InputArchive optim;
  if (!archive.try_read("optimizer", optim))
    throw CheckpointError(path + ": holds no optimizer state (not a training checkpoint)");
  try {
    optimizer.load(optim);
  } catch (const c10::Error& e) {
    throw CheckpointError(path + ": optimizer state does not fit this optimizer: " +
                          e.what_without_backtrace());
  }
  torch::Tensor step;
  return archive.try_read("train_step", step) ? step.item<int64_t>() : 0;
}

// Runs a read of `path`; whatever a damaged file makes LibTorch or the parsers throw becomes one
// CheckpointError naming the file (found by mutating checkpoints: a bare "Argument passed to at()
// was not in the map" reached the user).
template <typename F>
auto NamingTheCheckpoint(const std::string& path, F&& read) -> decltype(read()) {
  try {
    return read();
  } catch (const CheckpointError&) {
    throw;
  } catch (const c10::Error& e) {
    throw CheckpointError(path + ": not a readable wrft checkpoint (truncated or corrupt?): " +
                          e.what_without_backtrace());
  } catch (const std::exception& e) {
    throw CheckpointError(path + ": not a readable wrft checkpoint (truncated or corrupt?): " +
                          e.what());
  }
}
}  // namespace

WorldRftConfig ReadCheckpointConfig(const std::string& path) {
  return NamingTheCheckpoint(path, [&] { return ReadCheckpointConfigUnchecked(path); });
}

void LoadCheckpointInto(const std::string& path, WorldRft& model) {
  NamingTheCheckpoint(path, [&] { LoadCheckpointIntoUnchecked(path, model); });
}

void InitFromCheckpoint(const std::string& path, WorldRft& model) {
  NamingTheCheckpoint(path, [&] { LoadCheckpointIntoUnchecked(path, model, true); });
}

int64_t LoadOptimizerState(const std::string& path, torch::optim::Optimizer& optimizer) {
  return NamingTheCheckpoint(path, [&] { return LoadOptimizerStateUnchecked(path, optimizer); });
}

WorldRft LoadCheckpoint(const std::string& path, const CameraLayout& layout) {
  WorldRft model(ReadCheckpointConfig(path), layout);
  LoadCheckpointInto(path, model);
  model->FreezeGeometry();
  model->eval();
  return model;
}

}  // namespace wrft::model
