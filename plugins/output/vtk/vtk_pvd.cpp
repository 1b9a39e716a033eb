#include "vtk_pvd.hpp"

#include "output_common/atomic_file.hpp"
#include "output_common/number_text.hpp"

namespace ovoid::output {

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
