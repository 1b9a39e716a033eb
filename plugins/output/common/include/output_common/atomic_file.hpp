// Replaces a file atomically: the text goes to "<path>.tmp" first and is then
// renamed over the target, so a reader (ParaView, a killed run) only ever sees
// the old or the new complete file.
#pragma once
#include <cerrno>
#include <cstdio>
#include <cstring>
#include <string>

#include "ovoid/errors.hpp"

namespace ovoid::output {

inline void replace_file_atomically(const std::string& path, const std::string& content) {
  const std::string tmp = path + ".tmp";
  std::FILE* f = std::fopen(tmp.c_str(), "wb");
  if (!f) throw RunError("cannot write " + tmp + ": " + std::strerror(errno));
  const bool written = std::fwrite(content.data(), 1, content.size(), f) == content.size();
  const int saved = errno;
  if (std::fclose(f) != 0 || !written) {
    std::remove(tmp.c_str());
    throw RunError("cannot write " + tmp + ": " + std::strerror(written ? errno : saved));
  }
  if (std::rename(tmp.c_str(), path.c_str()) != 0) {
    const int e = errno;
    std::remove(tmp.c_str());
    throw RunError("cannot rename " + tmp + " to " + path + ": " + std::strerror(e));
  }
}

}  // namespace ovoid::output
