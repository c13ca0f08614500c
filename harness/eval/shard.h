// Shards of a suite: "i/n" runs every n-th scenario from i (wrft run, wrft collect, wrft merge).
#pragma once

#include <string>
#include <utility>
#include <vector>

namespace wrft::harness {

// "" -> {0, 1}; "i/n" with 0 <= i < n -> {i, n}; "auto" -> AutoShard; else
// std::invalid_argument naming `flag`.
std::pair<int, int> ParseShard(const std::string& shard, const std::string& flag = "--shard");
// The shard from a batch scheduler's environment (docs/scale-out.md): a Slurm job array
// (SLURM_ARRAY_TASK_ID - SLURM_ARRAY_TASK_MIN of SLURM_ARRAY_TASK_COUNT), a Kubernetes Indexed
// Job (JOB_COMPLETION_INDEX of WRFT_SHARD_COUNT), or WRFT_SHARD=i/n; one clear error when none.
std::pair<int, int> AutoShard(const std::string& flag = "--shard");

// Starts `exe` with `args` (args[0] included) in a child process, its stdout and stderr appended
// to log_path when given; returns the child's pid (the workers of wrft run and wrft collect).
int SpawnProcess(const std::string& exe, std::vector<std::string> args,
                 const std::string& log_path = "");

// Torch intra-op threads for one of `jobs` worker processes on this machine: cores / jobs, >= 1.
int ThreadsPerWorker(int jobs);

}  // namespace wrft::harness
