// The one thread of a Python process that runs wrft's simulations. The renderer's GL context and
// libsumo's simulation belong to the thread that made them, so every episode (wrft.Env,
// wrft.run) runs here, one task at a time, whichever Python thread asked for it.
#pragma once

#include <functional>
#include <future>

namespace wrft::python {

// Queues `task` on the simulation thread (started on first use) and returns its future.
std::future<void> RunOnSimThread(std::function<void()> task);

}  // namespace wrft::python
