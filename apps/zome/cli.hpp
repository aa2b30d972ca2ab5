#pragma once
// The `zome` command line: one program, one subcommand per stage. This folder holds argument
// parsing and printing only; every computation is a libzome call.
#include <map>
#include <optional>
#include <string>
#include <vector>

namespace zome::cli {

/// Exit codes shared by every subcommand.
enum Exit : int {
  kOk = 0,
  kInvalid = 1,  ///< the input was read, but is not valid (e.g. `zome check` found a violation)
  kUsage = 2,    ///< bad flags or option values
  kInput = 3,    ///< unreadable or unusable input file
  kFailure = 4,  ///< anything else (internal error, cancelled before any output)
  kStopped = 5,  ///< stopped early (Ctrl-C or --time-limit): a valid partial model was written
};

struct OptionSpec {
  std::string name;       ///< "--faces"
  std::string valueName;  ///< "N"; empty for a boolean flag
  std::string help;       ///< one line, states the default
};

/// Parsed arguments of one subcommand. Unknown options and missing values are usage errors.
class Args {
public:
  /// Parses argv[1..] (argv[0] is the subcommand). Prints help and returns done()==true for --help.
  Args(int argc, char** argv, std::string usage, std::vector<OptionSpec> specs, int minPositional,
       int maxPositional);
  bool done() const { return done_; }      ///< --help was printed: exit 0
  bool ok() const { return ok_; }          ///< false: an error was printed, exit kUsage
  bool has(const std::string& name) const { return values_.count(name) > 0; }
  std::optional<std::string> value(const std::string& name) const;
  const std::vector<std::string>& positional() const { return positional_; }
  /// Typed getters: throw zome::OptionsError naming the flag on a malformed value.
  std::optional<double> number(const std::string& name) const;
  std::optional<long long> integer(const std::string& name) const;
  void printHelp() const;

private:
  std::string usage_;
  std::vector<OptionSpec> specs_;
  std::map<std::string, std::string> values_;
  std::vector<std::string> positional_;
  bool done_ = false;
  bool ok_ = true;
};

/// The whole of `text` as a finite number; throws zome::OptionsError naming `what` otherwise.
double parseNumber(const std::string& text, const std::string& what);

/// Prints "zome: error: <msg>" on one line to stderr.
void error(const std::string& msg);

int runInfo(int argc, char** argv);
int runInspect(int argc, char** argv);
int runRationalize(int argc, char** argv);
int runCheck(int argc, char** argv);
int runExport(int argc, char** argv);

}  // namespace zome::cli
