#include "cli.hpp"

namespace zome::cli {

// Placeholder until its issue lands; replaced by the real subcommand.
int runRationalize(int, char**) {
  error("'zome rationalize' is not built yet");
  return kFailure;
}

}  // namespace zome::cli
