// Three polar rose plots (X-O-Y, X-O-Z, Y-O-Z) of an orientation histogram as
// a self-contained SVG, laid out like the seed's Figure 5. Shared by the
// orientation and report writers.
#pragma once
#include <string>

#include "output_common/orientation_stats.hpp"

namespace ovoid::output {

// caption: one line under the plots (what was counted, over which frames).
// A standalone SVG file (XML declaration first).
std::string orientation_svg(const OrientationStats& stats, const std::string& caption);
// The same <svg> element without the declaration, to embed in an HTML page;
// its style rules apply only inside it (class "ovoid-roses").
std::string orientation_svg_element(const OrientationStats& stats, const std::string& caption);

}  // namespace ovoid::output
