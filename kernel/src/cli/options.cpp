#include "cli/options.hpp"

#include "core/text.hpp"

namespace ovoid::cli {

bool parse_args(const Args& args, const po::options_description& desc,
                const po::positional_options_description& pos, po::variables_map& vm,
                const std::string& usage, bool& help) {
  help = false;
  try {
    po::store(po::command_line_parser(args).options(desc).positional(pos).run(), vm);
    if (vm.count("help")) {
      help = true;
      std::cout << usage << "\n" << desc;
      return true;
    }
    po::notify(vm);
  } catch (const po::error& e) {
    std::cerr << "ovoid: " << echo(e.what(), 400) << "\n" << usage << "\n" << desc;
    return false;
  }
  return true;
}

}  // namespace ovoid::cli
