// Checkpoint writer: the kernel's whole state at an interval, each file
// written to a temporary name and renamed, so a run killed at any instant
// leaves the last complete checkpoint readable. `ovoid run FILE --restart
// CHECKPOINT` (a file, or the folder: its newest checkpoint) continues the run.
#include <algorithm>
#include <cstdio>
#include <filesystem>
#include <optional>
#include <sstream>
#include <vector>

#include "ovoid/errors.hpp"
#include "ovoid/writer.hpp"
#include "output_common/atomic_file.hpp"
#include "output_common/output_files.hpp"

namespace {

// The step of "checkpoint-<step>.ovoid"; none for another name (a .tmp file).
std::optional<std::uint64_t> checkpoint_step(const std::string& name) {
  const std::string head = "checkpoint-", tail = ".ovoid";
  if (name.size() <= head.size() + tail.size() || name.compare(0, head.size(), head) != 0 ||
      name.compare(name.size() - tail.size(), tail.size(), tail) != 0)
    return std::nullopt;
  return ovoid::output::whole_number(name.data() + head.size(), name.data() + name.size() - tail.size());
}

class CheckpointWriter : public ovoid::Writer {
 public:
  CheckpointWriter(const ovoid::ParamSet& p, const ovoid::PluginContext& ctx)
      : dir_(ctx.output_dir), keep_(static_cast<std::size_t>(p.integer("keep"))) {}

  static void declare(ovoid::ParamSpecs& s) {
    s.push_back(ovoid::integer("keep", "2", "how many of the newest checkpoints to keep").at_least(1));
  }

  void write(const ovoid::Frame& f) override {
    if (!f.state) throw ovoid::RunError("checkpoint: the kernel passed no state to save");
    if (!written_.empty() && written_.back().first == f.step) return;
    std::ostringstream out;
    f.state->save(out);
    char name[64];
    std::snprintf(name, sizeof name, "checkpoint-%09llu.ovoid", static_cast<unsigned long long>(f.step));
    const std::string path = dir_ + "/" + name;
    // on disk before the rename: a machine that stops keeps a whole checkpoint under the name
    ovoid::output::replace_file_atomically(path, out.str(), /*durable=*/true);
    written_.emplace_back(f.step, path);
    while (written_.size() > keep_) {
      std::remove(written_.front().second.c_str());
      written_.erase(written_.begin());
    }
    ++count_;
  }

  void finish(const ovoid::Frame& last, const std::string& status) override {
    // A completed or interrupted run ends with a checkpoint to extend it
    // from; a failed one keeps the last good state instead of the failed one.
    if (status == "completed" || status == "settled" || status == "interrupted") write(last);
  }

  // A run continued in its folder takes over the checkpoints there up to its
  // step, so `keep` counts them as the uninterrupted run would. Later ones (of
  // a run that went on past the checkpoint restarted from) are left: they are
  // replaced when this run reaches their steps.
  void resume(const ovoid::Frame& at) override {
    namespace fs = std::filesystem;
    std::error_code ec;
    for (fs::directory_iterator it(dir_, ec), end; !ec && it != end; it.increment(ec)) {
      const auto step = checkpoint_step(it->path().filename().string());
      if (step && *step <= at.step) written_.emplace_back(*step, it->path().string());
    }
    std::sort(written_.begin(), written_.end());
  }

  void report(ovoid::Figures& f) const override { f.set("checkpoints_written", static_cast<double>(count_), "-"); }

 private:
  std::string dir_;
  std::size_t keep_;
  std::vector<std::pair<std::uint64_t, std::string>> written_;
  std::uint64_t count_ = 0;
};

}  // namespace

OVOID_PLUGIN(CheckpointWriter, "output", "checkpoint", "1.0",
             "full kernel state at an interval, written atomically, for ovoid run --restart")
