// Plans kept behind the object the ego's own lead head sees (model/worldrft_policy.h's
// LeadEstimate): a camera-only safety layer, since the plan is made by the network and the lead
// head reads the same images. Frames: the plan in the ego frame at planning time (rear axle, x
// forward), poses in order of time; gaps along the plan's path from the rear axle.
#pragma once

#include <deque>
#include <limits>

#include "core/trajectory.h"

namespace wrft::harness {

struct LeadStopOptions {
  double min_probability = 0.9;     // the head must be at least this sure that a lead is there
  double standing_below_mps = 3.0;  // only a lead said to move slower than this (leadstop:)
  // false (leadstop:): the lead stands, the plan stops short of where it is now. true (leadkeep:):
  // the lead drives on at speed_mps, the plan stays short of where it will be at each pose's time.
  bool lead_keeps_speed = false;
  double front_length_m = 4.049;  // rear axle to front bumper (the run's vehicle)
  double margin_m = 1.0;          // the bumper stays this far short of the lead's rear
};

// When the head says (probability >= min_probability) that an object slower than
// standing_below_mps lies gap_m ahead, every pose further along the plan's path (the polyline from
// the origin through its poses) than gap_m (+ speed_mps x its time, lead_keeps_speed) -
// front_length_m - margin_m (at least 0) is moved back along that path to that arc length, its
// heading interpolated along the segment it lands on; the time stays. So the plan stops (or
// follows) with the bumper margin_m short, and a plan that already stays short is returned
// unchanged. Otherwise, and for an invalid plan (Validate), the plan is returned as it is.
Trajectory KeepBehindLead(const Trajectory& plan_ego, double probability, double gap_m,
                          double speed_mps, const LeadStopOptions& options);

// The lead's ground speed from the head's gaps at the last plans (a least-squares line through
// (time, gap): the ego's mean speed plus the gap's rate), for a head that cannot tell a standing
// car from a moving one in a single look. The track restarts when a plan's time is not after the
// last one's (a new episode), when the head is unsure (Add's caller skips the plan: Lose()), and
// when the gap jumps (another object): more than 5 m nearer than a lead that stood since the last
// plan would be, or more than 5 m further than the last gap.
class LeadGapTrack {
 public:
  explicit LeadGapTrack(int plans) : plans_(plans) {}
  // Adds one plan's gap (m) and the ego's forward speed (m/s); returns the tracked speed (m/s, at
  // least 0) over the last `plans` plans, or NaN while fewer than two are tracked.
  double Add(double time_s, double gap_m, double ego_speed_mps);
  void Lose() { entries_.clear(); }

 private:
  struct Entry {
    double time_s, gap_m, ego_speed_mps;
  };
  int plans_;
  std::deque<Entry> entries_;
};

// Which speed a plan is kept behind: the head's alone, or the lower or the higher of the head's
// and its gap track's (LeadGapTrack).
enum class LeadSpeedCheck {
  kHeadOnly,
  kLowerOfBoth,   // leadkeep:/leadstop: track<K>: a standing car the head calls moving is caught
  kHigherOfBoth,  // leadstop: confirm<K>: a car counts as standing only when both say so
};

// The lead speed for each plan of a closed loop, called once per plan in time order. With a
// check other than kHeadOnly it tracks the head's gaps over the last `plans` plans: the track
// restarts at a new episode (a time not after the last call's) and whenever the head is unsure
// (probability below min_probability; such a plan returns the head's speed), and while it holds
// fewer than two plans the head's speed is returned.
class LeadSpeedReader {
 public:
  LeadSpeedReader(LeadSpeedCheck check, int plans, double min_probability)
      : check_(check), track_(plans), min_probability_(min_probability) {}
  double Read(double time_s, double probability, double gap_m, double head_speed_mps,
              double ego_speed_mps);

 private:
  LeadSpeedCheck check_;
  LeadGapTrack track_;
  double min_probability_;
  double last_time_s_ = std::numeric_limits<double>::infinity();
};

}  // namespace wrft::harness
