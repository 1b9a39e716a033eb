// Replaces a file atomically: the text goes to "<path>.tmp" first and is then
// renamed over the target, so a reader (ParaView, a killed run) only ever sees
// the old or the new complete file. The kernel's (ovoid/files.hpp), so no
// writer follows a link planted under its file names.
#pragma once
#include "ovoid/errors.hpp"  // what it throws: RunError naming the file
#include "ovoid/files.hpp"

namespace ovoid::output {

using ovoid::replace_file_atomically;

}  // namespace ovoid::output
