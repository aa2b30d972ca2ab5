#include "cli.hpp"

namespace zome::cli {

// Placeholder until its issue lands; replaced by the real subcommand.
int runExport(int, char**) {
  error("'zome export' is not built yet");
  return kFailure;
}

}  // namespace zome::cli
