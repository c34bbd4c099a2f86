#pragma once
#include <string>
#include <vector>

#include <boost/program_options.hpp>

namespace thicket::app {

// Parses a command's options plus its one positional argument (the scene or the output file),
// which is stored into `positional` and kept out of the --help text.
boost::program_options::variables_map parse_with_positional(const std::vector<std::string>& arguments,
                                                            const boost::program_options::options_description& options,
                                                            std::string& positional);

}  // namespace thicket::app
