// wrft's own version and the git revision it was built from (written at build time).
#pragma once

namespace wrft {
const char* WrftVersion();
const char* GitRevision();  // `git describe --always --dirty`, or "unknown" outside a clone
}  // namespace wrft
