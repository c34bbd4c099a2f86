#pragma once
#include <iosfwd>
#include <string>
#include <vector>

namespace thicket::app {

// Exit codes of the `thicket` command.
enum ExitCode : int {
  exit_ok = 0,
  exit_bad_input = 1,      // a scene, option or plugin mistake, found before any work started
  exit_run_failed = 2,     // the simulation stopped (blow-up, a write error); the output keeps what was written
  exit_stopped_by_scene = 3,  // the scene's own rule ended the run early (its file says `stopped: why`)
  // A run stopped by a signal exits with 128 + its number (130 SIGINT, 143 SIGTERM, 129 SIGHUP),
  // as a shell reports a process killed by it; its file says `interrupted`.
  exit_interrupted_base = 128,
};

// The whole command line: `thicket run|validate|list ...`. Output goes to `out`, messages to `err`.
int run_command_line(const std::vector<std::string>& arguments, std::ostream& out, std::ostream& err);

}  // namespace thicket::app
