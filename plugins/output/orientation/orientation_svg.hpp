// Three polar rose plots (X-O-Y, X-O-Z, Y-O-Z) of an orientation histogram as
// a self-contained SVG, laid out like the seed's Figure 5.
#pragma once
#include <string>

#include "orientation_stats.hpp"

namespace ovoid::output {

// caption: one line under the plots (what was counted, over which frames).
std::string orientation_svg(const OrientationStats& stats, const std::string& caption);

}  // namespace ovoid::output
