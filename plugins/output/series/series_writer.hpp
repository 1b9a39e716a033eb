// series: one CSV row per frame (step, time and the frame's monitors), so
// pressure drop, bed height, contacts ... can be plotted against time. The
// file is created at the first row; a restarted run continues the file it
// finds instead (resume), so its rows are those of an uninterrupted run.
#pragma once
#include <cstdint>
#include <cstdio>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "ovoid/writer.hpp"

namespace ovoid::output {

class SeriesWriter final : public Writer {
 public:
  static void declare(ParamSpecs& specs);
  SeriesWriter(const ParamSet& params, const PluginContext& ctx);

  void write(const Frame& frame) override;
  void finish(const Frame& last, const std::string& status) override;
  // Keeps the header and the rows up to at.step of the file the run left
  // (rewritten atomically), then appends to it. Without a file: a new one.
  void resume(const Frame& at) override;
  void report(Figures& figures) const override;

  const std::string& path() const { return path_; }

 private:
  void write_header(const Frame& first);
  void append_row(const Frame& frame);
  void note_ignored(const Frame& frame);
  void put(const std::string& text);
  void open(const char* mode);
  void adopt_header(const std::string& line, const Figures* monitors);
  void adopt_row(const std::string& line);

  struct FileCloser {
    void operator()(std::FILE* f) const { std::fclose(f); }
  };
  std::string path_;
  std::unique_ptr<std::FILE, FileCloser> file_;
  std::shared_ptr<spdlog::logger> log_;
  bool header_written_ = false;
  bool finished_ = false;
  std::vector<std::string> columns_;  // monitor names, in the first frame's order
  std::vector<std::string> ignored_;  // monitors first seen after the header
  std::optional<std::uint64_t> last_step_;
  std::uint64_t rows_ = 0;
  std::uint64_t empty_fields_ = 0;
};

}  // namespace ovoid::output
