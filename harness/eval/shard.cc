#include "harness/eval/shard.h"

#include <fcntl.h>
#include <sys/prctl.h>
#include <unistd.h>

#include <algorithm>
#include <cstdlib>
#include <optional>
#include <csignal>
#include <stdexcept>
#include <thread>

namespace wrft::harness {

namespace {

// A whole number from the environment variable `name`, or nullopt when it is unset.
std::optional<long> EnvNumber(const char* name, const std::string& flag) {
  const char* v = std::getenv(name);
  if (!v) return std::nullopt;
  char* end = nullptr;
  const long n = std::strtol(v, &end, 10);
  if (end == v || *end != '\0') {
    throw std::invalid_argument(flag + " auto: " + name + "='" + v + "' is not a whole number");
  }
  return n;
}

}  // namespace

std::pair<int, int> AutoShard(const std::string& flag) {
  std::string shard;
  if (const auto id = EnvNumber("SLURM_ARRAY_TASK_ID", flag)) {
    // A Slurm job array: --array=MIN-MAX gives ids MIN..MAX and a count of tasks.
    const auto count = EnvNumber("SLURM_ARRAY_TASK_COUNT", flag);
    if (!count) {
      throw std::invalid_argument(flag +
                                  " auto: SLURM_ARRAY_TASK_ID is set but SLURM_ARRAY_TASK_COUNT is "
                                  "not (submit with sbatch --array)");
    }
    const long min = EnvNumber("SLURM_ARRAY_TASK_MIN", flag).value_or(0);
    shard = std::to_string(*id - min) + "/" + std::to_string(*count);
  } else if (const auto index = EnvNumber("JOB_COMPLETION_INDEX", flag)) {
    // A Kubernetes Indexed Job: the count is the Job's completions, given to wrft.
    const auto count = EnvNumber("WRFT_SHARD_COUNT", flag);
    if (!count) {
      throw std::invalid_argument(
          flag + " auto: JOB_COMPLETION_INDEX is set but WRFT_SHARD_COUNT is not (set it to the "
                 "Job's completions)");
    }
    shard = std::to_string(*index) + "/" + std::to_string(*count);
  } else if (const char* plain = std::getenv("WRFT_SHARD")) {
    shard = plain;
  } else {
    throw std::invalid_argument(
        flag + " auto: no shard in the environment: set SLURM_ARRAY_TASK_ID and "
               "SLURM_ARRAY_TASK_COUNT (Slurm job array), JOB_COMPLETION_INDEX and "
               "WRFT_SHARD_COUNT (Kubernetes Indexed Job), or WRFT_SHARD=i/n");
  }
  return ParseShard(shard, flag + " auto (" + shard + ")");
}

std::pair<int, int> ParseShard(const std::string& shard, const std::string& flag) {
  if (shard.empty()) return {0, 1};
  if (shard == "auto") return AutoShard(flag);
  const size_t slash = shard.find('/');
  int i = -1, n = 0;
  try {
    i = std::stoi(shard.substr(0, slash));
    n = std::stoi(shard.substr(slash + 1));
  } catch (...) {
  }
  if (slash == std::string::npos || n < 1 || i < 0 || i >= n) {
    throw std::invalid_argument(flag + " '" + shard + "': expected i/n with 0 <= i < n");
  }
  return {i, n};
}

int SpawnProcess(const std::string& exe, std::vector<std::string> args,
                 const std::string& log_path) {
  const pid_t parent = getpid();
  const pid_t pid = fork();
  if (pid == 0) {
    // A worker dies with its parent (a parent killed alone must not leave workers running).
    prctl(PR_SET_PDEATHSIG, SIGTERM);
    if (getppid() != parent) _exit(1);  // the parent died before prctl took effect
    if (!log_path.empty()) {
      const int fd = ::open(log_path.c_str(), O_WRONLY | O_CREAT | O_APPEND, 0644);
      if (fd >= 0) {
        dup2(fd, STDOUT_FILENO);
        dup2(fd, STDERR_FILENO);
        close(fd);
      }
    }
    std::vector<char*> cargs;
    for (std::string& a : args) cargs.push_back(a.data());
    cargs.push_back(nullptr);
    execv(exe.c_str(), cargs.data());
    _exit(127);
  }
  return pid;
}

int ThreadsPerWorker(int jobs) {
  const int cores = std::max(1u, std::thread::hardware_concurrency());
  return std::max(1, cores / std::max(1, jobs));
}

}  // namespace wrft::harness
