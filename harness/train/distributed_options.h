// Where a process stands in a data-parallel training job (docs/scale-out.md, "Training over
// c10d"): torchrun's conventions (RANK, WORLD_SIZE, LOCAL_RANK, MASTER_ADDR, MASTER_PORT), or the
// same values as flags (--rank, --world-size, --master ADDR:PORT). Light: no torch here.
#pragma once

#include <cstdint>
#include <string>

namespace wrft::train {

struct DistributedOptions {
  int rank = -1;        // -1: RANK from the environment, else 0
  int world_size = -1;  // -1: WORLD_SIZE from the environment, else 1
  std::string master;   // "ADDR:PORT"; empty: MASTER_ADDR:MASTER_PORT, else 127.0.0.1:29500
  double timeout_s = 120.0;  // the store's and every collective's: a dead rank ends the job
};

struct ResolvedDistributed {
  int rank = 0;
  int world_size = 1;
  std::string master_addr = "127.0.0.1";
  uint16_t master_port = 29500;
  double timeout_s = 120.0;
};

// Flags first, then the environment. Throws std::invalid_argument naming the flag or variable
// (a rank outside 0 .. world_size - 1, a malformed port, ...).
ResolvedDistributed ResolveDistributed(const DistributedOptions& flags);

}  // namespace wrft::train
