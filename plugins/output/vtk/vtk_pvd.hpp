// A ParaView collection (.pvd): the time series of one kind of frame file.
// It holds one small entry per frame and is rewritten atomically after each
// frame, so an interrupted run leaves a valid collection of complete files.
#pragma once
#include <cstdint>
#include <optional>
#include <string>
#include <vector>

namespace ovoid::output {

class PvdCollection {
 public:
  explicit PvdCollection(std::string path) : path_(std::move(path)) {}

  // Adds a frame file (a name relative to the .pvd's folder); a frame of the
  // same step replaces the earlier entry. Then rewrites the collection.
  void add(std::uint64_t step, double time_s, const std::string& file);
  // A restarted run continues the collection its folder holds: the entries
  // up to `step` are kept and the file is rewritten without the later ones.
  // No file: the collection starts empty (and is first written by add).
  void resume(std::uint64_t step);
  std::optional<std::uint64_t> last_step() const;
  std::size_t size() const { return entries_.size(); }
  const std::string& path() const { return path_; }

 private:
  struct Entry {
    std::uint64_t step;
    double time_s;
    std::string file;
  };
  void save() const;
  std::string path_;
  std::vector<Entry> entries_;
};

}  // namespace ovoid::output
