#include "cli/options.hpp"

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
    std::cerr << "ovoid: " << e.what() << "\n" << usage << "\n" << desc;
    return false;
  }
  return true;
}

std::string default_output_dir(const std::string& run_file, const std::string& suffix) {
  std::string name = run_file.substr(run_file.find_last_of('/') + 1);  // npos + 1 = 0
  if (const auto dot = name.rfind('.'); dot != std::string::npos && dot > 0) name.erase(dot);
  name.erase(0, name.find_first_not_of('.'));  // all dots: npos erases everything
  return "out/" + (name.empty() ? std::string("run") : name) + suffix;
}

}  // namespace ovoid::cli
