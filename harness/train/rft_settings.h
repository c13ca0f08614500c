// The settings a `wrft rft` run's objective depends on (its reward, exploration, loss terms,
// states and seed), written beside its checkpoint as <stem>.rft.json when it starts, so that
// `--resume` with other settings is refused naming each flag instead of silently continuing a
// different objective. --iterations, --threads and --checkpoint-every may change on resume.
#pragma once

#include <string>

#include "harness/train/rft.h"

namespace wrft::train {

// <out without its extension>.rft.json
std::string RftSettingsPath(const std::string& out_path);

void WriteRftSettings(const RftOptions& options, const std::string& path);

// Throws std::invalid_argument naming the file and, per differing setting, its flag, the value
// the run started with and the one given now. Returns false (nothing checked) when the file does
// not exist: a run started before wrft wrote it.
bool CheckRftSettings(const RftOptions& options, const std::string& path);

}  // namespace wrft::train
