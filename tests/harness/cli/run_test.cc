// The suite runner: determinism, resume after an interruption, shards merged equal one run, a
// failing scenario recorded while the suite goes on, the WorldRFT policy in the loop.
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <sstream>

#include "harness/cli/merge_command.h"
#include "harness/cli/regress_command.h"
#include "harness/cli/run_command.h"
#include "harness/eval/compare.h"
#include "model/checkpoint.h"
#include "model/networks.h"
#include "render/rig.h"
#include "scenarios/scenario_loader.h"

namespace wrft::harness {
namespace {

using ::testing::HasSubstr;
namespace fs = std::filesystem;

std::string Slurp(const fs::path& p) {
  std::ifstream in(p);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

fs::path Fresh(const std::string& name) {
  // Per process: two test runs at once (two checkouts, two CI jobs) must not share folders.
  const fs::path d = fs::temp_directory_path() /
                     ("wrft_run_test_" + std::to_string(getpid()) + "_" + name);
  fs::remove_all(d);
  return d;
}

// A TorchScript policy whose forward is `source`, saved as dir/name.pt (dir is made); its path.
fs::path SaveTorchScript(const fs::path& dir, const std::string& name, const std::string& source) {
  torch::jit::Module m(name);
  m.define(source);
  fs::create_directories(dir);
  const fs::path path = dir / (name + ".pt");
  m.save(path.string());
  return path;
}

int RunSuiteIn(const std::string& suite, const std::string& policy, const fs::path& out,
               const std::string& shard = "", bool resume = false, int limit = 0) {
  RunOptions o;
  o.suite = suite;
  o.policy = policy;
  o.out_dir = out.string();
  o.shard = shard;
  o.resume = resume;
  o.limit = limit;
  std::ostringstream log;
  return RunSuiteCommand(o, log);
}

TEST(RunSuite, SameSeedSameScoresBitForBit) {
  const fs::path a = Fresh("det_a"), b = Fresh("det_b");
  ASSERT_EQ(RunSuiteIn("smoke", "constant-velocity", a), 0);
  ASSERT_EQ(RunSuiteIn("smoke", "constant-velocity", b), 0);
  EXPECT_EQ(Slurp(a / "scores.csv"), Slurp(b / "scores.csv"));
  EXPECT_GT(Slurp(a / "scores.csv").size(), 1000u);
  for (const char* f : {"episodes.csv", "summary.json", "report.md", "report.html"}) {
    EXPECT_TRUE(fs::exists(a / f)) << f;
  }
}

TEST(RunSuite, ShardsMergedEqualOneRun) {
  const fs::path all = Fresh("all"), s0 = Fresh("s0"), s1 = Fresh("s1"), merged = Fresh("merged");
  ASSERT_EQ(RunSuiteIn("smoke", "pdm-closed", all), 0);
  ASSERT_EQ(RunSuiteIn("smoke", "pdm-closed", s0, "0/2"), 0);
  ASSERT_EQ(RunSuiteIn("smoke", "pdm-closed", s1, "1/2"), 0);
  std::ostringstream log;
  ASSERT_EQ(MergeCommand({s0.string(), s1.string()}, merged.string(), log), 0);
  EXPECT_EQ(Slurp(all / "scores.csv"), Slurp(merged / "scores.csv"));
  const auto sa = nlohmann::json::parse(Slurp(all / "summary.json"));
  const auto sm = nlohmann::json::parse(Slurp(merged / "summary.json"));
  EXPECT_EQ(sa["mean"], sm["mean"]);
  EXPECT_EQ(sa["per_scenario_mean_pdms"], sm["per_scenario_mean_pdms"]);
}

TEST(RunSuite, InterruptedRunResumes) {
  const fs::path full = Fresh("full"), part = Fresh("part");
  ASSERT_EQ(RunSuiteIn("smoke", "constant-velocity", full), 0);
  ASSERT_EQ(RunSuiteIn("smoke", "constant-velocity", part, "", false, 2),
            0);  // "interrupted" after 2
  // Without --resume an existing run is not overwritten.
  EXPECT_THROW(RunSuiteIn("smoke", "constant-velocity", part), std::invalid_argument);
  // Resuming with another policy would mix two runs in one mean: refused, naming the field.
  try {
    RunSuiteIn("smoke", "pdm-closed", part, "", true);
    FAIL() << "resumed with another policy";
  } catch (const std::invalid_argument& e) {
    EXPECT_THAT(e.what(), HasSubstr("differs in policy ('constant-velocity' against 'pdm-closed')"));
  }
  ASSERT_EQ(RunSuiteIn("smoke", "constant-velocity", part, "", true), 0);
  EXPECT_EQ(Slurp(full / "scores.csv"), Slurp(part / "scores.csv"));
  // A shard whose worker died before writing anything (no run.json) does not stop the merge.
  {
    const fs::path dead = Fresh("dead_shard"), merged = Fresh("merged_with_dead");
    fs::create_directories(dead);
    std::ostringstream log;
    ASSERT_EQ(MergeCommand({part.string(), dead.string()}, merged.string(), log), 0);
    EXPECT_EQ(nlohmann::json::parse(Slurp(merged / "summary.json"))["scenarios_finished"], 5);
  }
  // Shards of two runs do not merge into one.
  const fs::path other = Fresh("other_shard");
  ASSERT_EQ(RunSuiteIn("smoke", "pdm-closed", other, "1/2", false, 2), 0);
  std::ostringstream log;
  try {
    MergeCommand({part.string(), other.string()}, Fresh("mixed_merge").string(), log);
    FAIL() << "merged shards of two policies";
  } catch (const std::invalid_argument& e) {
    EXPECT_THAT(e.what(), HasSubstr("is not a shard of the run of"));
    EXPECT_THAT(e.what(), HasSubstr("differs in policy"));
  }
}

TEST(RunSuite, FailingScenarioIsRecordedAndTheSuiteGoesOn) {
  const fs::path dir = Fresh("failing_suite");
  fs::create_directories(dir);
  const std::string fam = scenarios::ScenariosDir() + "/families/red_light.yaml";
  std::ofstream(dir / "bad.yaml")
      << "name: bad_edge\nnetwork: " << scenarios::ScenariosDir()
      << "/nets/tjunction/tjunction.net.xml\nego:\n  route: [w_in, nowhere]\n";
  std::ofstream(dir / "suite.yaml")
      << "name: failing\nscenarios: [bad.yaml]\nfamilies:\n  - {file: " << fam << ", count: 1}\n";
  const fs::path out = Fresh("failing_out");
  // All results written, and the exit code says a scenario failed (--allow-failures: 0).
  ASSERT_EQ(RunSuiteIn((dir / "suite.yaml").string(), "pdm-closed", out), kExitScenariosFailed);
  {
    RunOptions o;
    o.suite = (dir / "suite.yaml").string();
    o.policy = "pdm-closed";
    o.out_dir = Fresh("failing_out_allowed").string();
    o.allow_failures = true;
    std::ostringstream log;
    EXPECT_EQ(RunSuiteCommand(o, log), 0);
    EXPECT_THAT(log.str(), HasSubstr("(1 failed)"));
  }
  const auto summary = nlohmann::json::parse(Slurp(out / "summary.json"));
  // The family of the failed scenario is listed as failed, not left out.
  EXPECT_EQ(summary["per_family"][""]["status"], "failed");
  EXPECT_EQ(summary["per_family"]["red_light"]["failed_scenarios"], 0);
  ASSERT_EQ(summary["failures"].size(), 1u);
  EXPECT_EQ(summary["failures"][0]["scenario"], "bad_edge");
  EXPECT_THAT(summary["failures"][0]["error"].get<std::string>(),
              HasSubstr("ego.route[1]: unknown edge 'nowhere'"));
  EXPECT_EQ(summary["scenarios_finished"], 2);
  EXPECT_GT(summary["mean"]["windows"].get<int>(), 10);
}

// A suite whose included suites set other modes is labelled with all of them, not the first one.
TEST(RunSuite, MixedModesAreLabelledAsSuch) {
  const fs::path dir = Fresh("mixed_modes");
  fs::create_directories(dir);
  const std::string fam = scenarios::ScenariosDir() + "/families/red_light.yaml";
  std::ofstream(dir / "open.yaml") << "name: open\nmode: open-loop\nfamilies:\n  - {file: " << fam
                                   << ", count: 1}\n";
  std::ofstream(dir / "both.yaml") << "name: both\ninclude: [open.yaml]\nfamilies:\n  - {file: "
                                   << fam << ", count: 1, first_index: 1}\n";
  const fs::path out = Fresh("mixed_modes_out");
  ASSERT_EQ(RunSuiteIn((dir / "both.yaml").string(), "constant-velocity", out), 0);
  const auto summary = nlohmann::json::parse(Slurp(out / "summary.json"));
  EXPECT_EQ(summary["mode"], "mixed: closed-loop-nonreactive, open-loop");
  EXPECT_EQ(summary["epdms_human_filter"], false);
  EXPECT_THAT(Slurp(out / "report.md"), HasSubstr("Mode: **mixed: closed-loop-nonreactive, open-loop**"));
}

// --jobs 2: one progress line for the whole suite reaching the total, and the merged run equals
// one process's.
TEST(RunSuite, WorkersPrintOneMergedProgressLine) {
  const fs::path one = Fresh("jobs_one"), two = Fresh("jobs_two");
  ASSERT_EQ(RunSuiteIn("smoke", "constant-velocity", one), 0);
  RunOptions o;
  o.suite = "smoke";
  o.policy = "constant-velocity";
  o.out_dir = two.string();
  o.jobs = 2;
  o.self_exe = WRFT_EXE;
  std::ostringstream log;
  ASSERT_EQ(RunSuiteCommand(o, log), 0) << log.str();
  EXPECT_THAT(log.str(), HasSubstr("[5/5] mean PDMS so far"));
  EXPECT_THAT(log.str(), ::testing::Not(HasSubstr("[1/3]")));  // no per-worker counters
  EXPECT_EQ(Slurp(one / "scores.csv"), Slurp(two / "scores.csv"));
}

TEST(RunSuite, WorldRftPolicyRunsInTheLoopWithRenderedCameras) {
  // An untrained network (not a result: this checks the camera path end to end).
  const model::WorldRftConfig cfg = model::LoadConfig("tiny");
  const model::CameraLayout layout =
      model::StitchedLayout(render::LoadRig(cfg.rig, cfg.rig_scale).rig);
  model::WorldRft net(cfg, layout);
  const fs::path ckpt = Fresh("ckpt");
  fs::create_directories(ckpt);
  model::SaveCheckpoint((ckpt / "untrained.ckpt").string(), net);
  const fs::path out = Fresh("worldrft_out");
  ASSERT_EQ(
      RunSuiteIn("smoke", "worldrft:" + (ckpt / "untrained.ckpt").string(), out, "", false, 1), 0);
  const auto summary = nlohmann::json::parse(Slurp(out / "summary.json"));
  EXPECT_EQ(summary["failures"].size(), 0u);
  EXPECT_GT(summary["mean"]["windows"].get<int>(), 10);
  EXPECT_THAT(Slurp(out / "report.html"), HasSubstr("data:image/png;base64,"));
  EXPECT_THROW(RunSuiteIn("smoke", "worldrft:/nonexistent.ckpt", Fresh("bad_ckpt")),
               std::exception);
  // The run names the checkpoint's bytes: FNV-1a 64 of the file, in the summary and the report.
  const std::string path = (ckpt / "untrained.ckpt").string();
  const std::string bytes = Slurp(path);
  uint64_t h = 0xcbf29ce484222325ULL;
  for (const char c : bytes) h = (h ^ static_cast<unsigned char>(c)) * 0x100000001b3ULL;
  char hex[17];
  std::snprintf(hex, sizeof(hex), "%016llx", static_cast<unsigned long long>(h));
  EXPECT_EQ(summary["policy_files"]["untrained.ckpt"], hex);
  EXPECT_THAT(Slurp(out / "report.md"), HasSubstr(std::string("untrained.ckpt (FNV-1a 64 ") + hex));
  // A folder from before wrft recorded weights (no policy_files) resumes; so does the same file
  // by another path; other weights under the same name are refused, and nothing is lost.
  {
    auto run = nlohmann::json::parse(Slurp(out / "run.json"));
    ASSERT_TRUE(run.contains("policy_files"));
    run.erase("policy_files");
    std::ofstream(out / "run.json") << run.dump();
  }
  ASSERT_EQ(RunSuiteIn("smoke", "worldrft:" + (ckpt / "." / "untrained.ckpt").string(), out, "",
                       true, 2),
            0);
  EXPECT_EQ(nlohmann::json::parse(Slurp(out / "summary.json"))["scenarios_finished"], 2);
  {
    torch::NoGradGuard no_grad;
    for (torch::Tensor& p : net->parameters()) p.add_(0.01);
  }
  model::SaveCheckpoint(path, net);
  try {
    RunSuiteIn("smoke", "worldrft:" + path, out, "", true, 3);
    FAIL() << "resumed with another checkpoint";
  } catch (const std::invalid_argument& e) {
    EXPECT_THAT(e.what(), HasSubstr("run.json' was written by another run: it differs in "
                                    "policy_files"));
  }
  EXPECT_EQ(nlohmann::json::parse(Slurp(out / "summary.json"))["scenarios_finished"], 2);
}

}  // namespace
}  // namespace wrft::harness

#include <torch/script.h>

namespace wrft::harness {
namespace {

TEST(RunSuite, TorchScriptPolicyAndSumoExpert) {
  // A user's model as TorchScript (written here without Python): constant velocity.
  const fs::path model = SaveTorchScript(Fresh("ts"), "ConstantVelocity", R"(
def forward(self, images, status):
    t = torch.arange(1, 9).float() * 0.5
    x = t * status[0, 3]
    z = torch.zeros(8)
    return torch.stack([x, z, z], 1).unsqueeze(0)
)");
  const fs::path ts = Fresh("ts_out"), cv = Fresh("cv_out");
  ASSERT_EQ(RunSuiteIn("smoke", "torchscript:" + model.string(), ts, "", false, 2), 0);
  ASSERT_EQ(RunSuiteIn("smoke", "constant-velocity", cv, "", false, 2), 0);
  // Same plans as the built-in constant-velocity policy, so the same scores (up to float32).
  const auto a = nlohmann::json::parse(Slurp(ts / "summary.json"));
  const auto b = nlohmann::json::parse(Slurp(cv / "summary.json"));
  EXPECT_NEAR(a["mean"]["score"].get<double>(), b["mean"]["score"].get<double>(), 1e-3);
  const fs::path expert = Fresh("expert_out");
  ASSERT_EQ(RunSuiteIn("smoke", "sumo-expert", expert, "", false, 2), 0);
  const auto e = nlohmann::json::parse(Slurp(expert / "summary.json"));
  EXPECT_EQ(e["failures"].size(), 0u);
  EXPECT_GT(e["mean"]["score"].get<double>(), 0.5);
}

// episodes.csv times the ego driving backwards: a plan that backs up at 1 m/s is reversing, one
// that keeps the speed is not.
TEST(RunSuite, ABackingUpPlanIsTimedReversing) {
  const fs::path model = SaveTorchScript(Fresh("backup"), "BackUp", R"(
def forward(self, images, status):
    t = torch.arange(1, 9).float() * 0.5
    z = torch.zeros(8)
    return torch.stack([-t, z, z], 1).unsqueeze(0)
)");
  const fs::path back = Fresh("backup_out"), cv = Fresh("backup_cv_out");
  ASSERT_EQ(RunSuiteIn("smoke", "torchscript:" + model.string(), back, "", false, 1), 0);
  ASSERT_EQ(RunSuiteIn("smoke", "constant-velocity", cv, "", false, 1), 0);
  auto reversing_s = [](const fs::path& run) {
    std::istringstream lines(Slurp(run / "episodes.csv"));
    std::string header, row;
    std::getline(lines, header);
    std::getline(lines, row);
    EXPECT_EQ(header.substr(header.rfind(',') + 1), "reversing_s");
    return std::stod(row.substr(row.rfind(',') + 1));
  };
  // The ego starts forwards, brakes through zero and backs up for most of the episode.
  const double backing_s = reversing_s(back);
  EXPECT_GT(backing_s, 2.0);
  EXPECT_EQ(reversing_s(cv), 0.0);
  EXPECT_THAT(Slurp(back / "report.md"), HasSubstr("| reversing s |"));
  // wrft compare's episode figures carry it per episode (one episode here).
  CompareOptions compare;
  compare.run_dirs = {cv.string(), back.string()};
  compare.out_dir = Fresh("backup_compare").string();
  std::ostringstream log;
  CompareRuns(compare, log);
  const auto figures = nlohmann::json::parse(Slurp(fs::path(compare.out_dir) / "compare.json"));
  EXPECT_EQ(figures["runs"][0]["episodes"]["reversing_s_per_episode"].get<double>(), 0.0);
  // episodes.csv prints 6 significant digits.
  EXPECT_NEAR(figures["runs"][1]["episodes"]["reversing_s_per_episode"].get<double>(), backing_s,
              1e-4);
}

// A TorchScript model that breaks the contract stops the run after its first scenario, with
// exit code 5, the scenario recorded as failed with the returned shape, no C++ backtrace.
TEST(RunSuite, TorchScriptOfTheWrongShapeStopsTheRun) {
  const fs::path dir = Fresh("ts_bad");
  const fs::path wrong = SaveTorchScript(dir, "TwoColumns", R"(
def forward(self, images, status):
    return torch.zeros(1, 8, 2)
)");
  const fs::path one_arg = SaveTorchScript(dir, "OneArgument", R"(
def forward(self, images):
    return torch.zeros(1, 8, 3)
)");
  for (int jobs : {1, 2}) {
    const fs::path out = Fresh("ts_bad_out_" + std::to_string(jobs));
    RunOptions o;
    o.suite = "smoke";
    o.policy = "torchscript:" + wrong.string();
    o.out_dir = out.string();
    o.jobs = jobs;
    o.allow_failures = true;  // does not hide a broken policy
    o.self_exe = WRFT_EXE;
    std::ostringstream log;
    EXPECT_EQ(RunSuiteCommand(o, log), kExitPolicyBroken) << log.str();
    EXPECT_THAT(log.str(), HasSubstr("stopped: the policy breaks its contract"));
    const auto summary = nlohmann::json::parse(Slurp(out / "summary.json"));
    ASSERT_GE(summary["failures"].size(), 1u);
    // One scenario per process ran: the run stopped instead of failing all five.
    EXPECT_LE(summary["failures"].size(), static_cast<size_t>(jobs));
    const std::string error = summary["failures"][0]["error"].get<std::string>();
    EXPECT_THAT(error, HasSubstr("returned shape [1, 8, 2], expected [1, 8, 3]"));
  }
  const fs::path out = Fresh("ts_one_arg_out");
  EXPECT_EQ(RunSuiteIn("smoke", "torchscript:" + one_arg.string(), out),
            kExitPolicyBroken);
  const auto summary = nlohmann::json::parse(Slurp(out / "summary.json"));
  ASSERT_EQ(summary["failures"].size(), 1u);
  const std::string error = summary["failures"][0]["error"].get<std::string>();
  EXPECT_THAT(error, HasSubstr("forward failed"));
  EXPECT_THAT(error, HasSubstr("docs/torchscript-policy.md"));
  EXPECT_THAT(error, ::testing::Not(HasSubstr("Exception raised from")));  // c10's backtrace
  EXPECT_THAT(error, ::testing::Not(HasSubstr("frame #")));
}

}  // namespace
}  // namespace wrft::harness

#include <opencv2/videoio.hpp>

namespace wrft::harness {
namespace {

TEST(RunSuite, VideoHasOneFramePerWindow) {
  const fs::path out = Fresh("video_out");
  RunOptions o;
  o.suite = "smoke";
  o.policy = "pdm-closed";
  o.out_dir = out.string();
  o.limit = 1;
  o.video = true;
  std::ostringstream log;
  ASSERT_EQ(RunSuiteCommand(o, log), 0);
  cv::VideoCapture cap((out / "videos" / "lane_follow_dense_000.mp4").string());
  ASSERT_TRUE(cap.isOpened());
  int frames = 0;
  cv::Mat f;
  while (cap.read(f)) ++frames;
  const auto summary = nlohmann::json::parse(Slurp(out / "summary.json"));
  EXPECT_EQ(frames, summary["mean"]["windows"].get<int>());
  EXPECT_EQ(f.empty() ? 600 : f.cols, 600);
}

}  // namespace
}  // namespace wrft::harness

#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

namespace wrft::harness {
namespace {

TEST(RunSuite, PdmClosedBeatsConstantVelocityOnSmoke) {
  const fs::path pdm = Fresh("cmp_pdm"), cv = Fresh("cmp_cv");
  ASSERT_EQ(RunSuiteIn("smoke", "pdm-closed", pdm), 0);
  ASSERT_EQ(RunSuiteIn("smoke", "constant-velocity", cv), 0);
  const double a =
      nlohmann::json::parse(Slurp(pdm / "summary.json"))["mean"]["score"].get<double>();
  const double b = nlohmann::json::parse(Slurp(cv / "summary.json"))["mean"]["score"].get<double>();
  EXPECT_GT(a, b + 0.1) << "pdm-closed " << a << " constant-velocity " << b;
}

TEST(RunSuite, JobsTwoEqualsJobsOne) {
  const fs::path one = Fresh("jobs1"), two = Fresh("jobs2");
  ASSERT_EQ(RunSuiteIn("smoke", "pdm-closed", one), 0);
  RunOptions o;
  o.suite = "smoke";
  o.policy = "pdm-closed";
  o.out_dir = two.string();
  o.jobs = 2;
  o.self_exe = WRFT_EXE;
  std::ostringstream log;
  ASSERT_EQ(RunSuiteCommand(o, log), 0) << log.str();
  EXPECT_EQ(Slurp(one / "scores.csv"), Slurp(two / "scores.csv"));
}

TEST(RunSuite, ConstantVelocityLeavesTheCurvyRoad) {
  const fs::path dir = Fresh("curvy_suite");
  fs::create_directories(dir);
  std::ofstream(dir / "suite.yaml")
      << "name: curvy\nfamilies:\n  - {file: " << scenarios::ScenariosDir()
      << "/families/rural_curves.yaml, count: 1}\n";
  const fs::path out = Fresh("curvy_out");
  ASSERT_EQ(RunSuiteIn((dir / "suite.yaml").string(), "constant-velocity", out), 0);
  const std::string scores = Slurp(out / "scores.csv");
  int off_road = 0, windows = 0;
  std::istringstream lines(scores);
  std::string line;
  std::getline(lines, line);  // header
  while (std::getline(lines, line)) {
    ++windows;
    std::vector<std::string> cols;
    std::stringstream cs(line);
    for (std::string c; std::getline(cs, c, ',');) cols.push_back(c);
    if (std::stod(cols[3]) == 0.0) {  // drivable_area_compliance
      ++off_road;
      EXPECT_EQ(std::stod(cols[7]), 0.0);  // PDMS is 0 there
    }
  }
  EXPECT_GT(off_road, 0) << "of " << windows << " windows";
}

TEST(RunSuite, KilledRunResumesToTheSameResult) {
  const fs::path killed = Fresh("killed"), whole = Fresh("whole");
  const pid_t pid = fork();
  if (pid == 0) {
    const std::string out = killed.string();
    execl(WRFT_EXE, WRFT_EXE, "run", "--suite", "navmini", "--policy", "pdm-closed", "--limit",
          "24", "--out", out.c_str(), static_cast<char*>(nullptr));
    _exit(127);
  }
  // Kill it once a few scenarios are written.
  for (int i = 0; i < 600; ++i) {
    usleep(50000);
    if (fs::exists(killed / "episodes") &&
        std::distance(fs::directory_iterator(killed / "episodes"), fs::directory_iterator{}) >= 5) {
      break;
    }
  }
  kill(pid, SIGKILL);
  int status = 0;
  waitpid(pid, &status, 0);
  ASSERT_TRUE(WIFSIGNALED(status)) << "the run finished before it could be killed";
  const size_t partial =
      std::distance(fs::directory_iterator(killed / "episodes"), fs::directory_iterator{});
  EXPECT_LT(partial, 24u);
  ASSERT_EQ(RunSuiteIn("navmini", "pdm-closed", killed, "", true, 24), 0);
  ASSERT_EQ(RunSuiteIn("navmini", "pdm-closed", whole, "", false, 24), 0);
  EXPECT_EQ(Slurp(killed / "scores.csv"), Slurp(whole / "scores.csv"));
}

TEST(Regress, PassesOnItsBaselineFailsOnAWorseRun) {
  const fs::path good = Fresh("reg_good"), bad = Fresh("reg_bad");
  ASSERT_EQ(RunSuiteIn("smoke", "pdm-closed", good), 0);
  ASSERT_EQ(RunSuiteIn("smoke", "perturbed:2.5:pdm-closed", bad), 0);
  RegressOptions o;
  o.baseline = std::string(WRFT_SOURCE_DIR) + "/results/baselines/smoke-pdm-closed.json";
  std::ostringstream log;
  o.run_dir = good.string();
  EXPECT_EQ(RegressCommand(o, log), 0) << log.str();
  o.run_dir = bad.string();
  std::ostringstream log2;
  EXPECT_EQ(RegressCommand(o, log2), 1) << log2.str();
  EXPECT_THAT(log2.str(), HasSubstr("REGRESSED"));
}

}  // namespace
}  // namespace wrft::harness

namespace wrft::harness {
namespace {

TEST(RunSuite, OpenLoopScoresEachWindowFromTheLog) {
  const fs::path pdm = Fresh("ol_pdm"), cv = Fresh("ol_cv");
  RunOptions o;
  o.suite = "smoke";
  o.mode = "open-loop";
  o.limit = 3;
  std::ostringstream log;
  o.policy = "pdm-closed";
  o.out_dir = pdm.string();
  ASSERT_EQ(RunSuiteCommand(o, log), 0);
  o.policy = "constant-velocity";
  o.out_dir = cv.string();
  ASSERT_EQ(RunSuiteCommand(o, log), 0);
  const auto a = nlohmann::json::parse(Slurp(pdm / "summary.json"));
  const auto b = nlohmann::json::parse(Slurp(cv / "summary.json"));
  EXPECT_EQ(a["mode"], "open-loop");
  // Same log, so the same windows for both policies; the better planner scores higher.
  EXPECT_EQ(a["mean"]["windows"], b["mean"]["windows"]);
  EXPECT_GT(a["mean"]["score"].get<double>(), b["mean"]["score"].get<double>());
}

}  // namespace
}  // namespace wrft::harness
