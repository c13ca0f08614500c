// The parts of NAVSIM v2.2's Extended PDM Score that live outside one proposal's simulation:
// the ego history resampled for history comfort (HC), two-frame extended comfort (EC) between a
// plan and the previous window's plan, and the human-penalty filter of open-loop scoring.
// docs/scoring.md, "EPDMS", says what each does and where it departs from NAVSIM's docs.
#pragma once

#include <vector>

#include "core/ego_state.h"
#include "scoring/comfort.h"
#include "scoring/pdm_scorer.h"
#include "scoring/scorer_config.h"
#include "scoring/sim_state.h"

namespace wrft::scoring {

// The history frames (oldest first, the last one is now) sampled every dt_s from the first
// frame's time, linearly interpolated (heading unwrapped), the last sample before now dropped:
// round((t_end - t_start) / dt) - 1 states, 14 for NAVSIM's 1.5 s history. Steering, yaw rate
// and yaw acceleration are 0, as NAVSIM builds them from ego status. Fewer than 2 frames: none.
std::vector<SimState> HistoryStates(const std::vector<EgoState>& history, double dt_s);

// HC: v2.2's six comfort checks on the history samples followed by the simulated states, timed
// as one uniform series at dt_s. No history: passed.
ComfortResult HistoryComfort(const std::vector<SimState>& history,
                             const std::vector<SimState>& states, const ScorerConfig& config);

// EC: 1 if this plan's simulated states and the previous window's (planned frame_gap_s earlier)
// agree over their common times within the config's RMS bounds, else 0; NaN when there is no
// previous plan or the gap is outside (0, ec_max_frame_gap_s).
double TwoFrameExtendedComfort(const std::vector<SimState>& current,
                               const std::vector<SimState>& previous, double frame_gap_s,
                               const ScorerConfig& config);

// NAVSIM's human-penalty filter: every v2.2 column (NC, DAC, DDC, TLC, EP, TTC, LK, HC) that is
// exactly 0 for the human's logged plan, scored alone, becomes 1 for the agent; EC is never
// touched. The caller recombines EPDMS (PdmScorer::CombineEpdms).
void ApplyHumanFilter(const ProposalScore& human, ProposalScore* agent);

}  // namespace wrft::scoring
