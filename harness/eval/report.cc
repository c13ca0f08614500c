// Markdown and HTML reports; BEV plots with OpenCV.
#include "harness/eval/report.h"

#include <cmath>
#include <filesystem>
#include <fstream>
#include <iomanip>
#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>
#include <sstream>

#include "core/atomic_file.h"

namespace wrft::harness {

namespace fs = std::filesystem;
using nlohmann::json;

cv::Mat BevImage(const Map& map, const BevInputs& in) {
  // Ego-centred at a fixed scale: 60 m x 60 m, forward up, 48 m ahead of the rear axle and 12 m
  // behind it, so a lane, a car and the plan are readable at a glance.
  constexpr int kSize = 600;
  constexpr double kPxPerM = 10.0;
  cv::Mat img(kSize, kSize, CV_8UC3, cv::Scalar(235, 240, 235));
  const Pose2 X_WE = in.X_W_ego;
  auto px = [&](const Point2& p_W) {
    const Point2 p = WorldToEgo(X_WE, p_W);
    return cv::Point(static_cast<int>(std::lround(kSize / 2 - p.y * kPxPerM)),
                     static_cast<int>(std::lround(kSize * 0.8 - p.x * kPxPerM)));
  };
  auto px_ego = [&](const Point2& p_E) { return px(EgoToWorld(X_WE, p_E)); };
  for (const Lane& lane : map.lanes) {
    std::vector<cv::Point> poly;
    for (const Point2& p : lane.polygon.ring) poly.push_back(px(p));
    cv::fillPoly(img, std::vector<std::vector<cv::Point>>{poly}, cv::Scalar(200, 200, 200));
    cv::polylines(img, poly, true, cv::Scalar(160, 160, 160), 1, cv::LINE_AA);
  }
  for (const AgentBox& a : in.agents) {
    std::vector<cv::Point> poly;
    for (const Point2& c : a.CornersWorld()) poly.push_back(px(c));
    cv::fillPoly(
        img, std::vector<std::vector<cv::Point>>{poly},
        a.cls == AgentClass::kPedestrian ? cv::Scalar(60, 20, 220) : cv::Scalar(170, 90, 30));
  }
  if (in.executed_world) {
    const auto& path = *in.executed_world;
    for (size_t i = 1; i < path.size(); ++i) {
      cv::line(img, px({path[i - 1].x, path[i - 1].y}), px({path[i].x, path[i].y}),
               cv::Scalar(30, 30, 30), 2, cv::LINE_AA);
    }
  }
  if (in.plan_ego) {
    cv::Point prev = px_ego({0, 0});
    for (const TrajectoryPoint& p : in.plan_ego->points()) {
      if (!std::isfinite(p.x_m) || !std::isfinite(p.y_m)) break;
      const cv::Point q = px_ego({p.x_m, p.y_m});
      cv::line(img, prev, q, cv::Scalar(40, 40, 230), 2, cv::LINE_AA);
      cv::circle(img, q, 3, cv::Scalar(40, 40, 230), -1, cv::LINE_AA);
      prev = q;
    }
  }
  const std::vector<Point2> ego_box = {
      {4.049, 1.1485}, {-1.127, 1.1485}, {-1.127, -1.1485}, {4.049, -1.1485}};
  std::vector<cv::Point> ego_poly;
  for (const Point2& c : ego_box) ego_poly.push_back(px_ego(c));
  cv::fillPoly(img, std::vector<std::vector<cv::Point>>{ego_poly}, cv::Scalar(60, 170, 60));
  if (in.policy_plan) {
    for (const Point2& p : in.policy_plan->path_ego)
      cv::circle(img, px_ego(p), 2, cv::Scalar(180, 40, 160), -1);
    if (in.policy_plan->target_mu_m && in.policy_plan->target_b_m) {
      const Point2 mu = *in.policy_plan->target_mu_m, b = *in.policy_plan->target_b_m;
      cv::ellipse(img, px_ego(mu),
                  cv::Size(std::max(1, int(b.y * kPxPerM)), std::max(1, int(b.x * kPxPerM))), 0, 0,
                  360, cv::Scalar(0, 140, 255), 2, cv::LINE_AA);
    }
  }
  cv::putText(img, in.label, {8, 20}, cv::FONT_HERSHEY_SIMPLEX, 0.5, cv::Scalar(0, 0, 0), 1,
              cv::LINE_AA);
  cv::putText(img, "red: plan  black: executed  green: ego  blue: agents", {8, kSize - 10},
              cv::FONT_HERSHEY_SIMPLEX, 0.45, cv::Scalar(60, 60, 60), 1, cv::LINE_AA);
  // A 10 m scale bar and an arrow to world north (+y), bottom and top right.
  cv::line(img, {kSize - 130, kSize - 50}, {kSize - 130 + static_cast<int>(10 * kPxPerM), kSize - 50},
           cv::Scalar(0, 0, 0), 2);
  for (int x : {kSize - 130, kSize - 130 + static_cast<int>(10 * kPxPerM)})
    cv::line(img, {x, kSize - 55}, {x, kSize - 45}, cv::Scalar(0, 0, 0), 2);
  cv::putText(img, "10 m", {kSize - 100, kSize - 58}, cv::FONT_HERSHEY_SIMPLEX, 0.45,
              cv::Scalar(0, 0, 0), 1, cv::LINE_AA);
  {
    const Point2 north_E = WorldToEgo(Pose2{0.0, 0.0, X_WE.yaw_rad}, Point2{0.0, 1.0});
    const cv::Point c(kSize - 40, 60);
    const cv::Point tip(c.x - static_cast<int>(std::lround(25 * north_E.y)),
                        c.y - static_cast<int>(std::lround(25 * north_E.x)));
    cv::arrowedLine(img, c, tip, cv::Scalar(0, 0, 0), 2, cv::LINE_AA, 0, 0.3);
    cv::putText(img, "N", {tip.x - 5 + static_cast<int>(10 * (tip.x - c.x) / 25),
                           tip.y + 5 + static_cast<int>(10 * (tip.y - c.y) / 25)},
                cv::FONT_HERSHEY_SIMPLEX, 0.5, cv::Scalar(0, 0, 0), 1, cv::LINE_AA);
  }
  return img;
}

std::vector<uint8_t> BevPng(const Map& map, const EpisodeResult& e) {
  BevInputs in;
  if (!e.windows.empty() && e.worst_window >= 0) {
    const WindowResult& w = e.windows[e.worst_window];
    in.X_W_ego = w.X_W_ego;
    in.agents = e.worst_agents;
    in.plan_ego = &w.plan_ego;
    in.policy_plan = &e.worst_plan;
    in.executed_world = &e.executed_world;
    std::ostringstream label;
    label << e.scenario << "  window " << w.window << " (t " << std::fixed << std::setprecision(1)
          << w.time_s << " s)  PDMS " << std::setprecision(3) << w.score.pdms;
    in.label = label.str();
  }
  std::vector<uint8_t> png;
  cv::imencode(".png", BevImage(map, in), png);
  return png;
}

namespace {

std::string Fmt(const json& v, int digits = 3) {
  if (!v.is_number()) return "-";
  std::ostringstream os;
  os << std::fixed << std::setprecision(digits) << v.get<double>();
  return os.str();
}

// " Weights: worldrft_tiny_rft.ckpt (FNV-1a 64 0123456789abcdef)." or "" without weight files
// (policy_files is keyed by file name already).
std::string WeightsLine(const json& summary) {
  if (!summary.contains("policy_files") || !summary["policy_files"].is_object() ||
      summary["policy_files"].empty())
    return "";
  std::string line = " Weights:";
  bool first = true;
  for (const auto& [file, sum] : summary["policy_files"].items()) {
    line += std::string(first ? " " : ", ") + file + " (FNV-1a 64 " + (sum.is_string() ? sum.get<std::string>() : std::string("?")) + ")";
    first = false;
  }
  return line + ".";
}

std::string Escape(const std::string& s) {
  std::string out;
  for (char c : s) {
    if (c == '<')
      out += "&lt;";
    else if (c == '>')
      out += "&gt;";
    else if (c == '&')
      out += "&amp;";
    else
      out += c;
  }
  return out;
}

struct Column {
  const char* key;    // in summary.json's means
  const char* label;  // in the tables
};
// The headline metric's table: NAVSIM v1.1's PDMS or v2.2's EPDMS with their sub-scores.
const std::vector<Column> kPdmsColumns = {{"score", "PDMS"},
                                          {"no_at_fault_collisions", "NC"},
                                          {"drivable_area_compliance", "DAC"},
                                          {"ego_progress", "EP"},
                                          {"time_to_collision_within_bound", "TTC"},
                                          {"comfort", "C"},
                                          {"driving_direction_compliance", "DDC"}};
const std::vector<Column> kEpdmsColumns = {{"epdms", "EPDMS"},
                                           {"v2_no_at_fault_collisions", "NC"},
                                           {"v2_drivable_area_compliance", "DAC"},
                                           {"v2_driving_direction_compliance", "DDC"},
                                           {"traffic_light_compliance", "TLC"},
                                           {"v2_ego_progress", "EP"},
                                           {"v2_time_to_collision_within_bound", "TTC"},
                                           {"lane_keeping", "LK"},
                                           {"history_comfort", "HC"},
                                           {"two_frame_extended_comfort", "EC"}};

}  // namespace

void WriteReports(const std::string& out_dir, const json& summary,
                  const std::vector<json>& episodes) {
  const bool epdms = summary.value("metric", "pdms") == "epdms";
  const std::vector<Column>& columns = epdms ? kEpdmsColumns : kPdmsColumns;
  const char* headline = epdms ? "EPDMS" : "PDMS";
  const char* headline_key = epdms ? "epdms" : "score";
  const char* episode_key = epdms ? "mean_epdms" : "mean_pdms";
  const std::string other =
      epdms ? "PDMS (v1.1) " + Fmt(summary["mean"].value("score", json()))
            : "EPDMS (v2.2) " + Fmt(summary["mean"].value("epdms", json()));
  std::string cls_line;
  if (summary.contains("closed_loop_score")) {
    const json& c = summary["closed_loop_score"];
    cls_line = c.value("name", "CLS") + " (nuPlan's closed-loop score, mean over " +
               std::to_string(c.value("episodes", 0)) + " episodes) " + Fmt(c.value("score", json())) +
               ". ";
  }
  if (summary.contains("collisions")) {
    const json& c = summary["collisions"];
    cls_line += "Collisions: " + std::to_string(c.value("events", 0)) + " events (" +
                std::to_string(c.value("at_fault_events", 0)) + " at fault), " +
                Fmt(c.value("overlap_s", json()), 1) + " s of overlap. ";
  }
  const std::string filter_note =
      summary.value("epdms_human_filter", false)
          ? "EPDMS applies NAVSIM's human filter (the logged drive scored alone on each window)."
          : "EPDMS is reported without NAVSIM's human filter: in closed loop no logged human "
            "drives the same window.";
  std::ostringstream md;
  md << "# wrft run: " << summary.value("suite", "") << " with " << summary.value("policy", "")
     << "\n\n"
     << "Mode: **" << summary.value("mode", "") << "**. Git revision "
     << summary.value("git_revision", "")
     << ". Scenarios finished: " << summary["scenarios_finished"] << " of "
     << summary["scenarios_planned"] << ", failed: " << summary["failures"].size() << ".";
  md << WeightsLine(summary) << "\n\n";
  md << "Headline: **" << headline << "**; " << other << ". " << cls_line << filter_note << "\n\n";
  md << "| |";
  for (const Column& c : columns) md << " " << c.label << " |";
  md << " windows |\n|---|";
  for (size_t i = 0; i < columns.size(); ++i) md << "---|";
  md << "---|\n| all |";
  for (const Column& c : columns) md << " " << Fmt(summary["mean"].value(c.key, json())) << " |";
  md << " " << summary["mean"]["windows"] << " |\n";
  for (const auto& [tag, m] : summary["per_tag"].items()) {
    md << "| tag " << tag << " |";
    for (const Column& c : columns) md << " " << Fmt(m.value(c.key, json())) << " |";
    md << " " << m["windows"] << " |\n";
  }
  md << "\nMeans are unweighted over windows, as NAVSIM averages over scenes; the sub-score means "
        "do not recombine into the mean "
     << headline << ".\n\n## Scenarios\n\n| scenario | mean " << headline
     << " | at-fault "
        "windows | "
        "executed collisions | off-road s | reversing s | route completion | comfort violations | "
        "min TTC s |\n"
        "|---|---|---|---|---|---|---|---|---|\n";
  for (const json& e : episodes) {
    if (!e["ok"].get<bool>()) {
      md << "| " << e["scenario"].get<std::string>()
         << " | FAILED: " << e["error"].get<std::string>() << " | | | | | | | |\n";
      continue;
    }
    md << "| " << e["scenario"].get<std::string>() << " | " << Fmt(e.value(episode_key, json()))
       << " | "
       << e["at_fault_collisions"] << " | " << e["executed_collisions"] << " | "
       << Fmt(e["off_road_s"], 1) << " | " << Fmt(e.value("reversing_s", json()), 1) << " | "
       << Fmt(e["route_completion"], 2) << " | "
       << e["comfort_violations"] << " | " << Fmt(e["min_ttc_s"], 1) << " |\n";
  }
  WriteFileAtomically((fs::path(out_dir) / "report.md").string(), md.str());

  std::ostringstream h;
  h << "<!DOCTYPE html><html><head><meta charset=\"utf-8\"><title>wrft report</title><style>"
       "body{font-family:sans-serif;margin:24px;color:#222}table{border-collapse:collapse;margin:"
       "8px 0}"
       "td,th{border:1px solid #ccc;padding:3px 8px;text-align:right}th{background:#f0f0f0}"
       "td:first-child{text-align:left}.bar{background:#4a7;height:12px;display:inline-block}"
       ".scen{display:inline-block;vertical-align:top;margin:8px;border:1px solid #ddd;padding:6px}"
       "img{max-width:600px}</style>"
       // Self-check for headless browsers: the title says whether every picture decoded.
       "<script>window.addEventListener('load',()=>{const i=[...document.images];"
       "const bad=i.filter(x=>!x.complete||x.naturalWidth===0).length;"
       "document.title=(bad?'images-missing ':'images-ok ')+i.length+(bad?' '+bad:'');});</script>"
       "</head><body>";
  h << "<h1>wrft: " << Escape(summary.value("suite", "")) << " with "
    << Escape(summary.value("policy", "")) << "</h1><p>Mode <b>"
    << Escape(summary.value("mode", "")) << "</b>, git "
    << Escape(summary.value("git_revision", "")) << ", " << summary["scenarios_finished"] << " of "
    << summary["scenarios_planned"] << " scenarios, " << summary["failures"].size()
    << " failed." << Escape(WeightsLine(summary)) << "</p><p>Headline <b>" << headline << "</b>; " << Escape(other) << ". "
    << Escape(cls_line)
    << Escape(filter_note) << "</p><table><tr><th></th>";
  for (const Column& c : columns) h << "<th>" << c.label << "</th>";
  h << "<th>windows</th></tr><tr><td>all</td>";
  for (const Column& c : columns)
    h << "<td>" << Fmt(summary["mean"].value(c.key, json())) << "</td>";
  h << "<td>" << summary["mean"]["windows"] << "</td></tr></table><h2>" << headline
    << " per tag</h2><table>";
  for (const auto& [tag, m] : summary["per_tag"].items()) {
    const double v = m.value(headline_key, 0.0);
    h << "<tr><td>" << Escape(tag)
      << "</td><td style=\"text-align:left;width:320px\"><span class=\"bar\" style=\"width:"
      << static_cast<int>(300 * v) << "px\"></span> " << Fmt(m.value(headline_key, json()))
      << "</td></tr>";
  }
  h << "</table><h2>Scenarios (each at its lowest-PDMS window)</h2>";
  for (const json& e : episodes) {
    h << "<div class=\"scen\"><b>" << Escape(e["scenario"].get<std::string>()) << "</b>";
    if (!e["ok"].get<bool>()) {
      h << "<p style=\"color:#b00\">failed: " << Escape(e["error"].get<std::string>())
        << "</p></div>";
      continue;
    }
    h << " mean " << headline << " " << Fmt(e.value(episode_key, json())) << ", route " << Fmt(e["route_completion"], 2)
      << ", collisions " << e["executed_collisions"] << "<br>";
    const std::string bev = e.value("bev_png_base64", "");
    if (!bev.empty()) h << "<img src=\"data:image/png;base64," << bev << "\"><br>";
    const std::string mosaic = e.value("mosaic_png_base64", "");
    if (!mosaic.empty()) h << "<img src=\"data:image/png;base64," << mosaic << "\">";
    h << "</div>";
  }
  h << "</body></html>\n";
  WriteFileAtomically((fs::path(out_dir) / "report.html").string(), h.str());
}

}  // namespace wrft::harness
