#include <iostream>
#include <string>
#include <vector>

#include "thicket/app/command_line.hpp"
#include "thicket/framework/hdf5_output.hpp"

int main(int argc, char** argv) {
  thicket::skip_hdf5_cleanup_at_exit();
  const std::vector<std::string> arguments(argv + 1, argv + argc);
  return thicket::app::run_command_line(arguments, std::cout, std::cerr);
}
