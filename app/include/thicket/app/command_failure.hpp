#pragma once
#include <new>
#include <stdexcept>
#include <string>
#include <utility>

#include <boost/program_options/errors.hpp>

#include "thicket/framework/config_error.hpp"

namespace thicket::app {

// A failure that no check of the input foresaw (memory running out, a library's exception),
// with what the command was doing when it happened: "preparing the run of scene.yaml: not
// enough memory". The command line prints it instead of a library's bare what()
// ("std::bad_alloc", "vector::_M_fill_insert"), which tells a user nothing.
class CommandFailure : public std::runtime_error {
 public:
  CommandFailure(const std::string& doing, const std::string& reason) : std::runtime_error(doing + ": " + reason) {}
};

// Runs `step` and returns what it returns. A mistake in the input (ConfigError, a usage error)
// passes unchanged, as does a CommandFailure of an inner step; anything else comes out as a
// CommandFailure saying `doing`.
template <typename Step>
decltype(auto) while_doing(const std::string& doing, Step&& step) {
  try {
    return std::forward<Step>(step)();
  } catch (const ConfigError&) {
    throw;
  } catch (const boost::program_options::error&) {
    throw;
  } catch (const CommandFailure&) {
    throw;
  } catch (const std::bad_alloc&) {
    throw CommandFailure(doing, "not enough memory");
  } catch (const std::logic_error& error) {
    // A precondition the checks should have made sure of: a bug to report, not the user's mistake.
    throw CommandFailure(doing, std::string(error.what()) + " (an internal error: please report it with the input)");
  } catch (const std::exception& error) {
    throw CommandFailure(doing, error.what());
  }
}

}  // namespace thicket::app
