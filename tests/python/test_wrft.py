"""wrft's Python API against the wrft executable (CTest runs this with Debian's python3).

Environment: WRFT_EXECUTABLE (the wrft binary), PYTHONPATH holding the built module,
WRFT_SOURCE_DIR (the repository).
"""
import csv
import json
import os
import subprocess
import sys
import tempfile
import unittest

import numpy as np

import wrft

SOURCE = os.environ["WRFT_SOURCE_DIR"]
WRFT = os.environ["WRFT_EXECUTABLE"]
sys.path.insert(0, os.path.join(SOURCE, "tests", "python"))
import policies  # noqa: E402

FIXTURES = os.path.join(SOURCE, "tests", "fixtures", "scoring")
POLICIES = os.path.join(SOURCE, "tests", "python", "policies.py")
ENV = dict(os.environ, WRFT_TORCH_THREADS="1")


def wrft_cli(*args, check=True):
    return subprocess.run([WRFT, *args], cwd=SOURCE, env=ENV, capture_output=True, text=True,
                          check=check)


def read_scores(folder):
    with open(os.path.join(folder, "scores.csv")) as f:
        rows = list(csv.DictReader(f))
    return sorted(rows, key=lambda r: (r["scenario"], int(r["window"])))


def load_plans(path):
    plans = []
    with open(path) as f:
        for line in f:
            poses = json.loads(line)["poses"]
            plans.append([[np.nan if v is None else v for v in p] for p in poses])
    return plans


class ScoreTest(unittest.TestCase):
    def test_score_equals_the_cli_on_the_fixtures(self):
        scene = os.path.join(FIXTURES, "two_lane_parked_car.scene.json")
        plans_file = os.path.join(FIXTURES, "batch.plans.jsonl")
        cli = json.loads(wrft_cli("score", "--scene", scene, "--trajectories", plans_file,
                                  "--json").stdout)
        plans = load_plans(plans_file)
        lengths = {len(p) for p in plans}
        for length in lengths:
            idx = [i for i, p in enumerate(plans) if len(p) == length]
            got = wrft.score(scene, np.array([plans[i] for i in idx]))
            for j, i in enumerate(idx):
                want = cli["proposals"][i]
                self.assertEqual(bool(got["valid"][j]), want["valid"])
                for key in ("no_at_fault_collisions", "drivable_area_compliance",
                            "driving_direction_compliance", "time_to_collision_within_bound",
                            "comfort", "ego_progress", "score"):
                    self.assertAlmostEqual(got[key][j], want[key], places=12, msg=(i, key))
                for k, state in enumerate(want["states"]):
                    for f, name in enumerate(got["state_fields"]):
                        self.assertAlmostEqual(got["states"][j, k, f], state[name], places=9)
            self.assertAlmostEqual(got["pdm_closed"]["score"], cli["pdm_closed"]["score"], 12)
        self.assertGreater(len(plans), 2)

    def test_score_takes_the_scene_as_a_dict(self):
        scene = os.path.join(FIXTURES, "two_lane_parked_car.scene.json")
        with open(scene) as f:
            scene_dict = json.load(f)
        plan = np.array([[[5.0 * (i + 1), 0.0, 0.0] for i in range(8)]])
        a = wrft.score(scene, plan, epdms=True)
        b = wrft.score(scene_dict, plan, epdms=True)
        self.assertEqual(a["score"][0], b["score"][0])
        self.assertIn("epdms", a)

    def test_a_wrong_plan_shape_names_the_expected_one(self):
        scene = os.path.join(FIXTURES, "two_lane_parked_car.scene.json")
        with self.assertRaisesRegex(ValueError, r"\[P, T, 3\]|\[T, 3\]"):
            wrft.score(scene, np.zeros((2, 8, 2)))


class EnvTest(unittest.TestCase):
    def test_an_env_episode_scores_as_wrft_run(self):
        with tempfile.TemporaryDirectory() as out:
            wrft_cli("run", "--suite", "smoke", "--limit", "2", "--policy", "constant-velocity",
                     "--out", out)
            want = read_scores(out)
        env = wrft.Env("smoke", images=False)
        policy = policies.ConstantVelocity()
        got = []
        for index in range(2):
            obs, info = env.reset(index)
            window = 0
            while True:
                obs, reward, terminated, truncated, info = env.step(policy.plan(obs))
                got.append((info["scenario"], window, reward, info["scores"]["ego_progress"]))
                window += 1
                if terminated or truncated:
                    self.assertTrue(truncated and not terminated)
                    self.assertTrue(info["episode"]["ok"])
                    # Constant velocity never backs up (the CLI's episodes.csv says the same).
                    self.assertEqual(info["episode"]["reversing_s"], 0.0)
                    break
        self.assertEqual(len(got), len(want))
        for (scenario, window, reward, ep), row in zip(got, want):
            self.assertEqual(scenario, row["scenario"])
            self.assertEqual(window, int(row["window"]))
            self.assertAlmostEqual(reward, float(row["score"]), places=5)
            self.assertAlmostEqual(ep, float(row["ego_progress"]), places=5)

    def test_the_env_renders_the_rig_views(self):
        # NAVSIM's rig: three views of different widths (a list), stitched into one 64 x 256.
        env = wrft.Env("smoke", scenario="cut_in_000")
        obs, _ = env.reset()
        self.assertEqual([v.shape[0] for v in obs["images"]], [64, 64, 64])
        self.assertEqual(sum(v.shape[1] for v in obs["images"]), 256)
        self.assertEqual(obs["stitched"].shape, (64, 256, 3))
        self.assertEqual(obs["stitched"].dtype, np.uint8)
        self.assertGreater(float(obs["stitched"].std()), 1.0)  # not a blank frame
        obs2, reward, *_ = env.step(policies.ConstantVelocity().plan(obs))
        self.assertGreaterEqual(reward, 0.0)
        env.close()
        # nuScenes' six same-sized views stack into [V, H, W, 3], depth into [V, H, W].
        env = wrft.Env("smoke", scenario="cut_in_000", rig="nuscenes", scale=0.05)
        obs, _ = env.reset()
        self.assertEqual(obs["images"].ndim, 4)
        self.assertEqual(obs["images"].shape[0], 6)
        self.assertEqual(obs["depth"].shape, obs["images"].shape[:3])
        self.assertEqual(obs["semantics"].dtype, np.uint8)
        env.close()

    def test_a_wrong_plan_shape_raises_and_names_it(self):
        env = wrft.Env("smoke", images=False)
        obs, _ = env.reset(0)
        with self.assertRaisesRegex(ValueError, r"\[T, 3\].*\(8, 2\)"):
            env.step(np.zeros((8, 2)))
        env.reset(1)  # the abandoned episode does not block the next one


class ForkTest(unittest.TestCase):
    """Env.fork: what-ifs at a window score exactly what step() records, and change nothing."""

    def episode(self, mode, fork):
        env = wrft.Env("smoke", scenario="cut_in_000", mode=mode, images=False)
        obs, _ = env.reset()
        policy = policies.ConstantVelocity()
        rewards, what_ifs = [], []
        while True:
            plan = policy.plan(obs)
            if fork:
                slow = plan.copy()
                slow[:, :2] *= 0.5
                what_ifs.append(env.fork(np.stack([plan, slow])))
            obs, reward, terminated, truncated, info = env.step(plan)
            rewards.append(reward)
            if terminated or truncated:
                break
        with self.assertRaisesRegex(RuntimeError, "no episode is running"):
            env.fork(plan)
        env.close()
        return rewards, what_ifs

    def check(self, mode):
        rewards, what_ifs = self.episode(mode, fork=True)
        plain, _ = self.episode(mode, fork=False)
        self.assertEqual(rewards, plain)  # forking changed nothing, bit for bit
        self.assertEqual([w[0]["reward"] for w in what_ifs], rewards)
        first = what_ifs[0]
        self.assertEqual(len(first), 2)
        self.assertEqual(first[0]["states"].shape, (41, 11))
        self.assertEqual(first[0]["executed"].shape, (41, 11))
        futures = first[0]["futures"]
        self.assertEqual(futures["poses"].shape[0], len(futures["ids"]))
        self.assertEqual(futures["poses"].shape[2], 3)
        self.assertGreater(len(futures["ids"]), 0)
        # The slower plan progresses less.
        def travelled_m(what_if):
            xy = what_if["executed"][:, :2]
            return float(np.hypot(*(xy[-1] - xy[0])))
        self.assertLess(travelled_m(first[1]), travelled_m(first[0]))
        return what_ifs

    def test_non_reactive_forks_share_the_logged_future(self):
        what_ifs = self.check("closed-loop-nonreactive")
        for w in what_ifs:
            np.testing.assert_array_equal(w[0]["futures"]["poses"], w[1]["futures"]["poses"])

    def test_reactive_forks_score_what_the_window_records(self):
        what_ifs = self.check("closed-loop-reactive")
        differ = sum(not np.array_equal(w[0]["futures"]["poses"], w[1]["futures"]["poses"],
                                        equal_nan=True) for w in what_ifs)
        self.assertGreater(differ, 0)  # traffic reacts to the slower ego in its fork

    def test_a_wrong_fork_plan_is_named(self):
        env = wrft.Env("smoke", images=False)
        env.reset(0)
        with self.assertRaisesRegex(ValueError, r"plans\[1\]"):
            env.fork(np.stack([np.zeros((8, 3)), np.full((8, 3), np.nan)]))
        env.close()


class RunTest(unittest.TestCase):
    def test_a_python_object_runs_as_the_cpp_policy(self):
        with tempfile.TemporaryDirectory() as a, tempfile.TemporaryDirectory() as b:
            wrft_cli("run", "--suite", "smoke", "--limit", "2", "--policy", "constant-velocity",
                     "--out", a)
            result = wrft.run("smoke", policies.ConstantVelocity(), b, limit=2)
            self.assertEqual(result["exit_code"], 0)
            strip = lambda rows: [{k: v for k, v in r.items() if k != "token"} for r in rows]
            self.assertEqual(strip(read_scores(a)), strip(read_scores(b)))

    def test_a_python_policy_file_gives_the_same_scores_with_two_workers(self):
        spec = "python:" + POLICIES + ":ConstantVelocity"
        with tempfile.TemporaryDirectory() as a, tempfile.TemporaryDirectory() as b:
            wrft_cli("run", "--suite", "smoke", "--policy", spec, "--out", a, "--jobs", "1")
            wrft_cli("run", "--suite", "smoke", "--policy", spec, "--out", b, "--jobs", "2")
            self.assertEqual(read_scores(a), read_scores(b))
            self.assertGreater(len(read_scores(a)), 20)

    def test_a_raising_policy_fails_its_scenario_and_the_suite_goes_on(self):
        spec = "python:" + POLICIES + ":Raising"
        with tempfile.TemporaryDirectory() as out:
            proc = wrft_cli("run", "--suite", "smoke", "--policy", spec, "--out", out, check=False)
            self.assertEqual(proc.returncode, 3, proc.stderr)  # some scenario failed
            with open(os.path.join(out, "summary.json")) as f:
                summary = json.load(f)
            self.assertEqual(len(summary["failures"]), 1)
            error = summary["failures"][0]["error"]
            self.assertIn("Traceback", error)
            self.assertIn("ValueError: policy bug on call 3", error)
            scenarios = {r["scenario"] for r in read_scores(out)}
            self.assertEqual(len(scenarios), 4)  # the other four ran

    def test_a_missing_policy_class_is_named(self):
        with tempfile.TemporaryDirectory() as out:
            proc = wrft_cli("run", "--suite", "smoke", "--policy", "python:" + POLICIES + ":Nope",
                            "--out", out, check=False)
            self.assertEqual(proc.returncode, 2)
            self.assertIn("defines no 'Nope'", proc.stderr + proc.stdout)


if __name__ == "__main__":
    unittest.main(verbosity=2)
