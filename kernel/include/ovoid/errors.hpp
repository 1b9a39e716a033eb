// Error kinds that decide the exit status: InputError (bad run file,
// parameter, plugin; exit 2) and RunError (a failure during a run; exit 1).
#pragma once
#include <stdexcept>
#include <string>

namespace ovoid {

struct InputError : std::runtime_error {
  using std::runtime_error::runtime_error;
};
struct RunError : std::runtime_error {
  using std::runtime_error::runtime_error;
};

}  // namespace ovoid
