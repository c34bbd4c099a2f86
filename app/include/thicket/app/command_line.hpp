#pragma once
#include <iosfwd>
#include <string>
#include <vector>

namespace thicket::app {

// Exit codes of the `thicket` command.
enum ExitCode : int {
  exit_ok = 0,
  exit_bad_input = 1,      // a scene, option or plugin mistake, found before any work started
  exit_run_failed = 2,     // the simulation stopped (blow-up); the output keeps what was written
};

// The whole command line: `thicket run|validate|list ...`. Output goes to `out`, messages to `err`.
int run_command_line(const std::vector<std::string>& arguments, std::ostream& out, std::ostream& err);

}  // namespace thicket::app
