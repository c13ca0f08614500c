#!/usr/bin/env python3
"""Every window's scene that `wrft run` dumps (WRFT_DUMP_SCENES) scores the same with `wrft score`
as it did in the closed loop: the scene file carries the map polygons the run scored against.

Usage: dumped_scenes_rescore.py WRFT OUT SUITE POLICY
"""
import csv
import json
import os
import shutil
import subprocess
import sys


def main() -> int:
    wrft, out, suite, policy = sys.argv[1:5]
    shutil.rmtree(out, ignore_errors=True)
    scenes = os.path.join(out, "scenes")
    env = dict(os.environ, WRFT_DUMP_SCENES=scenes)
    subprocess.run([wrft, "run", "--suite", suite, "--policy", policy, "--jobs", "1",
                    "--out", os.path.join(out, "run")], env=env, check=True)
    with open(os.path.join(out, "run", "scores.csv"), newline="") as f:
        rows = [r for r in csv.DictReader(f) if r["valid"] == "True"]
    if not rows:
        print("no valid window in the run")
        return 1
    mismatches = 0
    dac = set()
    for r in rows:
        stem = os.path.join(scenes, r["token"])
        result = subprocess.run([wrft, "score", "--scene", stem + ".scene.json", "--trajectory",
                                 stem + ".plan.json", "--json"], capture_output=True, text=True,
                                check=True)
        plan = json.loads(result.stdout)["proposals"][0]
        closed_loop = (float(r["score"]), float(r["drivable_area_compliance"]))
        rescored = (plan["score"], plan["drivable_area_compliance"])
        dac.add(rescored[1])
        if any(abs(a - b) > 1e-6 for a, b in zip(closed_loop, rescored)):
            mismatches += 1
            print(f"{r['token']}: closed loop PDMS {closed_loop[0]:.6f} DAC {closed_loop[1]:.0f}, "
                  f"wrft score PDMS {rescored[0]:.6f} DAC {rescored[1]:.0f}")
    print(f"{len(rows)} windows rescored, {mismatches} differ, DAC values {sorted(dac)}")
    # The case is only worth its name when the plans are on and off the road in turn.
    return 0 if mismatches == 0 and dac == {0.0, 1.0} else 1


if __name__ == "__main__":
    sys.exit(main())
