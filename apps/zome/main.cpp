// zome: the command-line front end of libzome.
#include <cstring>
#include <exception>
#include <iostream>

#include "cli.hpp"
#include "zome/error.hpp"

namespace {

struct Command {
  const char* name;
  const char* summary;
  int (*run)(int, char**);
};

const Command kCommands[] = {
    {"info", "facts of the Zome system: directions, planes, panels, look-up table", zome::cli::runInfo},
    {"inspect", "read a surface mesh and report its topology and defects", zome::cli::runInspect},
    {"rationalize", "grow a Zome model over a disk-topology surface", zome::cli::runRationalize},
    {"check", "validate a .zome.json model exactly (the validator)", zome::cli::runCheck},
    {"export", "write a model as vZome, OBJ/PLY/OFF, struts, parts list, build sheet", zome::cli::runExport},
};

void usage(std::ostream& out) {
  out << "usage: zome <command> [options]   (zome <command> --help for details)\n\ncommands:\n";
  for (const auto& c : kCommands) out << "  " << c.name << std::string(14 - std::strlen(c.name), ' ') << c.summary << "\n";
  out << "\nexit codes: 0 ok, 1 invalid model, 2 usage, 3 unusable input, 4 other failure,\n"
         "            5 stopped early (Ctrl-C or --time-limit; the valid partial model was written)\n";
}

}  // namespace

int main(int argc, char** argv) {
  if (argc < 2) {
    usage(std::cerr);
    return zome::cli::kUsage;
  }
  const std::string name = argv[1];
  if (name == "--help" || name == "-h" || name == "help") {
    usage(std::cout);
    return zome::cli::kOk;
  }
  for (const auto& c : kCommands) {
    if (name != c.name) continue;
    try {
      return c.run(argc - 1, argv + 1);
    } catch (const zome::OptionsError& e) {
      zome::cli::error(e.what());
      return zome::cli::kUsage;
    } catch (const zome::InputError& e) {
      zome::cli::error(e.what());
      return zome::cli::kInput;
    } catch (const std::exception& e) {
      zome::cli::error(e.what());
      return zome::cli::kFailure;
    }
  }
  zome::cli::error("unknown command '" + name + "'");
  usage(std::cerr);
  return zome::cli::kUsage;
}
