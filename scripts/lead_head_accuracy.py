#!/usr/bin/env python3
"""How well WorldRFT's lead head reads the object the ego follows, in closed loop.

Reads the windows a run dumped with WRFT_DUMP_SCENES=DIR (each <scenario>_<window>.scene.json and
.plan.json; the plan holds "lead" for checkpoints with the lead head) and compares what the head
said with the lead in the scene: the nearest agent whose box centre lies within 1.75 m of the
ego's route lanes (from the route lane nearest the ego, followed through its successors), at most
60 m ahead along them; its gap is the distance along the lanes less half its length, its speed
the ground speed at the window's start. The same rule as the training label
(harness/train/lead_label.h), with the route's lane centrelines in place of the expert's path.

    WRFT_DUMP_SCENES=/tmp/dump wrft run --suite navval --policy worldrft --out /tmp/run --jobs 2
    python3 scripts/lead_head_accuracy.py /tmp/dump

Python 3 standard library only.
"""
import glob
import json
import math
import sys

LATERAL_M = 1.75
MAX_GAP_M = 60.0
STANDING_MPS = 1.0  # a lead slower than this stands
SAID_MOVING_MPS = 3.0  # the head "says it moves" at or above this


def project(polyline, point):
    """(arc length of the nearest point on the polyline, distance to it)."""
    best_d, best_s, s0 = math.inf, None, 0.0
    for (ax, ay), (bx, by) in zip(polyline, polyline[1:]):
        dx, dy = bx - ax, by - ay
        length = math.hypot(dx, dy)
        if length < 1e-9:
            continue
        t = max(0.0, min(1.0, ((point[0] - ax) * dx + (point[1] - ay) * dy) / length ** 2))
        d = math.hypot(point[0] - ax - t * dx, point[1] - ay - t * dy)
        if d < best_d:
            best_d, best_s = d, s0 + t * length
        s0 += length
    return best_s, best_d


def route_polyline(scene):
    """The ego's route lanes' centrelines from the one nearest the ego, joined; None off route."""
    lanes = {lane["id"]: lane for lane in scene["map"]["lanes"]}
    route = [i for i in scene["route"]["lanes"] if i in lanes]
    if not route:
        return None
    ego = (scene["ego"]["x"], scene["ego"]["y"])
    lane = min((lanes[i] for i in route), key=lambda l: project(l["centerline"], ego)[1])
    polyline, seen = [tuple(p) for p in lane["centerline"]], {lane["id"]}
    while True:
        following = [s for s in lane["successors"] if s in route and s not in seen]
        if not following:
            return polyline
        lane = lanes[following[0]]
        seen.add(lane["id"])
        polyline += [tuple(p) for p in lane["centerline"]]


def scene_lead(scene):
    """(gap m, speed m/s) of the lead in the scene, or None."""
    polyline = route_polyline(scene)
    if polyline is None:
        return None
    ego_s, _ = project(polyline, (scene["ego"]["x"], scene["ego"]["y"]))
    best = None
    for agent in scene["agents"]:
        now = agent["future"][0]
        s, lateral = project(polyline, (now["x"], now["y"]))
        if s is None or lateral > LATERAL_M or s <= ego_s:
            continue
        gap = max(0.0, s - ego_s - 0.5 * agent["length"])
        if gap < MAX_GAP_M and (best is None or gap < best[0]):
            best = (gap, math.hypot(now["vx"], now["vy"]))
    return best


def median(values):
    values = sorted(values)
    return values[len(values) // 2] if values else float("nan")


def main(folder):
    windows = []
    for scene_file in sorted(glob.glob(folder + "/*.scene.json")):
        with open(scene_file) as f:
            scene = json.load(f)
        with open(scene_file.replace(".scene.json", ".plan.json")) as f:
            plan = json.load(f)
        if "lead" not in plan:
            sys.exit(f"{scene_file.replace('.scene.json', '.plan.json')}: no 'lead' (the policy "
                     "has no lead head)")
        windows.append((scene["ego"]["vx"], scene_lead(scene), plan["lead"]))
    if not windows:
        sys.exit(f"{folder}: no <scenario>_<window>.scene.json (run with WRFT_DUMP_SCENES={folder})")
    with_lead = [w for w in windows if w[1]]
    without = [w for w in windows if not w[1]]
    print(f"{len(windows)} windows: {len(with_lead)} with a lead, {len(without)} without")
    print(f"presence at p >= 0.5: {sum(w[2]['probability'] >= 0.5 for w in with_lead)} of "
          f"{len(with_lead)} leads found, {sum(w[2]['probability'] >= 0.5 for w in without)} of "
          f"{len(without)} windows without one said to have one")
    print("gap band | lead     |    n | found | |gap error| median | |speed error| median | "
          f"said to move (>= {SAID_MOVING_MPS:g} m/s)")
    for lo, hi in ((0, 10), (10, 20), (20, 40), (40, 60)):
        for standing in (True, False):
            band = [w for w in with_lead
                    if lo <= w[1][0] < hi and (w[1][1] < STANDING_MPS) == standing]
            if not band:
                continue
            print(f"{lo:2d}-{hi:2d} m  | {'standing' if standing else 'moving  '} | {len(band):4d} | "
                  f"{sum(w[2]['probability'] >= 0.5 for w in band) / len(band):5.2f} | "
                  f"{median([abs(w[2]['gap_m'] - w[1][0]) for w in band]):15.1f} m | "
                  f"{median([abs(w[2]['speed_mps'] - w[1][1]) for w in band]):15.1f} m/s | "
                  f"{sum(w[2]['speed_mps'] >= SAID_MOVING_MPS for w in band) / len(band):.2f}")
    close = [w for w in with_lead if w[1][1] < STANDING_MPS and w[1][0] < 30 and w[0] > 3]
    if close:
        print(f"a standing lead within 30 m while the ego drives above 3 m/s: {len(close)} windows, "
              f"said to move in {sum(w[2]['speed_mps'] >= SAID_MOVING_MPS for w in close) / len(close):.2f}")


if __name__ == "__main__":
    if len(sys.argv) != 2:
        sys.exit("usage: lead_head_accuracy.py DUMP_FOLDER (from WRFT_DUMP_SCENES=DUMP_FOLDER wrft run ...)")
    main(sys.argv[1])
