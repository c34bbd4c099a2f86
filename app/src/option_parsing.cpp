#include "thicket/app/option_parsing.hpp"

namespace thicket::app {
namespace po = boost::program_options;

po::variables_map parse_with_positional(const std::vector<std::string>& arguments,
                                        const po::options_description& options, std::string& positional) {
  po::options_description hidden;
  hidden.add_options()("positional-argument", po::value(&positional));
  po::options_description all;
  all.add(options).add(hidden);
  po::positional_options_description order;
  order.add("positional-argument", 1);
  po::variables_map vm;
  po::store(po::command_line_parser(arguments).options(all).positional(order).run(), vm);
  po::notify(vm);
  return vm;
}

}  // namespace thicket::app
