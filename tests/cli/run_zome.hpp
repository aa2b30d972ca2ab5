#pragma once
// Runs the built `zome` binary (ZOME_CLI) for the CLI tests, capturing its exit code, stdout and
// stderr. One helper for every tests/cli/*_test.cpp.
#include <sys/wait.h>
#include <unistd.h>

#include <atomic>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>

namespace clitest {

struct CliRun {
  int exitCode = -1;  ///< -1 when the process did not exit normally
  std::string out;    ///< stdout
  std::string err;    ///< stderr
};

inline std::string slurpFile(const std::filesystem::path& p) {
  std::ifstream in(p, std::ios::binary);
  std::stringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

/// `zome ARGS` (ARGS are shell words, quote paths yourself), stdout and stderr captured in files.
inline CliRun runZome(const std::string& args) {
  namespace fs = std::filesystem;
  static std::atomic<int> counter{0};
  const std::string stem = "zome_cli_" + std::to_string(::getpid()) + "_" + std::to_string(counter++);
  const fs::path out = fs::temp_directory_path() / (stem + ".out"), err = fs::temp_directory_path() / (stem + ".err");
  const std::string cmd =
      std::string("'") + ZOME_CLI + "' " + args + " >'" + out.string() + "' 2>'" + err.string() + "' </dev/null";
  const int status = std::system(cmd.c_str());
  CliRun r;
  r.exitCode = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
  r.out = slurpFile(out);
  r.err = slurpFile(err);
  std::error_code ec;
  fs::remove(out, ec);
  fs::remove(err, ec);
  return r;
}

}  // namespace clitest
