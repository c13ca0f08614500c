"""Benchmark of the Python API (docs/python.md, "Speed"): the cost per planning call of a Python
policy against the same policy in C++, and wrft.Env steps per second.

  PYTHONPATH=build/python WRFT_EXECUTABLE=build/wrft /usr/bin/python3 bench/python_api_bench.py

Both runs are made here, one after the other, on the same scenarios; the policy time is wrft's own
per-episode timer (episodes/*.json timing_s.policy), so it holds the observation's conversion to
numpy, the call and the plan's conversion back, and nothing of SUMO, rendering or scoring.
"""
import glob
import json
import os
import subprocess
import sys
import tempfile
import time

import numpy as np

import wrft

HERE = os.path.dirname(os.path.abspath(__file__))
SOURCE = os.path.dirname(HERE)
WRFT = os.environ.get("WRFT_EXECUTABLE", os.path.join(SOURCE, "build", "wrft"))
sys.path.insert(0, os.path.join(SOURCE, "tests", "python"))
import policies  # noqa: E402


def policy_ms_per_call(policy, suite, limit):
    with tempfile.TemporaryDirectory() as out:
        subprocess.run([WRFT, "run", "--suite", suite, "--limit", str(limit), "--policy", policy,
                        "--out", out], cwd=SOURCE, check=True, capture_output=True)
        total_s, windows = 0.0, 0
        for f in glob.glob(os.path.join(out, "episodes", "*.json")):
            e = json.load(open(f))
            total_s += e["timing_s"]["policy"]
            windows += len(e["windows"])
        return 1000.0 * total_s / windows, windows


def env_steps_per_s(images, episodes):
    env = wrft.Env("navmini", images=images)
    policy = policies.ConstantVelocity()
    steps, step_s = 0, 0.0
    for i in range(episodes):
        obs, _ = env.reset(i)
        while True:
            t0 = time.perf_counter()
            obs, _, terminated, truncated, _ = env.step(policy.plan(obs))
            step_s += time.perf_counter() - t0
            steps += 1
            if terminated or truncated:
                break
    env.close()
    return steps / step_s, steps


def fork_plans_per_s(mode, group, windows):
    """Env.fork of a group of noisy constant-velocity plans at each of the first windows."""
    env = wrft.Env("navmini", mode=mode, images=False)
    policy = policies.ConstantVelocity()
    rng = np.random.default_rng(0)
    obs, _ = env.reset(0)
    plans, fork_s = 0, 0.0
    for _ in range(windows):
        mu = policy.plan(obs)
        noisy = mu + rng.normal(0.0, 0.3, size=(group,) + mu.shape)
        t0 = time.perf_counter()
        env.fork(noisy)
        fork_s += time.perf_counter() - t0
        plans += group
        obs, _, terminated, truncated, _ = env.step(mu)
        if terminated or truncated:
            obs, _ = env.reset()
    env.close()
    return plans / fork_s, plans


def main():
    suite, limit = "navmini", 10
    for images, cpp, py in ((False, "constant-velocity", "ConstantVelocity"),
                            (True, "constant-velocity", "CameraMean")):
        spec = "python:" + os.path.join(SOURCE, "tests", "python", "policies.py") + ":" + py
        cpp_ms, n = policy_ms_per_call(cpp, suite, limit)
        py_ms, _ = policy_ms_per_call(spec, suite, limit)
        print(f"policy call, {suite} first {limit} ({n} windows), images={images}: "
              f"C++ {cpp_ms:.4f} ms, Python {py_ms:.4f} ms, overhead {py_ms - cpp_ms:.4f} ms")
    for images in (False, True):
        rate, n = env_steps_per_s(images, 4)
        print(f"wrft.Env steps/s (navmini first 4 episodes, images={images}): {rate:.1f} over {n} steps")
    for mode in ("closed-loop-nonreactive", "closed-loop-reactive"):
        rate, n = fork_plans_per_s(mode, 8, 20)
        print(f"Env.fork, groups of 8 at 20 windows, {mode}: {rate:.1f} plans/s over {n} plans")


if __name__ == "__main__":
    main()
