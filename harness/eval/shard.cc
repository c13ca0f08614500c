#include "harness/eval/shard.h"

#include <fcntl.h>
#include <sys/prctl.h>
#include <unistd.h>

#include <algorithm>
#include <csignal>
#include <stdexcept>
#include <thread>

namespace wrft::harness {

std::pair<int, int> ParseShard(const std::string& shard, const std::string& flag) {
  if (shard.empty()) return {0, 1};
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
