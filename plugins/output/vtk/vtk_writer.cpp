#include "vtk_writer.hpp"

#include <algorithm>

#include "output_common/atomic_file.hpp"
#include "output_common/output_files.hpp"
#include "vtk_frames.hpp"

namespace ovoid::output {

namespace {
std::string prefix_of(const ParamSet& params) {
  const std::string prefix = params.has("prefix") ? params.text("prefix") : "";
  check_prefix(prefix);
  return prefix;
}
}  // namespace

void VtkWriter::declare(ParamSpecs& specs) {
  specs.push_back(boolean("binary", "true",
                          "inline base64 binary data (exact, compact); false writes ascii text"));
  specs.push_back(text("prefix", "", "prepended to every file name, e.g. <prefix>particles.pvd"));
  specs.push_back(boolean("particles", "true", "write the particles (.vtp files, particles.pvd)"));
  specs.push_back(boolean("cells", "true",
                          "write the gas cells (.vti files, cells.pvd) when the scene has a fluid"));
}

VtkWriter::VtkWriter(const ParamSet& params, const PluginContext& ctx)
    : folder_(output_folder(ctx, "vtk")),
      prefix_(prefix_of(params)),
      encoding_(params.boolean("binary") ? VtkEncoding::binary : VtkEncoding::ascii),
      write_particles_(params.boolean("particles")),
      write_cells_(params.boolean("cells")),
      particle_series_(in_folder(folder_, prefix_ + "particles.pvd")),
      cell_series_(in_folder(folder_, prefix_ + "cells.pvd")) {}

void VtkWriter::write_file(PvdCollection& collection, const Frame& frame, const std::string& stem,
                           const std::string& ext, const std::string& content) {
  const std::string name = step_file_name(prefix_, stem, frame.step, ext);
  replace_file_atomically(in_folder(folder_, name), content);
  bytes_written_ += content.size();
  collection.add(frame.step, frame.time, name);  // only after the frame file is complete
}

void VtkWriter::write(const Frame& frame) {
  if (last_step_ && *last_step_ == frame.step) return;  // the same frame twice
  if (write_particles_ && frame.particles)
    write_file(particle_series_, frame, "particles", "vtp",
               particles_vtp(*frame.particles, frame.step, frame.time, encoding_));
  if (write_cells_ && frame.cells)
    write_file(cell_series_, frame, "cells", "vti",
               cells_vti(*frame.cells, frame.step, frame.time, encoding_));
  last_step_ = frame.step;
}

void VtkWriter::finish(const Frame& last, const std::string& /*status*/) {
  // The final state is always in the collections (after a failure too: it is
  // the state to look at), also when the interval skipped it.
  write(last);
}

void VtkWriter::resume(const Frame& at) {
  std::optional<std::uint64_t> last;  // the newest step every kept collection has
  auto resume_one = [&](PvdCollection& collection) {
    collection.resume(at.step);
    const auto step = collection.last_step();
    if (step) last = last ? std::min(*last, *step) : *step;
  };
  if (write_particles_) resume_one(particle_series_);
  if (write_cells_) resume_one(cell_series_);
  if (last == at.step) last_step_ = last;  // frame at.step is on disk: not written again
}

void VtkWriter::report(Figures& figures) const {
  figures.set("particle_frames", static_cast<double>(particle_series_.size()), "-");
  figures.set("cell_frames", static_cast<double>(cell_series_.size()), "-");
  figures.set("bytes_written", static_cast<double>(bytes_written_), "B");
}

}  // namespace ovoid::output
