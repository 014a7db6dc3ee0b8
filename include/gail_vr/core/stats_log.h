#pragma once
// Per-iteration statistics as text: the CSV a run leaves behind (one row per iteration) and the
// console progress line.
#include <ostream>
#include <string>

#include "gail_vr/core/trainer.h"

namespace gail_vr {

// The CSV header line (no newline) and one row: every scalar of IterationStats; the reward
// histogram goes to its own columns (hist_0 .. hist_{bins-1}) after the scalars.
std::string csvHeader(int histogram_bins);
std::string csvRow(const IterationStats& s);

// "iter 12 | 24576/1000000 steps (2.5%) | 5123 steps/s | ETA 3m10s | return 312.4 | ..."
std::string progressLine(const IterationStats& s, int64_t total_env_steps, double average_steps_per_sec);

}  // namespace gail_vr
