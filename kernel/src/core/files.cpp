#include "ovoid/files.hpp"

#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>

#include "ovoid/errors.hpp"

namespace ovoid {

namespace {
[[noreturn]] void refuse(const std::string& what, const std::string& path, int err) {
  throw RunError(what + " " + path + ": " + std::strerror(err));
}

std::FILE* as_file(int fd, const char* mode, const std::string& path) {
  std::FILE* f = fdopen(fd, mode);
  if (!f) {
    const int e = errno;
    close(fd);
    refuse("cannot open", path, e);
  }
  return f;
}

// fsync of the folder holding `path`, so a rename in it is on disk too.
void sync_folder_of(const std::string& path) {
  const auto slash = path.find_last_of('/');
  const std::string folder = slash == std::string::npos ? "." : slash == 0 ? "/" : path.substr(0, slash);
  const int fd = open(folder.c_str(), O_RDONLY | O_DIRECTORY | O_CLOEXEC);
  if (fd < 0) return;  // the file itself is on disk; a folder we cannot open is no reason to fail
  fsync(fd);
  close(fd);
}
}  // namespace

std::FILE* create_output_file(const std::string& path) {
  // unlink removes a link itself, never its target
  if (unlink(path.c_str()) != 0 && errno != ENOENT) refuse("cannot replace", path, errno);
  const int fd = open(path.c_str(), O_WRONLY | O_CREAT | O_EXCL | O_NOFOLLOW | O_CLOEXEC, 0666);
  if (fd < 0) {
    if (errno == EEXIST)
      throw RunError("cannot create " + path +
                     ": something was put under that name while it was being replaced; ovoid writes no file "
                     "through a link");
    refuse("cannot create", path, errno);
  }
  return as_file(fd, "wb", path);
}

std::FILE* append_output_file(const std::string& path) {
  const int fd = open(path.c_str(), O_WRONLY | O_APPEND | O_NOFOLLOW | O_CLOEXEC);
  if (fd < 0) {
    if (errno == ELOOP)
      throw RunError("cannot append to " + path + ": it is a symbolic link, and ovoid writes no file through a link");
    refuse("cannot append to", path, errno);
  }
  return as_file(fd, "ab", path);
}

void replace_file_atomically(const std::string& path, const std::string& content, bool durable) {
  const std::string tmp = path + ".tmp";
  std::FILE* f = create_output_file(tmp);
  bool written = std::fwrite(content.data(), 1, content.size(), f) == content.size();
  int err = errno;
  if (written && durable && (std::fflush(f) != 0 || fsync(fileno(f)) != 0)) {
    written = false;
    err = errno;
  }
  if (std::fclose(f) != 0 && written) {
    written = false;
    err = errno;
  }
  if (!written) {
    unlink(tmp.c_str());
    refuse("cannot write", tmp, err);
  }
  // rename replaces a link at `path` itself, never what it points to
  if (std::rename(tmp.c_str(), path.c_str()) != 0) {
    const int e = errno;
    unlink(tmp.c_str());
    throw RunError("cannot rename " + tmp + " to " + path + ": " + std::strerror(e));
  }
  if (durable) sync_folder_of(path);
}

}  // namespace ovoid
