// Reference for the drag tests: the standard drag curve of a smooth sphere as
// correlated piecewise by Clift, Grace & Weber, "Bubbles, Drops, and Particles"
// (1978), Table 5.2, valid 0 < Re < 3.38e5. Independent of every law here.
#pragma once
#include <cmath>

namespace ovoid::drag::reference {

inline double clift_sphere_cd(double re) {
  const double w = std::log10(re);
  if (re < 0.01) return 24.0 / re + 3.0 / 16.0;
  if (re < 20) return 24.0 / re * (1 + 0.1315 * std::pow(re, 0.82 - 0.05 * w));
  if (re < 260) return 24.0 / re * (1 + 0.1935 * std::pow(re, 0.6305));
  if (re < 1500) return std::pow(10.0, 1.6435 - 1.1242 * w + 0.1558 * w * w);
  if (re < 1.2e4) return std::pow(10.0, -2.4571 + 2.5558 * w - 0.9295 * w * w + 0.1049 * w * w * w);
  if (re < 4.4e4) return std::pow(10.0, -1.9181 + 0.6370 * w - 0.0636 * w * w);
  return std::pow(10.0, -4.3390 + 1.5809 * w - 0.1546 * w * w);
}

}  // namespace ovoid::drag::reference
