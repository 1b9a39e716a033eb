// The `ovoid` subcommands. Each takes the words after its name and returns the
// process exit status: 0 success, 2 bad input, 1 failure during a run.
#pragma once
#include <string>
#include <vector>

namespace ovoid::cli {

using Args = std::vector<std::string>;

int cmd_run(const Args& args);
int cmd_check(const Args& args);
int cmd_plugins(const Args& args);
int cmd_describe(const Args& args);
int cmd_shape(const Args& args);
int cmd_drag(const Args& args);
int cmd_study(const Args& args);

}  // namespace ovoid::cli
