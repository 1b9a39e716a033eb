#include "series_writer.hpp"

#include <algorithm>
#include <cerrno>
#include <cstring>
#include <fstream>
#include <sstream>

#include <spdlog/spdlog.h>

#include "output_common/atomic_file.hpp"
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

// The fields of one CSV line, RFC 4180 quoting undone.
std::vector<std::string> csv_fields(const std::string& line) {
  std::vector<std::string> fields(1);
  bool quoted = false;
  for (std::size_t i = 0; i < line.size(); ++i) {
    const char c = line[i];
    if (quoted && c == '"' && i + 1 < line.size() && line[i + 1] == '"') fields.back() += line[++i];
    else if (c == '"') quoted = !quoted;
    else if (c == ',' && !quoted) fields.emplace_back();
    else fields.back() += c;
  }
  return fields;
}

// The monitor a column title names: the frame's monitor of that title, else
// (a monitor the frame lacks) the title without its " [unit]".
std::string monitor_of_title(const std::string& title, const Figures* monitors) {
  if (monitors)
    for (const Figure& f : monitors->all())
      if (column_title(f) == title) return f.name;
  const auto unit = title.rfind(" [");
  return unit != std::string::npos && title.back() == ']' ? title.substr(0, unit) : title;
}

// The step a row starts with; none for a line that is not a row.
std::optional<std::uint64_t> row_step(const std::string& line) {
  const auto comma = line.find(',');
  if (comma == std::string::npos) return std::nullopt;
  return whole_number(line.data(), line.data() + comma);
}

bool read_text(const std::string& path, std::string& text) {
  std::ifstream in(path, std::ios::binary);
  if (!in) return false;
  std::ostringstream s;
  s << in.rdbuf();
  text = s.str();
  return true;
}
}  // namespace

void SeriesWriter::declare(ParamSpecs& specs) {
  specs.push_back(text("prefix", "", "prepended to the file name: <prefix>series.csv"));
}

SeriesWriter::SeriesWriter(const ParamSet& params, const PluginContext& ctx) : log_(ctx.log) {
  const std::string prefix = params.has("prefix") ? params.text("prefix") : "";
  check_prefix(prefix);
  path_ = in_folder(output_folder(ctx, "series"), prefix + "series.csv");
}

void SeriesWriter::open(const char* mode) {
  // never through a link planted under the file's name (ovoid/files.hpp)
  file_.reset(*mode == 'a' ? append_output_file(path_) : create_output_file(path_));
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
  // A file of an earlier run of that name is replaced here, at the first row,
  // not when the writer is made: until resume() it is not known whether this
  // run continues that file.
  if (!file_) open("w");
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
  if (finished_) return;
  if (last_step_ && *last_step_ == frame.step) return;  // the same frame twice
  append_row(frame);
}

void SeriesWriter::finish(const Frame& last, const std::string& /*status*/) {
  if (finished_) return;
  // The final state always ends the series, also when the interval skipped it.
  if (!last_step_ || *last_step_ != last.step) append_row(last);
  file_.reset();
  finished_ = true;
}

void SeriesWriter::adopt_header(const std::string& line, const Figures* monitors) {
  const std::vector<std::string> titles = csv_fields(line);
  for (std::size_t k = 2; k < titles.size(); ++k) columns_.push_back(monitor_of_title(titles[k], monitors));
  header_written_ = true;
}

void SeriesWriter::adopt_row(const std::string& line) {
  const std::vector<std::string> fields = csv_fields(line);
  for (std::size_t k = 2; k < fields.size(); ++k) empty_fields_ += fields[k].empty();
  ++rows_;
}

void SeriesWriter::resume(const Frame& at) {
  std::string text;
  if (!read_text(path_, text)) return;  // no rows yet: the first one starts the file
  std::size_t end = text.find('\n');
  if (end == std::string::npos) return;  // not even a whole header: started afresh
  adopt_header(text.substr(0, end), at.monitors);
  std::string kept = text.substr(0, end + 1);
  // Rows are in step order; a row past at.step (the earlier run went on after
  // its checkpoint) or a torn last line ends what is kept.
  for (std::size_t begin = end + 1; (end = text.find('\n', begin)) != std::string::npos; begin = end + 1) {
    const std::string line = text.substr(begin, end - begin);
    const auto step = row_step(line);
    if (!step || *step > at.step) break;
    adopt_row(line);
    last_step_ = *step;
    kept += line + '\n';
  }
  replace_file_atomically(path_, kept);  // a reader or a killed run sees the old file or this one
  open("a");
}

void SeriesWriter::report(Figures& figures) const {
  figures.set("rows", static_cast<double>(rows_), "-");
  figures.set("columns", static_cast<double>(2 + columns_.size()), "-");
  figures.set("empty_fields", static_cast<double>(empty_fields_), "-");
  figures.set("ignored_monitors", static_cast<double>(ignored_.size()), "-");
}

}  // namespace ovoid::output
