// A writer's own state in a checkpoint (Plugin::save_state / load_state):
// the kernel's state I/O (ovoid/state_io.hpp), which checks every size
// against what is left of the state. Each writer starts its state with a
// layout number of its own, so a state of another layout is refused with a
// message instead of read as garbage.
#pragma once
#include <cstdint>
#include <istream>
#include <string>

#include "ovoid/state_io.hpp"

namespace ovoid::output::state {

using namespace ovoid::state;

inline void expect_layout(std::istream& in, std::uint32_t layout, const char* writer) {
  ovoid::state::expect_layout(in, layout, (std::string(writer) + " writer").c_str());
}

}  // namespace ovoid::output::state
