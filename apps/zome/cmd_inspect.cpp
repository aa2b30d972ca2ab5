#include "cli.hpp"

namespace zome::cli {

// Placeholder until its issue lands; replaced by the real subcommand.
int runInspect(int, char**) {
  error("'zome inspect' is not built yet");
  return kFailure;
}

}  // namespace zome::cli
