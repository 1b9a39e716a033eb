// ovoid: CFD-DEM for ellipsoidal particles. Dispatches to the subcommands.
#include <iostream>
#include <map>

#include "cli/commands.hpp"
#include "core/text.hpp"

namespace {
const char* kUsage =
    "usage: ovoid COMMAND [ARGS]\n"
    "\n"
    "commands:\n"
    "  run FILE       run a scenario (run file) and write DIR/summary.json\n"
    "  check FILE     validate a run file and print the phase plan, without running\n"
    "  plugins        list the plugins found (kind, name, version, summary, file)\n"
    "  describe NAME  list a plugin's parameters (or 'kernel' for the kernel's sections)\n"
    "  shape a b c    geometry of an ellipsoid with semi-axes a, b, c (m)\n"
    "  drag NAME      drag coefficient of a single particle against Re\n"
    "  study FILE     error against run time over a sweep of one value (e.g. run.dt)\n"
    "\n"
    "'ovoid COMMAND --help' describes a command. Exit status: 0 success, 2 bad input,\n"
    "1 failure during a run.\n";
}

int main(int argc, char** argv) {
  using namespace ovoid::cli;
  if (argc < 2) { std::cerr << kUsage; return 2; }
  const std::string cmd = argv[1];
  if (cmd == "--help" || cmd == "-h" || cmd == "help") { std::cout << kUsage; return 0; }
  if (cmd == "--version") { std::cout << "ovoid " << OVOID_VERSION << "\n"; return 0; }
  const std::map<std::string, int (*)(const Args&)> commands = {
      {"run", cmd_run},         {"check", cmd_check}, {"plugins", cmd_plugins}, {"describe", cmd_describe},
      {"shape", cmd_shape},     {"drag", cmd_drag},
      {"study", cmd_study}};
  auto it = commands.find(cmd);
  if (it == commands.end()) {
    std::cerr << "ovoid: unknown command '" << ovoid::echo(cmd) << "'\n" << kUsage;
    return 2;
  }
  try {
    return it->second(Args(argv + 2, argv + argc));
  } catch (const std::exception& e) {
    std::cerr << "ovoid " << cmd << ": " << e.what() << "\n";
    return 1;
  }
}
