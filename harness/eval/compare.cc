#include "harness/eval/compare.h"

#include <algorithm>
#include <cmath>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <iomanip>
#include <map>
#include <nlohmann/json.hpp>
#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>
#include <ostream>
#include <set>
#include <sstream>
#include <stdexcept>

namespace wrft::harness {

namespace fs = std::filesystem;
using nlohmann::json;

namespace {

struct Run {
  std::string dir, label;
  json summary;
  std::map<std::string, json> episodes;  // by scenario
};

const char* const kMetrics[] = {"score",
                                "no_at_fault_collisions",
                                "drivable_area_compliance",
                                "driving_direction_compliance",
                                "time_to_collision_within_bound",
                                "comfort",
                                "ego_progress"};
const char* const kShort[] = {"PDMS", "NC", "DAC", "DDC", "TTC", "C", "EP"};

json ReadJson(const fs::path& p) {
  std::ifstream in(p);
  if (!in) throw std::invalid_argument(p.string() + ": cannot open (is it a wrft run folder?)");
  try {
    return json::parse(in);
  } catch (const std::exception& e) {
    throw std::invalid_argument(p.string() + ": not valid JSON: " + e.what());
  }
}

Run LoadRun(const std::string& dir) {
  Run r;
  r.dir = dir;
  r.summary = ReadJson(fs::path(dir) / "summary.json");
  r.label = r.summary.value("policy", std::string("?")) + " (" +
            r.summary.value("mode", std::string("?")) + ")";
  const fs::path ep = fs::path(dir) / "episodes";
  if (fs::exists(ep)) {
    for (const auto& f : fs::directory_iterator(ep)) {
      if (f.path().extension() != ".json") continue;
      json e = ReadJson(f.path());
      const std::string name = e["scenario"].get<std::string>();
      r.episodes[name] = std::move(e);
    }
  }
  return r;
}

// j[key], or null where j has no such key (const json's operator[] must not see a missing key).
const json& Child(const json& j, const std::string& key) {
  static const json kNull;
  return j.is_object() && j.contains(key) ? j.at(key) : kNull;
}

double Get(const json& group, const char* key) {
  return group.is_object() && group.contains(key) && group[key].is_number() ? group[key].get<double>()
                                                                           : NAN;
}

std::string Num(double v, int precision = 4) {
  if (!std::isfinite(v)) return "-";
  std::ostringstream os;
  os << std::fixed << std::setprecision(precision) << v;
  return os.str();
}

std::string Diff(double v, double ref) {
  if (!std::isfinite(v) || !std::isfinite(ref)) return "";
  std::ostringstream os;
  os << " (" << std::showpos << std::fixed << std::setprecision(4) << v - ref << ")";
  return os.str();
}

// Episode figures of a run: at-fault collision windows per 100 windows, executed collision steps,
// off-road and reversing seconds and route completion (means over ok episodes).
std::map<std::string, double> EpisodeFigures(const Run& r) {
  double windows = 0, at_fault = 0, executed = 0, off = 0, route = 0, reversing = 0;
  int with_reversing = 0;
  int n = 0, failed = 0;
  for (const auto& [name, e] : r.episodes) {
    if (!e.value("ok", false)) {
      ++failed;
      continue;
    }
    ++n;
    windows += e["windows"].size();
    at_fault += e.value("at_fault_collisions", 0);
    executed += e.value("executed_collisions", 0);
    off += e.value("off_road_s", 0.0);
    if (e.contains("reversing_s")) {
      reversing += e["reversing_s"].get<double>();
      ++with_reversing;
    }
    route += e.value("route_completion", 0.0);
  }
  return {{"at_fault_per_100_windows", windows > 0 ? 100.0 * at_fault / windows : NAN},
          {"executed_collision_steps", executed},
          {"off_road_s_per_episode", n ? off / n : NAN},
          // NaN for runs made before wrft recorded it.
          {"reversing_s_per_episode", with_reversing ? reversing / with_reversing : NAN},
          {"route_completion", n ? route / n : NAN},
          {"failed_scenarios", static_cast<double>(failed)}};
}

void GroupTable(std::ostream& md, const std::vector<Run>& runs, const char* field,
                const char* title) {
  std::set<std::string> groups;
  for (const Run& r : runs)
    for (const auto& [g, v] : Child(r.summary, field).items()) groups.insert(g);
  md << "\n## " << title << " (PDMS; difference to the first run)\n\n| " << title << " |";
  for (const Run& r : runs) md << " " << r.label << " |";
  md << "\n|---|";
  for (size_t i = 0; i < runs.size(); ++i) md << "---|";
  md << "\n";
  for (const std::string& g : groups) {
    md << "| " << g << " |";
    const double ref = Get(Child(Child(runs[0].summary, field), g), "score");
    for (size_t i = 0; i < runs.size(); ++i) {
      const json& grp = Child(Child(runs[i].summary, field), g);
      const double v = Get(grp, "score");
      if (grp.is_object() && grp.value("status", std::string()) == "failed") {
        md << " failed |";
      } else {
        md << " " << Num(v) << (i ? Diff(v, ref) : "") << " |";
      }
    }
    md << "\n";
  }
}

cv::Mat FamilyBars(const std::vector<Run>& runs) {
  std::set<std::string> fams;
  for (const Run& r : runs)
    for (const auto& [g, v] : Child(r.summary, "per_family").items()) fams.insert(g);
  const int group_w = 24 * static_cast<int>(runs.size()) + 20, h = 360, top = 50, base = 300;
  cv::Mat img(h + 90, std::max(500, 60 + group_w * static_cast<int>(fams.size())), CV_8UC3,
              cv::Scalar(255, 255, 255));
  const cv::Scalar colours[] = {{180, 119, 31}, {14, 127, 255}, {44, 160, 44},
                                {40, 39, 214},  {189, 103, 148}, {75, 86, 140}};
  cv::putText(img, "PDMS per family", {10, 25}, cv::FONT_HERSHEY_SIMPLEX, 0.7, {0, 0, 0}, 2);
  for (size_t i = 0; i < runs.size(); ++i) {
    cv::rectangle(img, cv::Rect(220 + 180 * static_cast<int>(i) % 600, 8 + 18 * (static_cast<int>(i) / 3), 12, 12),
                  colours[i % 6], cv::FILLED);
    cv::putText(img, runs[i].label.substr(0, 24), {236 + 180 * static_cast<int>(i) % 600, 19 + 18 * (static_cast<int>(i) / 3)},
                cv::FONT_HERSHEY_SIMPLEX, 0.35, {0, 0, 0}, 1);
  }
  cv::line(img, {40, base}, {img.cols - 10, base}, {0, 0, 0});
  for (int t = 0; t <= 4; ++t) {
    const int y = base - t * (base - top) / 4;
    cv::line(img, {36, y}, {40, y}, {0, 0, 0});
    cv::putText(img, Num(0.25 * t, 2), {2, y + 4}, cv::FONT_HERSHEY_SIMPLEX, 0.35, {0, 0, 0}, 1);
  }
  int x = 50;
  for (const std::string& f : fams) {
    for (size_t i = 0; i < runs.size(); ++i) {
      const double v = Get(Child(Child(runs[i].summary, "per_family"), f), "score");
      if (std::isfinite(v)) {
        const int y = base - static_cast<int>(v * (base - top));
        cv::rectangle(img, cv::Rect(x + 24 * static_cast<int>(i), y, 20, base - y), colours[i % 6],
                      cv::FILLED);
      }
    }
    cv::Mat label(14, 140, CV_8UC3, cv::Scalar(255, 255, 255));
    cv::putText(label, f.substr(0, 22), {0, 11}, cv::FONT_HERSHEY_SIMPLEX, 0.35, {0, 0, 0}, 1);
    cv::rotate(label, label, cv::ROTATE_90_COUNTERCLOCKWISE);
    const int lx = x + group_w / 2 - 10;
    if (lx + label.cols <= img.cols && base + 5 + label.rows <= img.rows)
      label.copyTo(img(cv::Rect(lx, base + 5, label.cols, label.rows)));
    x += group_w;
  }
  return img;
}

}  // namespace

CompareResult CompareRuns(const CompareOptions& o, std::ostream& out) {
  if (o.run_dirs.size() < 2) throw std::invalid_argument("wrft compare: give at least two runs");
  if (o.out_dir.empty()) throw std::invalid_argument("wrft compare: --out is required");
  std::vector<Run> runs;
  for (const std::string& d : o.run_dirs) runs.push_back(LoadRun(d));
  // changed/ holds only this comparison's pictures: those of an earlier compare into the same
  // --out would otherwise stay beside them, for scenarios this compare.md does not show.
  fs::remove_all(fs::path(o.out_dir) / "changed");
  fs::create_directories(fs::path(o.out_dir) / "changed");
  std::ostringstream md;
  md << "# wrft compare\n\nRuns (the first is the reference):\n\n";
  for (size_t i = 0; i < runs.size(); ++i) {
    md << i + 1 << ". `" << runs[i].dir << "`: " << runs[i].label << ", suite "
       << runs[i].summary.value("suite", std::string("?")) << ", git "
       << runs[i].summary.value("git_revision", std::string("?")) << "\n";
  }
  md << "\n## Overall (mean over valid windows; difference to the first run)\n\n| run |";
  for (const char* s : kShort) md << " " << s << " |";
  md << " windows | failed |\n|---|";
  for (size_t i = 0; i < std::size(kShort) + 2; ++i) md << "---|";
  md << "\n";
  json cj;
  for (size_t i = 0; i < runs.size(); ++i) {
    md << "| " << runs[i].label << " |";
    for (const char* m : kMetrics) {
      const double v = Get(Child(runs[i].summary, "mean"), m),
                   ref = Get(Child(runs[0].summary, "mean"), m);
      md << " " << Num(v) << (i ? Diff(v, ref) : "") << " |";
      cj["runs"][i]["mean"][m] = v;
    }
    md << " " << Child(runs[i].summary, "mean").value("windows", 0) << " | "
       << Child(runs[i].summary, "failures").size() << " |\n";
    cj["runs"][i]["dir"] = runs[i].dir;
    cj["runs"][i]["label"] = runs[i].label;
  }
  md << "\n## Episode figures\n\n| run | at-fault collision windows per 100 | executed collision "
        "steps | off-road s per episode | reversing s per episode | route completion "
        "|\n|---|---|---|---|---|---|\n";
  for (size_t i = 0; i < runs.size(); ++i) {
    const auto f = EpisodeFigures(runs[i]);
    md << "| " << runs[i].label << " | " << Num(f.at("at_fault_per_100_windows"), 2) << " | "
       << Num(f.at("executed_collision_steps"), 0) << " | " << Num(f.at("off_road_s_per_episode"), 2)
       << " | " << Num(f.at("reversing_s_per_episode"), 2) << " | "
       << Num(f.at("route_completion"), 3) << " |\n";
    for (const auto& [k, v] : f) cj["runs"][i]["episodes"][k] = v;
  }
  GroupTable(md, runs, "per_family", "family");
  GroupTable(md, runs, "per_tag", "tag");
  md << "\n![PDMS per family](per_family.png)\n";
  cv::imwrite((fs::path(o.out_dir) / "per_family.png").string(), FamilyBars(runs));

  // Scenarios whose mean PDMS changed most between the first two runs.
  std::vector<std::pair<double, std::string>> changes;
  const json& a = Child(runs[0].summary, "per_scenario_mean_pdms");
  const json& b = Child(runs[1].summary, "per_scenario_mean_pdms");
  std::set<std::string> names;
  for (const auto& [k, v] : a.items()) names.insert(k);
  for (const auto& [k, v] : b.items()) names.insert(k);
  for (const std::string& n : names) {
    const double va = a.contains(n) ? a.at(n).get<double>() : NAN;
    const double vb = b.contains(n) ? b.at(n).get<double>() : NAN;
    const double d = std::isfinite(va) && std::isfinite(vb) ? vb - va : NAN;
    if (!std::isfinite(d) || std::abs(d) > 1e-9) changes.push_back({std::isfinite(d) ? d : 1e9, n});
  }
  std::sort(changes.begin(), changes.end(), [](const auto& x, const auto& y) {
    return std::abs(x.first) > std::abs(y.first) ||
           (std::abs(x.first) == std::abs(y.first) && x.second < y.second);
  });
  CompareResult result;
  md << "\n## Scenarios whose PDMS changed most (" << runs[1].label << " against "
     << runs[0].label << ")\n\n";
  if (changes.empty()) md << "No scenario's mean PDMS changed.\n";
  int shown = 0;
  for (const auto& [d, n] : changes) {
    result.changed_scenarios.push_back(n);
    cj["changed"].push_back({{"scenario", n}, {"difference", std::abs(d) < 1e8 ? d : NAN}});
    if (shown++ >= o.top_changed) continue;
    md << "### " << n << ": " << (a.contains(n) ? Num(a.at(n).get<double>()) : "failed") << " -> "
       << (b.contains(n) ? Num(b.at(n).get<double>()) : "failed") << "\n\n";
    for (int i = 0; i < 2; ++i) {
      auto it = runs[i].episodes.find(n);
      if (it == runs[i].episodes.end() || !Child(it->second, "bev_png_base64").is_string())
        continue;
      // The BEV is kept base64 in the episode file; decode it next to the table.
      const std::string b64 = it->second.at("bev_png_base64").get<std::string>();
      std::string bytes;
      int val = 0, bits = -8;
      for (char c : b64) {
        const char* table = "ABCDEFGHIJKLMNOPQRSTUVWXYZabcdefghijklmnopqrstuvwxyz0123456789+/";
        const char* p = std::strchr(table, c);
        if (!p || c == '\0') continue;
        val = (val << 6) + static_cast<int>(p - table);
        bits += 6;
        if (bits >= 0) {
          bytes.push_back(static_cast<char>((val >> bits) & 0xFF));
          bits -= 8;
        }
      }
      const std::string file = n + "_" + std::to_string(i + 1) + ".png";
      std::ofstream(fs::path(o.out_dir) / "changed" / file, std::ios::binary) << bytes;
      md << "![" << runs[i].label << "](changed/" << file << ") ";
    }
    md << "\n\n";
  }
  std::ofstream(fs::path(o.out_dir) / "compare.md") << md.str();
  std::ofstream(fs::path(o.out_dir) / "compare.json") << cj.dump(1) << "\n";
  out << "compared " << runs.size() << " runs: " << result.changed_scenarios.size()
      << " scenario(s) changed between the first two; " << (fs::path(o.out_dir) / "compare.md").string()
      << "\n";
  return result;
}

}  // namespace wrft::harness
