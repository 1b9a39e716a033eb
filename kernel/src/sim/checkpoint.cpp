// Checkpoints: the kernel's whole state in one binary stream. Restoring it
// into a scene built from the same run file continues the run bit-for-bit
// (same build, same thread count): particle arrays, the neighbour list in its
// exact order with contact history and warm starts, wall history, cells,
// plugin internals, time, step, random state, which insertions are done and
// the writers' own states (format 4 on; an older checkpoint has none, and its
// writers start empty). Format 5 seals the body with its size and checksum
// and opens it with the scene it was written by (sim/checkpoint_checks.hpp).
#include <sstream>
#include <stdexcept>

#include "core/binary_io.hpp"
#include "sim/checkpoint_checks.hpp"
#include "sim/simulation.hpp"

namespace ovoid {

namespace {
const char kMagic[8] = {'O', 'V', 'O', 'I', 'D', 'C', 'K', 'P'};
// 2: time averages of the monitors; 3: insertion pending for the gas; 4: writer states;
// 5: the body behind its size and checksum, opened by the scene it belongs to;
// 6: the fluidization samples (scenes with gas)
const std::uint32_t kFormat = 7;
const std::uint32_t kOldestFormat = 2;

void put_types(std::ostream& out, const ParticleStore& p) {
  io::put(out, static_cast<std::uint64_t>(p.types.size()));
  for (const auto& t : p.types) {
    io::put(out, t.name);
    io::put(out, t.a); io::put(out, t.b); io::put(out, t.c); io::put(out, t.density);
  }
}

void check_types(std::istream& in, const ParticleStore& p) {
  std::uint64_t n = 0;
  io::get(in, n);
  if (n != p.types.size())
    throw InputError("checkpoint has " + std::to_string(n) + " particle types but the run file defines " +
                     std::to_string(p.types.size()) + ": restart with the run file that wrote it");
  for (const auto& t : p.types) {
    std::string name;
    double a, b, c, rho;
    io::get(in, name); io::get(in, a); io::get(in, b); io::get(in, c); io::get(in, rho);
    if (name != t.name || a != t.a || b != t.b || c != t.c || rho != t.density)
      throw InputError("checkpoint particle type '" + name + "' differs from the run file's [type." + t.name +
                       "]: restart with the run file that wrote it");
  }
}

void put_cells(std::ostream& out, const CellStore& c) {
  io::put(out, c.porosity); io::put(out, c.drag_beta); io::put(out, c.drag_solid_momentum);
  io::put(out, c.solid_fraction_raw); io::put(out, c.gas_velocity); io::put(out, c.pressure);
  io::put(out, c.pressure_gradient);
}

void get_cells(std::istream& in, CellStore& c) {
  const std::size_t n = c.size();
  io::get(in, c.porosity); io::get(in, c.drag_beta); io::get(in, c.drag_solid_momentum);
  io::get(in, c.solid_fraction_raw); io::get(in, c.gas_velocity); io::get(in, c.pressure);
  io::get(in, c.pressure_gradient);
  if (c.porosity.size() != n) throw InputError("checkpoint cell grid differs from the run file's");
}

std::string saved_state(const Plugin& p) {
  std::ostringstream s;
  p.save_state(s);
  return s.str();
}

// A state the plugin cannot read stops the restart with `what` named; a
// plugin's own InputError already says what is wrong, the state I/O's
// (ovoid/state_io.hpp) does not say whose state it was.
void restore_state(Plugin& p, const std::string& blob, const std::string& what) {
  std::istringstream s(blob);
  try {
    p.load_state(s);
  } catch (const DamagedState& e) {
    throw InputError(what + " cannot be restored: " + e.what());
  } catch (const InputError&) {
    throw;
  } catch (const std::exception& e) {
    throw InputError(what + " cannot be restored: " + e.what());
  }
}

void put_plugin(std::ostream& out, const Plugin* p) { io::put(out, p ? saved_state(*p) : std::string()); }

// A plugin's state may outgrow io::get's limit for texts (a fine grid, a long
// history); the layout is the same (size, then bytes).
std::string get_blob(std::istream& in) {
  std::vector<char> bytes;
  io::get(in, bytes);
  return std::string(bytes.begin(), bytes.end());
}

void get_plugin(std::istream& in, Plugin* p, const char* kind) {
  const std::string blob = get_blob(in);
  if (p) restore_state(*p, blob, std::string("the ") + kind + " plugin's state");
}
}  // namespace

void Simulation::keep_state_before_frame(WriterSlot& slot) {
  if (slot.state_step == state_.step) return;  // the first frame of this step is the one that counts
  slot.state_before_frame = saved_state(*slot.writer);
  slot.state_step = state_.step;
}

std::string Simulation::writer_state(const WriterSlot& slot) const {
  // otherwise no frame of this step has reached it yet
  return slot.state_step == state_.step ? slot.state_before_frame : saved_state(*slot.writer);
}

// Writers with a state, each under its section label and plugin name: a run
// file that renames, adds or drops writers still restores the others.
void Simulation::save_writers(std::ostream& out) const {
  std::vector<std::pair<const WriterSlot*, std::string>> saved;
  for (const auto& w : plugins_.writers)
    if (w.writer) {
      std::string blob = writer_state(w);
      if (!blob.empty()) saved.emplace_back(&w, std::move(blob));
    }
  io::put(out, static_cast<std::uint64_t>(saved.size()));
  for (const auto& [w, blob] : saved) {
    io::put(out, w->label); io::put(out, w->name); io::put(out, blob);
  }
}

void Simulation::load_writers(std::istream& in) {
  std::uint64_t n = 0;
  io::get(in, n);
  if (n > 10000) throw InputError("checkpoint holds an implausible number of writer states: not a checkpoint");
  for (std::uint64_t k = 0; k < n; ++k) {
    std::string label, name;
    io::get(in, label); io::get(in, name);
    const std::string blob = get_blob(in);
    for (auto& w : plugins_.writers) {
      if (w.label == label && w.name == name && w.writer)
        restore_state(*w.writer, blob, "the state of [output." + label + "] (" + name + " writer)");
    }
  }
}

void Simulation::save(std::ostream& sealed) const {
  sealed.write(kMagic, sizeof kMagic);
  io::put(sealed, kFormat);
  std::ostringstream out;
  checkpoint::put_scene(out, state_, scene_);
  put_types(out, state_.particles);
  io::put(out, state_.step); io::put(out, state_.time); io::put(out, state_.dt);
  std::ostringstream r;
  r << state_.rng;
  io::put(out, r.str());
  io::put(out, state_.inserted);
  io::put(out, static_cast<std::uint8_t>(porosity_history_stale_));
  state_.particles.save(out);
  state_.neighbours.save(out);
  contact_phase_.save(out);
  io::put(out, record_.contact_stats);
  io::put(out, record_.coupling_stats);
  io::put(out, static_cast<std::uint8_t>(state_.cells.has_value()));
  if (state_.cells) {
    put_cells(out, *state_.cells);
    coupling_.save(out);
  }
  put_plugin(out, plugins_.contact.get());
  put_plugin(out, plugins_.fluid.get());
  put_plugin(out, plugins_.drag.get());
  io::put(out, static_cast<std::uint64_t>(record_.means.size()));
  for (const auto& m : record_.means) {
    io::put(out, m.name); io::put(out, m.unit); io::put(out, m.sum); io::put(out, m.samples);
  }
  save_writers(out);  // format 3 is format 4 without it
  if (state_.cells) record_.fluidization.save(out);
  io::put(out, record_.wall_loads);  // format 7
  checkpoint::put_sealed(sealed, out.str());
}

void Simulation::restore(std::istream& file) {
  char magic[8] = {};
  file.read(magic, sizeof magic);
  if (!file || !std::equal(magic, magic + 8, kMagic)) throw InputError("not an ovoid checkpoint (bad header)");
  std::uint32_t format = 0;
  io::get(file, format);
  if (format < kOldestFormat || format > kFormat)
    throw InputError("checkpoint format " + std::to_string(format) + " is not one this ovoid reads (" +
                     std::to_string(kOldestFormat) + " to " + std::to_string(kFormat) + ")");
  // From format 5 the body is read whole and its checksum checked before any
  // of it is used; older files are read as they come.
  std::istringstream body(format >= 5 ? checkpoint::get_sealed(file) : std::string());
  std::istream& in = format >= 5 ? static_cast<std::istream&>(body) : file;
  if (format >= 5) checkpoint::check_scene(in, state_, scene_);
  check_types(in, state_.particles);
  if (plugins_.fluid && state_.cells) {  // let the solver size its internals, then overwrite them
    FluidContext fctx{&state_.particles, scene_.gas.density, scene_.gas.viscosity, scene_.gravity, state_.time};
    plugins_.fluid->initialise(fctx, *state_.cells);
  }
  double saved_dt = 0;
  io::get(in, state_.step); io::get(in, state_.time); io::get(in, saved_dt);
  if (saved_dt != state_.dt)
    throw InputError("checkpoint was written with dt = " + std::to_string(saved_dt) + " s but the run file gives " +
                     std::to_string(state_.dt) + " s: a bit-for-bit continuation needs the same dt");
  std::string r;
  io::get(in, r);
  std::istringstream rs(r);
  rs >> state_.rng;
  std::vector<std::uint8_t> done;
  io::get(in, done);
  if (done.size() != scene_.insertions.size()) throw InputError("checkpoint insertions differ from the run file's");
  state_.inserted = done;
  std::uint8_t stale = 0;
  if (format >= 3) io::get(in, stale);
  porosity_history_stale_ = stale != 0;
  state_.particles.load(in);
  state_.neighbours.load(in);
  contact_phase_.load(in);
  io::get(in, record_.contact_stats);
  io::get(in, record_.coupling_stats);
  std::uint8_t has_cells = 0;
  io::get(in, has_cells);
  if (static_cast<bool>(has_cells) != state_.cells.has_value())
    throw InputError("checkpoint and run file disagree on whether the scene has gas");
  if (state_.cells) {
    get_cells(in, *state_.cells);
    coupling_.load(in);
  }
  get_plugin(in, plugins_.contact.get(), "contact");
  get_plugin(in, plugins_.fluid.get(), "fluid");
  get_plugin(in, plugins_.drag.get(), "drag");
  std::uint64_t n_means = 0;
  io::get(in, n_means);
  if (n_means > 10000) throw InputError("checkpoint holds an implausible number of averages: not a checkpoint");
  record_.means.resize(n_means);
  for (auto& m : record_.means) {
    io::get(in, m.name); io::get(in, m.unit); io::get(in, m.sum); io::get(in, m.samples);
  }
  if (format >= 4) load_writers(in);
  if (format >= 6 && state_.cells) record_.fluidization.load(in);
  if (format >= 7) {
    io::get(in, record_.wall_loads);
    if (record_.wall_loads.size() > state_.box.walls.size())
      throw DamagedCheckpoint("checkpoint holds loads for more walls than the scene has: it is damaged");
    contact_phase_.set_wall_loads(record_.wall_loads);
  }
  if (format >= 5 && io::bytes_left(in) != 0)
    throw DamagedCheckpoint("checkpoint has data after its last part: it is damaged or of another build");
  checkpoint::check_particles(state_);
  setup_phases();
  restored_ = true;
}

}  // namespace ovoid
