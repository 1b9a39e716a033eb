#include "vtk_pvd.hpp"

#include <charconv>
#include <fstream>
#include <optional>

#include "output_common/atomic_file.hpp"
#include "output_common/number_text.hpp"
#include "output_common/output_files.hpp"

namespace ovoid::output {

namespace {
// The value of attribute `name` in one <DataSet .../> line ("" if absent).
std::string attribute(const std::string& line, const std::string& name) {
  const std::string key = " " + name + "=\"";
  const auto begin = line.find(key);
  if (begin == std::string::npos) return "";
  const auto from = begin + key.size();
  const auto end = line.find('"', from);
  return end == std::string::npos ? "" : line.substr(from, end - from);
}

std::optional<double> number_of(const std::string& text) {
  double v = 0;
  const auto r = std::from_chars(text.data(), text.data() + text.size(), v);
  if (text.empty() || r.ec != std::errc() || r.ptr != text.data() + text.size()) return std::nullopt;
  return v;
}
}  // namespace

void PvdCollection::resume(std::uint64_t step) {
  std::ifstream in(path_);
  if (!in) return;
  entries_.clear();
  // One <DataSet/> per line, as save() writes them; the frame's step is in its
  // file name. Later frames are left out: their files (of an earlier run that
  // went on past its checkpoint) are overwritten when this run reaches their
  // steps, and until then no collection lists them.
  for (std::string line; std::getline(in, line);) {
    if (line.rfind("<DataSet ", 0) != 0) continue;
    const std::string file = attribute(line, "file");
    const auto frame_step = step_of_file_name(file);
    const auto time_s = number_of(attribute(line, "timestep"));
    if (!frame_step || !time_s || *frame_step > step) continue;
    entries_.push_back({*frame_step, *time_s, file});
  }
  save();
}

std::optional<std::uint64_t> PvdCollection::last_step() const {
  if (entries_.empty()) return std::nullopt;
  return entries_.back().step;
}

void PvdCollection::add(std::uint64_t step, double time_s, const std::string& file) {
  if (!entries_.empty() && entries_.back().step == step) entries_.back() = {step, time_s, file};
  else entries_.push_back({step, time_s, file});
  save();
}

void PvdCollection::save() const {
  std::string out =
      "<?xml version=\"1.0\"?>\n<VTKFile type=\"Collection\" version=\"0.1\">\n<Collection>\n";
  for (const Entry& e : entries_) {
    out += "<DataSet timestep=\"";
    append_number(out, e.time_s);
    out += "\" group=\"\" part=\"0\" file=\"" + e.file + "\"/>\n";
  }
  out += "</Collection>\n</VTKFile>\n";
  replace_file_atomically(path_, out);
}

}  // namespace ovoid::output
