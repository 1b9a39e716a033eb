// Raw binary reading and writing of the kernel's state for checkpoints: the
// state I/O every saved state uses (ovoid/state_io.hpp), whose reads check
// every size against what is left of the stream before allocating.
#pragma once
#include "ovoid/state_io.hpp"

namespace ovoid {

// A checkpoint that cannot be read whole (truncated, a checksum that does not
// match, a size past its end): `--restart DIR` falls back to an older one.
using DamagedCheckpoint = DamagedState;

namespace io {
using namespace ovoid::state;
}  // namespace io

}  // namespace ovoid
