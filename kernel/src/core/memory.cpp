#include "core/memory.hpp"

#include <algorithm>
#include <fstream>
#include <sstream>
#include <string>

#include <sys/resource.h>
#include <unistd.h>

#include "core/text.hpp"

namespace ovoid {

namespace {
// A cgroup limit file holds a byte count or "max"; 0 when unreadable or unlimited.
double cgroup_limit(const char* path) {
  std::ifstream in(path);
  std::string word;
  if (!(in >> word) || word == "max") return 0;
  double v = 0;
  return parse_double(word, v) && v > 0 ? v : 0;
}
}  // namespace

double usable_memory_bytes() {
  double limit = 0;
  const auto take = [&limit](double v) {
    if (v > 0) limit = limit > 0 ? std::min(limit, v) : v;
  };
  const long pages = sysconf(_SC_PHYS_PAGES), page = sysconf(_SC_PAGE_SIZE);
  if (pages > 0 && page > 0) take(static_cast<double>(pages) * static_cast<double>(page));
  take(cgroup_limit("/sys/fs/cgroup/memory.max"));
  const double v1 = cgroup_limit("/sys/fs/cgroup/memory/memory.limit_in_bytes");
  if (v1 < 1e18) take(v1);  // v1 writes ~9.2e18 for "no limit"
  rlimit as{};
  if (getrlimit(RLIMIT_AS, &as) == 0 && as.rlim_cur != RLIM_INFINITY) take(static_cast<double>(as.rlim_cur));
  return limit;
}

std::string bytes_text(double bytes) {
  const char* units[] = {"B", "kB", "MB", "GB", "TB"};
  int k = 0;
  while (k < 4 && bytes >= 1000) { bytes /= 1000; ++k; }
  return num(bytes, 3) + " " + units[k];
}

}  // namespace ovoid
