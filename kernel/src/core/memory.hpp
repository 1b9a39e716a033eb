// The memory this process may use, for refusing a scene that cannot fit
// before its arrays are allocated (a plain std::bad_alloc says nothing).
#pragma once
#include <string>

namespace ovoid {

// Bytes this process may allocate: the smallest of the machine's physical
// memory, the cgroup's limit (v2 memory.max or v1 limit_in_bytes) and the
// address-space limit (ulimit -v); 0 when none of them can be read.
double usable_memory_bytes();
// "1.5 GB", "320 MB", "2.4e+05 TB": a byte count for messages.
std::string bytes_text(double bytes);

}  // namespace ovoid
