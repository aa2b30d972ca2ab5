#include "cli.hpp"

namespace zome::cli {

// Placeholder until its issue lands; replaced by the real subcommand.
int runCheck(int, char**) {
  error("'zome check' is not built yet");
  return kFailure;
}

}  // namespace zome::cli
