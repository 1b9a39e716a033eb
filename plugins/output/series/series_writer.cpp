#include "series_writer.hpp"

#include <algorithm>
#include <cerrno>
#include <cstring>

#include <spdlog/spdlog.h>

#include "output_common/number_text.hpp"
#include "output_common/output_files.hpp"
#include "ovoid/errors.hpp"

namespace ovoid::output {

namespace {
// RFC 4180: a field holding a comma, quote or line break is quoted.
std::string csv_field(const std::string& text) {
  if (text.find_first_of(",\"\r\n") == std::string::npos) return text;
  std::string q = "\"";
  for (char c : text) q += c == '"' ? std::string("\"\"") : std::string(1, c);
  return q + "\"";
}

std::string column_title(const Figure& f) {
  return f.unit.empty() ? f.name : f.name + " [" + f.unit + "]";
}

bool contains(const std::vector<std::string>& names, const std::string& name) {
  return std::find(names.begin(), names.end(), name) != names.end();
}
}  // namespace

void SeriesWriter::declare(ParamSpecs& specs) {
  specs.push_back(text("prefix", "", "prepended to the file name: <prefix>series.csv"));
}

SeriesWriter::SeriesWriter(const ParamSet& params, const PluginContext& ctx) : log_(ctx.log) {
  const std::string prefix = params.has("prefix") ? params.text("prefix") : "";
  check_prefix(prefix);
  path_ = in_folder(output_folder(ctx, "series"), prefix + "series.csv");
  file_.reset(std::fopen(path_.c_str(), "w"));
  if (!file_) throw RunError("cannot create " + path_ + ": " + std::strerror(errno));
}

void SeriesWriter::put(const std::string& text) {
  // Flushed per row: a killed run keeps every row written so far.
  if (std::fputs(text.c_str(), file_.get()) < 0 || std::fflush(file_.get()) != 0)
    throw RunError("cannot write " + path_ + ": " + std::strerror(errno));
}

void SeriesWriter::write_header(const Frame& first) {
  std::string line = "step,time [s]";
  if (first.monitors)
    for (const Figure& f : first.monitors->all()) {
      columns_.push_back(f.name);
      line += "," + csv_field(column_title(f));
    }
  put(line + "\n");
  header_written_ = true;
}

void SeriesWriter::note_ignored(const Frame& frame) {
  if (!frame.monitors) return;
  for (const Figure& f : frame.monitors->all()) {
    if (contains(columns_, f.name) || contains(ignored_, f.name)) continue;
    ignored_.push_back(f.name);
    if (log_)
      log_->warn("series {}: monitor '{}' first appeared at step {}, after the header; it is not "
                 "written",
                 path_, f.name, frame.step);
  }
}

void SeriesWriter::append_row(const Frame& frame) {
  if (!header_written_) write_header(frame);
  note_ignored(frame);
  std::string line;
  append_number(line, frame.step);
  line += ',';
  append_number(line, frame.time);
  for (const std::string& name : columns_) {
    line += ',';
    const Figure* f = frame.monitors ? frame.monitors->find(name) : nullptr;
    if (f) append_number(line, f->value);
    else ++empty_fields_;
  }
  put(line + "\n");
  ++rows_;
  last_step_ = frame.step;
}

void SeriesWriter::write(const Frame& frame) {
  if (!file_) return;  // after finish()
  if (last_step_ && *last_step_ == frame.step) return;  // the same frame twice
  append_row(frame);
}

void SeriesWriter::finish(const Frame& last, const std::string& /*status*/) {
  if (!file_) return;
  // The final state always ends the series, also when the interval skipped it.
  if (!last_step_ || *last_step_ != last.step) append_row(last);
  file_.reset();
}

void SeriesWriter::report(Figures& figures) const {
  figures.set("rows", static_cast<double>(rows_), "-");
  figures.set("columns", static_cast<double>(2 + columns_.size()), "-");
  figures.set("empty_fields", static_cast<double>(empty_fields_), "-");
  figures.set("ignored_monitors", static_cast<double>(ignored_.size()), "-");
}

}  // namespace ovoid::output
