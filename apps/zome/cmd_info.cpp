#include "cli.hpp"

namespace zome::cli {

// Placeholder until its issue lands; replaced by the real subcommand.
int runInfo(int, char**) {
  error("'zome info' is not built yet");
  return kFailure;
}

}  // namespace zome::cli
