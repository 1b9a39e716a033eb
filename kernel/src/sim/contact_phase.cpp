#include "sim/contact_phase.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

#include "ovoid/contact_geometry.hpp"
#include "core/binary_io.hpp"
#include "core/renumber.hpp"

namespace ovoid {

using contact_detail::body;
using contact_detail::smallest_semi_axis;

// Rare (the arrays only double): kept out of the pair loops. The columns are
// laid out again for the new capacity, entries kept.
[[gnu::noinline, gnu::cold]] void ContactPhase::Batch::grow(std::size_t entries, int width) {
  const std::size_t n = std::max<std::size_t>({64, 2 * capacity, entries});
  for (auto* v : {&i, &j, &slot}) v->resize(n);
  const int ncolumns = kHistory + width;
  std::vector<double> wider(n * static_cast<std::size_t>(ncolumns), 0.0);
  const std::size_t kept = std::min(capacity * static_cast<std::size_t>(ncolumns), columns.size());
  for (std::size_t at = 0; capacity > 0 && at < kept; at += capacity)
    std::copy_n(columns.begin() + static_cast<std::ptrdiff_t>(at), capacity,
                wider.begin() + static_cast<std::ptrdiff_t>(at / capacity * n));
  columns = std::move(wider);
  capacity = n;
}

std::size_t ContactPhase::Batch::bytes() const {
  return (i.capacity() + j.capacity() + slot.capacity()) * sizeof(std::uint32_t) +
         (columns.capacity() + candidate_overlap.capacity()) * sizeof(double) +
         (candidate_owner.capacity() + touching.capacity()) * sizeof(std::uint32_t) + candidate_open.capacity();
}

ContactBatch ContactPhase::Batch::view(bool is_wall, bool shifted) {
  ContactBatch v;
  v.count = count; v.is_wall = is_wall;
  v.i = i.data(); v.j = j.data();
  const auto in = [this](int c) -> Vec3Arrays<const double> { return {column(c), column(c + 1), column(c + 2)}; };
  v.normal = in(kNormal); v.contact_point = in(kPoint);
  v.overlap = column(kOverlap); v.r_star = column(kRStar);
  v.history = column(kHistory); v.history_stride = capacity;
  if (!is_wall && shifted) v.shift_j = in(kShift);
  v.force_on_i = vec3(kForce); v.torque_on_i = vec3(kTorqueI); v.torque_on_j = vec3(kTorqueJ);
  return v;
}

void ContactPhase::configure(ContactModel* model, std::size_t walls) {
  model_ = model;
  width_ = model ? model->history_width() : 0;
  nwalls_ = walls;
}

std::size_t ContactPhase::bytes() const {
  std::size_t batches = 0;
  for (const Batch& b : batch_) batches += b.bytes();
  batches += halos_.bytes();
  return wall_list_.bytes() +
         travel_.capacity() * sizeof(double) + prepared_.capacity() * sizeof(geometry::PreparedEllipsoid) +
         batches;
}

// Per-type tables; true when some type is not a sphere.
bool ContactPhase::tabulate_types(const ParticleStore& p) {
  bool ellipsoids = false;
  inverse_smallest_.clear();
  sphere_r_star_.clear();
  sphere_radius_.clear();
  bounding_radius_.clear();
  for (const auto& t : p.types) {
    ellipsoids = ellipsoids || !t.is_sphere;
    inverse_smallest_.push_back(1 / smallest_semi_axis(t));
    sphere_radius_.push_back(t.a);
    bounding_radius_.push_back(t.bounding_radius);
    for (const auto& u : p.types) sphere_r_star_.push_back(t.a * u.a / (t.a + u.a));
  }
  return ellipsoids;
}

void ContactPhase::prepare_steps(const ParticleStore& p, const NeighbourList& nl, const Box& box,
                                 const ParticleRanges& ranges) {
  const std::size_t n = p.size();
  // The types are fixed once the scene is built: the tables are made once,
  // not rewritten by one thread every step while the others read them.
  if (bounding_radius_.size() != p.types.size()) ellipsoids_ = tabulate_types(p);
  prepared_.resize(ellipsoids_ ? n : 0);
  if (ellipsoids_) travel_.resize(n, 0.0);  // a size change comes with a list rebuild, which resets the gaps
  wall_list_.update(p, box, nl.skin, nl.builds, width_);
  const int count = ranges.count();
  const auto slots = static_cast<std::size_t>(count);
  if (batch_.size() < slots) batch_.resize(slots);
  if (range_stats_.size() < slots) range_stats_.resize(slots);
  if (wall_reference_.size() != box.walls.size()) {
    wall_reference_.clear();
    for (const Wall& w : box.walls) wall_reference_.push_back(w.cylinder ? w.cylinder->axis_point : w.point);
  }
  for (RangeStats& r : range_stats_) r.loads.resize(box.walls.size());
  // Each range's j sides outside it go to its spill (with several ranges),
  // added by the caller after all ranges are swept.
  halos_.update(PairLists{nl.first, nl.partner}, nl.builds, ranges, n);
}

void ContactPhase::begin_step(const ParticleStore& p, double dt) { model_->begin_step(ContactContext{&p, dt}); }

// One range, chunk by chunk, pairs then walls; its particles' i sides are
// its own, and j sides outside it go to its spill (with several ranges). The
// sweeps sum contact forces into contact_force alone (one stream of
// read-modify-writes, not two); the caller adds them to the total force.
void ContactPhase::sweep_range(ParticleStore& p, NeighbourList& nl, const Box& box, int range, std::size_t begin,
                               std::size_t end, double dt) {
  const auto k = static_cast<std::size_t>(range);
  const bool spilled = halos_.spilled();
  ContactStats local;  // in registers and on the stack until the end
  Sink pairs{batch_[k], spilled ? halos_.cleared(range) : nullptr, nl.history.data(), false, !nl.shift.empty(),
             begin, end};
  pairs.batch.clear();
  this->pairs(p, nl, begin, end, pairs, local, dt, ellipsoids_);
  flush(p, pairs, dt);
  Sink walls{batch_[k], nullptr, wall_list_.history.data(), true, false, begin, end};
  walls.loads = range_stats_[k].loads.data();
  wall_range(p, box, begin, end, walls, local, dt);
  flush(p, walls, dt);
  RangeStats& out = range_stats_[k];
  local.detection_failures += out.step.detection_failures;
  local.pair_contacts = pairs.contacts;
  out.step = local;
  out.wall_contacts = walls.contacts;
}

void ContactPhase::end_step(ContactStats& stats) {
  stats.pair_contacts = stats.wall_contacts = 0;
  stats.max_overlap_ratio = stats.max_overlap = 0;
  wall_loads_.assign(nwalls_, WallLoad{});
  for (RangeStats& r : range_stats_) {
    for (std::size_t w = 0; w < r.loads.size() && w < nwalls_; ++w) {
      wall_loads_[w].force += r.loads[w].force;
      wall_loads_[w].torque += r.loads[w].torque;
    }
    std::vector<WallLoad> loads = std::move(r.loads);
    loads.assign(loads.size(), WallLoad{});
    stats.detection_failures += r.step.detection_failures;
    stats.max_overlap_ratio = std::max(stats.max_overlap_ratio, r.step.max_overlap_ratio);
    stats.max_overlap = std::max(stats.max_overlap, r.step.max_overlap);
    stats.pair_contacts += r.step.pair_contacts;
    stats.wall_contacts += r.wall_contacts;
    r = RangeStats{};
    r.loads = std::move(loads);
  }
}

void ContactPhase::run(ParticleStore& p, NeighbourList& nl, const Box& box, double dt, ContactStats& stats,
                       Team& team) {
  team.once([&] {
    begin_step(p, dt);
    prepare_steps(p, nl, box, team.ranges());
  });
  if (ellipsoids_) team.each_range([&](int, std::size_t begin, std::size_t end) { prepare_range(p, begin, end, dt); });
  team.each_range([&](int r, std::size_t begin, std::size_t end) { sweep_range(p, nl, box, r, begin, end, dt); });
  team.once([&] { end_step(stats); });
}

namespace {
// A sphere of radius r whose centre x is `gap` above a wall (outward normal).
geometry::ContactGeometry sphere_wall(Vec3 x, double r, double gap, Vec3 wall_normal) {
  geometry::ContactGeometry g;
  g.overlap = r - gap;
  g.touching = g.overlap > 0;
  g.normal = -wall_normal;
  g.point = x - (gap + 0.5 * g.overlap) * wall_normal;
  g.r_star = r;
  return g;
}
// Particle i against a cylinder wall (geometry/cylinder_contact.hpp).
geometry::ContactGeometry curved_wall(const ParticleStore& p, std::size_t i, const ParticleType& t,
                                      const geometry::CylinderWall& w) {
  return t.is_sphere ? geometry::sphere_cylinder(p.position[i], t.a, w) : geometry::ellipsoid_cylinder(body(p, i, {}), w);
}
}  // namespace

void ContactPhase::wall_range(ParticleStore& p, const Box& box, std::size_t begin, std::size_t end, Sink& sink,
                              ContactStats& stats, double dt) {
  Batch& b = sink.batch;
  double max_ratio = stats.max_overlap_ratio, max_overlap = stats.max_overlap;  // in registers
  for (std::size_t i = begin; i < end; ++i) {
    if (b.count >= kChunk) flush(p, sink, dt);
    const ParticleType& t = p.types[p.type[i]];
    for (std::uint32_t k = wall_list_.first[i]; k < wall_list_.first[i + 1]; ++k) {
      const std::size_t w = wall_list_.wall[k];
      const Wall& wall = box.walls[w];
      const double gap = wall.gap(p.position[i]);
      // Built in place (one expression): a copy of a returned struct reads
      // back the call's stores and stalls.
      const geometry::ContactGeometry g =
          !(gap < t.bounding_radius) ? geometry::ContactGeometry{}
          : wall.cylinder            ? curved_wall(p, i, t, *wall.cylinder)
          : t.is_sphere              ? sphere_wall(p.position[i], t.a, gap, wall.normal)
                                     : geometry::ellipsoid_plane(body(p, i, {}), wall.point, wall.normal);
      double* hist = wall_list_.history.data() + static_cast<std::size_t>(k) * width_;
      if (!g.touching) {
        if (wall_list_.active[k]) { std::fill_n(hist, width_, 0.0); wall_list_.active[k] = 0; }
        continue;
      }
      wall_list_.active[k] = 1;
      max_ratio = std::max(max_ratio, g.overlap * inverse_smallest_[p.type[i]]);
      max_overlap = std::max(max_overlap, g.overlap);
      b.add(static_cast<std::uint32_t>(i), static_cast<std::uint32_t>(w), k,
            Touch{g.normal, g.point, g.overlap, g.r_star}, width_, hist, nullptr);
    }
  }
  stats.max_overlap_ratio = max_ratio;
  stats.max_overlap = max_overlap;
}

// The model computes one range's chunk; its history goes home and its
// forces onto the particles. The i sides are in the range (no other range
// writes them); the j sides may be anywhere, so with several ranges those
// outside the range go to its spill. Each particle's sum runs in the same
// order in every run on the same cut.
void ContactPhase::flush(ParticleStore& p, Sink& sink, double dt) {
  Batch& b = sink.batch;
  if (b.count == 0) return;
  model_->compute(ContactContext{&p, dt}, b.view(sink.is_wall, sink.shifted));
  // One pass: each contact's history home, its i side, then its j side
  // (directly, or through the spill when j is outside this range).
  const bool pairs = !sink.is_wall;
  RangeHalos::Spill* spill = sink.spill;
  const double* history = b.column(Batch::kHistory);
  const Vec3Arrays<double> force = b.vec3(Batch::kForce), torque_i = b.vec3(Batch::kTorqueI),
                           torque_j = b.vec3(Batch::kTorqueJ);
  const auto width = static_cast<std::size_t>(width_);
  for (std::size_t c = 0; c < b.count; ++c) {
    double* home = sink.home + static_cast<std::size_t>(b.slot[c]) * width;
    for (std::size_t w = 0; w < width; ++w) home[w] = history[w * b.capacity + c];
    const std::uint32_t i = b.i[c];
    const Vec3 f = force[c];
    p.contact_force[i] += f;
    p.torque[i] += torque_i[c];
    if (!pairs) {  // the reactions on the wall, its torque about its reference point
      WallLoad& load = sink.loads[b.j[c]];
      load.force -= f;
      load.torque -= cross(p.position[i] - wall_reference_[b.j[c]], f) + torque_i[c];
      continue;
    }
    const std::uint32_t j = b.j[c];
    if (!spill || (j >= sink.begin && j < sink.end)) {
      p.contact_force[j] -= f;
      p.torque[j] += torque_j[c];
    } else {
      RangeHalos::Sum& sum = spill->at(j);
      sum.force -= f;
      sum.torque += torque_j[c];
    }
  }
  sink.contacts += b.count;
  b.clear();
}

// The ranges' j sides onto the particles [begin, end), in range order.
void ContactPhase::add_spills(ParticleStore& p, std::size_t begin, std::size_t end) const {
  halos_.add_to(p.contact_force.data(), p.torque.data(), begin, end);
}

void ContactPhase::add_contact_forces(ParticleStore& p, std::size_t begin, std::size_t end) {
  for (std::size_t i = begin; i < end; ++i) p.force[i] += p.contact_force[i];
}

void ContactPhase::count_contacts(ParticleStore& p, const NeighbourList& nl) const {
  const std::size_t n = p.size();
  std::fill(p.contacts.begin(), p.contacts.end(), 0u);
  if (nl.first.size() == n + 1 && nl.active.size() == nl.partner.size())
    for (std::size_t i = 0; i < n; ++i)
      for (std::uint32_t k = nl.first[i]; k < nl.first[i + 1]; ++k)
        if (nl.active[k]) { ++p.contacts[i]; ++p.contacts[nl.partner[k]]; }
  if (wall_list_.first.size() == n + 1)
    for (std::size_t i = 0; i < n; ++i)
      for (std::uint32_t k = wall_list_.first[i]; k < wall_list_.first[i + 1]; ++k)
        p.contacts[i] += wall_list_.active[k];
}


}  // namespace ovoid

namespace ovoid {

void ContactPhase::renumber_particles(const std::vector<std::uint32_t>& order) {
  halos_.invalidate();  // the halos are in the old indices
  wall_list_.renumber_particles(order);
  renumber(travel_, order);
}

void ContactPhase::save(std::ostream& out) const {
  wall_list_.save(out, nwalls_, width_);
  io::put(out, travel_);
}

void ContactPhase::load(std::istream& in) {
  wall_list_.load(in);
  io::get(in, travel_);
}

}  // namespace ovoid
