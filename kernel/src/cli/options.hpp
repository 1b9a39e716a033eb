// Shared option parsing for the subcommands (Boost.Program_options): turns
// parse errors into a message and exit status 2.
#pragma once
#include <iostream>
#include <string>
#include <vector>

#include <boost/program_options.hpp>

#include "cli/commands.hpp"

namespace ovoid::cli {

namespace po = boost::program_options;

// Parses args against desc (+ positional); returns false after printing the
// error (caller returns 2). Prints help and sets help=true on --help.
bool parse_args(const Args& args, const po::options_description& desc,
                const po::positional_options_description& pos, po::variables_map& vm,
                const std::string& usage, bool& help);

// The default output folder, out/<run name><suffix>: the run name is the run
// file's name less its extension and any leading dots, so an empty, ".",
// ".." or hidden name ("...ini", ".ini", ".x.ini") never reaches out of out/
// or hides the folder; "run" when nothing is left.
std::string default_output_dir(const std::string& run_file, const std::string& suffix = "");

}  // namespace ovoid::cli
