// The demonstration dataset's files (docs/dataset.md): little-endian binary shards and a JSON
// index.
#include "harness/train/dataset.h"

#include <sys/stat.h>

#include <cmath>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <sstream>

namespace wrft::train {

namespace fs = std::filesystem;
using nlohmann::json;

namespace {

constexpr char kShardMagic[8] = {'W', 'R', 'F', 'T', 'D', 'S', 'E', 'T'};

// Appends plain values and arrays to a byte buffer.
class Writer {
 public:
  template <typename T>
  void Put(const T& v) {
    const char* p = reinterpret_cast<const char*>(&v);
    bytes_.insert(bytes_.end(), p, p + sizeof(T));
  }
  template <typename T>
  void PutArray(const std::vector<T>& v) {
    Put<uint32_t>(static_cast<uint32_t>(v.size()));
    const char* p = reinterpret_cast<const char*>(v.data());
    bytes_.insert(bytes_.end(), p, p + v.size() * sizeof(T));
  }
  std::vector<char>& bytes() { return bytes_; }

 private:
  std::vector<char> bytes_;
};

// Reads what Writer wrote; every read is bounds-checked.
class Reader {
 public:
  Reader(const char* data, size_t size, std::string where)
      : data_(data), size_(size), where_(std::move(where)) {}
  template <typename T>
  T Get(const char* field) {
    Need(sizeof(T), field);
    T v;
    std::memcpy(&v, data_ + pos_, sizeof(T));
    pos_ += sizeof(T);
    return v;
  }
  template <typename T>
  std::vector<T> GetArray(const char* field, size_t max_count) {
    const uint32_t n = Get<uint32_t>(field);
    if (n > max_count) {
      throw DatasetError(where_ + ": field " + field + " holds " + std::to_string(n) +
                         " values, at most " + std::to_string(max_count) + " allowed");
    }
    Need(n * sizeof(T), field);
    std::vector<T> v(n);
    std::memcpy(v.data(), data_ + pos_, n * sizeof(T));
    pos_ += n * sizeof(T);
    return v;
  }
  size_t pos() const { return pos_; }

 private:
  void Need(size_t n, const char* field) {
    if (pos_ + n > size_) throw DatasetError(where_ + ": truncated in field " + field);
  }
  const char* data_;
  size_t size_, pos_ = 0;
  std::string where_;
};

void Expect(bool ok, const std::string& where, const std::string& what) {
  if (!ok) throw DatasetError(where + ": " + what);
}

bool IsRegularFile(const std::string& path) {
  struct stat st;
  return ::stat(path.c_str(), &st) == 0 && S_ISREG(st.st_mode);
}

}  // namespace

bool DatasetShape::operator==(const DatasetShape& o) const {
  return views == o.views && height_px == o.height_px && width_px == o.width_px &&
         traj_points == o.traj_points && path_points == o.path_points &&
         path_spacing_m == o.path_spacing_m;
}

int DatasetIndex::TotalSamples() const {
  int n = 0;
  for (const ShardEntry& s : shards) n += s.samples;
  return n;
}

void ValidateSample(const Sample& s, const DatasetShape& sh, const std::string& where) {
  const size_t pixels = static_cast<size_t>(sh.views) * sh.height_px * sh.width_px;
  const size_t quarter = static_cast<size_t>(sh.views) * sh.QuarterHeight() * sh.QuarterWidth();
  auto size_is = [&](size_t got, size_t want, const char* field) {
    Expect(got == want, where,
           std::string("field ") + field + " has " + std::to_string(got) + " values, expected " +
               std::to_string(want));
  };
  size_is(s.plan.size(), 3u * sh.traj_points, "plan");
  size_is(s.path.size(), 2u * sh.path_points, "path");
  size_is(s.path_mask.size(), sh.path_points, "path_mask");
  size_is(s.rgb.size(), pixels * 3, "rgb");
  size_is(s.semantic_q.size(), quarter, "semantic_q");
  size_is(s.log_depth_q.size(), quarter, "log_depth_q");
  Expect(s.command <= 2, where, "field command is " + std::to_string(s.command) + ", expected 0..2");
  for (float v : s.plan) Expect(std::isfinite(v), where, "field plan holds a non-finite value");
  for (float v : s.path) Expect(std::isfinite(v), where, "field path holds a non-finite value");
  Expect(std::isfinite(s.speed_mps) && std::isfinite(s.accel_mps2), where,
         "field speed_mps or accel_mps2 is not finite");
  for (const AgentFuture& a : s.agents) {
    size_is(a.present.size(), kFutureSteps, "agents.present");
    size_is(a.pose.size(), 3u * kFutureSteps, "agents.pose");
  }
}

uint64_t WriteShard(const std::string& path, const DatasetShape& sh,
                    const std::vector<Sample>& samples) {
  Writer w;
  w.Put<int32_t>(kDatasetFormatVersion);
  for (int v : {sh.views, sh.height_px, sh.width_px, sh.traj_points, sh.path_points})
    w.Put<int32_t>(v);
  w.Put<double>(sh.path_spacing_m);
  w.Put<uint32_t>(static_cast<uint32_t>(samples.size()));
  for (size_t i = 0; i < samples.size(); ++i) {
    const Sample& s = samples[i];
    ValidateSample(s, sh, path + " sample " + std::to_string(i));
    w.Put(s.scenario_index);
    w.Put(s.step);
    w.Put(s.time_s);
    w.Put(s.next);
    w.Put(s.command);
    w.Put(s.speed_mps);
    w.Put(s.accel_mps2);
    w.PutArray(s.plan);
    w.PutArray(s.path);
    w.PutArray(s.path_mask);
    w.PutArray(s.rgb);
    w.PutArray(s.semantic_q);
    w.PutArray(s.log_depth_q);
    w.Put<uint32_t>(static_cast<uint32_t>(s.agents.size()));
    for (const AgentFuture& a : s.agents) {
      w.Put(a.cls);
      w.Put(a.length_m);
      w.Put(a.width_m);
      w.PutArray(a.present);
      w.PutArray(a.pose);
    }
  }
  const uint64_t checksum = Fnv1a64(w.bytes().data(), w.bytes().size());
  const std::string tmp = path + ".tmp";
  {
    std::ofstream out(tmp, std::ios::binary | std::ios::trunc);
    out.write(kShardMagic, sizeof(kShardMagic));
    out.write(w.bytes().data(), static_cast<std::streamsize>(w.bytes().size()));
    out.write(reinterpret_cast<const char*>(&checksum), sizeof(checksum));
    out.flush();
    if (!out) throw DatasetError(tmp + ": cannot write the shard (disk full?)");
  }
  fs::rename(tmp, path);
  return checksum;
}

std::vector<Sample> ReadShard(const std::string& path, const DatasetShape& sh,
                              uint64_t* checksum_out) {
  Expect(IsRegularFile(path), path, "shard file does not exist or is not a regular file");
  std::ifstream in(path, std::ios::binary);
  std::vector<char> bytes((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  Expect(bytes.size() >= sizeof(kShardMagic) + 8 + 4, path, "empty or truncated shard");
  Expect(std::memcmp(bytes.data(), kShardMagic, sizeof(kShardMagic)) == 0, path,
         "not a wrft dataset shard (bad magic)");
  const char* payload = bytes.data() + sizeof(kShardMagic);
  const size_t payload_size = bytes.size() - sizeof(kShardMagic) - sizeof(uint64_t);
  uint64_t stored;
  std::memcpy(&stored, payload + payload_size, sizeof(stored));
  const uint64_t checksum = Fnv1a64(payload, payload_size);
  Expect(checksum == stored, path, "checksum mismatch: the shard is corrupt or truncated");
  if (checksum_out) *checksum_out = checksum;
  Reader r(payload, payload_size, path);
  const int32_t version = r.Get<int32_t>("format_version");
  Expect(version == kDatasetFormatVersion, path,
         "format version " + std::to_string(version) + ", this wrft reads " +
             std::to_string(kDatasetFormatVersion));
  DatasetShape got;
  got.views = r.Get<int32_t>("views");
  got.height_px = r.Get<int32_t>("height_px");
  got.width_px = r.Get<int32_t>("width_px");
  got.traj_points = r.Get<int32_t>("traj_points");
  got.path_points = r.Get<int32_t>("path_points");
  got.path_spacing_m = r.Get<double>("path_spacing_m");
  Expect(got == sh, path, "sample shape differs from the dataset index's");
  const uint32_t n = r.Get<uint32_t>("samples");
  const size_t big = 1u << 26;
  std::vector<Sample> samples;
  samples.reserve(std::min<uint32_t>(n, 100000));
  for (uint32_t i = 0; i < n; ++i) {
    Sample s;
    s.scenario_index = r.Get<int32_t>("scenario_index");
    s.step = r.Get<int32_t>("step");
    s.time_s = r.Get<float>("time_s");
    s.next = r.Get<int32_t>("next");
    s.command = r.Get<uint8_t>("command");
    s.speed_mps = r.Get<float>("speed_mps");
    s.accel_mps2 = r.Get<float>("accel_mps2");
    s.plan = r.GetArray<float>("plan", big);
    s.path = r.GetArray<float>("path", big);
    s.path_mask = r.GetArray<uint8_t>("path_mask", big);
    s.rgb = r.GetArray<uint8_t>("rgb", big);
    s.semantic_q = r.GetArray<uint8_t>("semantic_q", big);
    s.log_depth_q = r.GetArray<float>("log_depth_q", big);
    const uint32_t agents = r.Get<uint32_t>("agents");
    Expect(agents <= 100000, path, "field agents holds " + std::to_string(agents) + " agents");
    for (uint32_t a = 0; a < agents; ++a) {
      AgentFuture f;
      f.cls = r.Get<uint8_t>("agents.cls");
      f.length_m = r.Get<float>("agents.length_m");
      f.width_m = r.Get<float>("agents.width_m");
      f.present = r.GetArray<uint8_t>("agents.present", kFutureSteps);
      f.pose = r.GetArray<float>("agents.pose", 3 * kFutureSteps);
      s.agents.push_back(std::move(f));
    }
    ValidateSample(s, sh, path + " sample " + std::to_string(i));
    Expect(s.next == -1 || (s.next > static_cast<int32_t>(i) && s.next < static_cast<int32_t>(n)),
           path, "sample " + std::to_string(i) + ": field next points outside the shard");
    samples.push_back(std::move(s));
  }
  Expect(r.pos() == payload_size, path, "trailing bytes after the last sample");
  return samples;
}

void WriteIndex(const std::string& dir, const DatasetIndex& x) {
  json j;
  j["format_version"] = x.format_version;
  j["shape"] = {{"views", x.shape.views},
                {"height_px", x.shape.height_px},
                {"width_px", x.shape.width_px},
                {"traj_points", x.shape.traj_points},
                {"path_points", x.shape.path_points},
                {"path_spacing_m", x.shape.path_spacing_m}};
  j["suite"] = x.suite;
  j["policy"] = x.policy;
  j["label"] = x.label;
  j["mixing"] = x.mixing;
  j["rig"] = x.rig;
  j["rig_scale"] = x.rig_scale;
  j["git_revision"] = x.git_revision;
  j["seeds"] = x.seeds;
  j["total_samples"] = x.TotalSamples();
  for (const ShardEntry& s : x.shards) {
    std::ostringstream hex;
    hex << std::hex << s.checksum;
    j["shards"].push_back({{"file", s.file},
                           {"scenario_index", s.scenario_index},
                           {"scenario", s.scenario},
                           {"samples", s.samples},
                           {"fnv1a64", hex.str()}});
  }
  if (x.shards.empty()) j["shards"] = json::array();
  const std::string path = (fs::path(dir) / "index.json").string();
  {
    std::ofstream out(path + ".tmp");
    out << j.dump(1) << "\n";
    out.flush();
    if (!out) throw DatasetError(path + ": cannot write the index (disk full?)");
  }
  fs::rename(path + ".tmp", path);
}

DatasetIndex ReadIndex(const std::string& dir) {
  const std::string path = (fs::path(dir) / "index.json").string();
  Expect(fs::is_directory(dir), dir, "dataset folder does not exist");
  Expect(IsRegularFile(path), path, "no dataset index (run wrft collect --out " + dir + ")");
  json j;
  try {
    std::ifstream in(path);
    j = json::parse(in);
  } catch (const std::exception& e) {
    throw DatasetError(path + ": not valid JSON: " + e.what());
  }
  DatasetIndex x;
  auto field = [&](const json& obj, const char* name) -> const json& {
    if (!obj.is_object() || !obj.contains(name))
      throw DatasetError(path + ": missing field " + name);
    return obj.at(name);
  };
  try {
    x.format_version = field(j, "format_version").get<int>();
    Expect(x.format_version == kDatasetFormatVersion, path,
           "field format_version is " + std::to_string(x.format_version) + ", this wrft reads " +
               std::to_string(kDatasetFormatVersion));
    const json& sh = field(j, "shape");
    x.shape.views = field(sh, "views").get<int>();
    x.shape.height_px = field(sh, "height_px").get<int>();
    x.shape.width_px = field(sh, "width_px").get<int>();
    x.shape.traj_points = field(sh, "traj_points").get<int>();
    x.shape.path_points = field(sh, "path_points").get<int>();
    x.shape.path_spacing_m = field(sh, "path_spacing_m").get<double>();
    x.suite = field(j, "suite").get<std::string>();
    x.policy = field(j, "policy").get<std::string>();
    x.label = field(j, "label").get<std::string>();
    x.mixing = field(j, "mixing").get<double>();
    x.rig = field(j, "rig").get<std::string>();
    x.rig_scale = field(j, "rig_scale").get<double>();
    x.git_revision = field(j, "git_revision").get<std::string>();
    x.seeds = field(j, "seeds").get<std::vector<uint64_t>>();
    for (const json& s : field(j, "shards")) {
      ShardEntry e;
      e.file = field(s, "file").get<std::string>();
      e.scenario_index = field(s, "scenario_index").get<int>();
      e.scenario = field(s, "scenario").get<std::string>();
      e.samples = field(s, "samples").get<int>();
      e.checksum = std::stoull(field(s, "fnv1a64").get<std::string>(), nullptr, 16);
      x.shards.push_back(e);
    }
  } catch (const DatasetError&) {
    throw;
  } catch (const std::exception& e) {
    throw DatasetError(path + ": bad field value: " + e.what());
  }
  Expect(x.shape.views >= 1 && x.shape.height_px >= 4 && x.shape.width_px >= 4 &&
             x.shape.traj_points >= 1 && x.shape.path_points >= 1,
         path, "field shape holds a non-positive size");
  return x;
}

}  // namespace wrft::train
