#include "sim/contact_phase.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

#include "ovoid/contact_geometry.hpp"
#include "sim/binary_io.hpp"
#include "sim/range_loop.hpp"
#include "sim/renumber.hpp"

namespace ovoid {

struct Touch {
  Vec3 normal, point;
  double overlap, r_star;
};

namespace {
// A contact's few doubles of history: a plain loop, no library call.
inline void copy_history(const double* from, double* to, int width) {
  for (int w = 0; w < width; ++w) to[w] = from[w];
}
}  // namespace

// Rare (the arrays only double): kept out of the pair loops.
[[gnu::noinline, gnu::cold]] void ContactPhase::Batch::grow(std::size_t entries, int width, bool shifted) {
  const std::size_t n = std::max<std::size_t>({64, 2 * i.size(), entries});
  for (auto* v : {&i, &j, &slot}) v->resize(n);
  for (auto* v : {&normal, &point, &force, &torque_i, &torque_j}) v->resize(n);
  if (shifted) shift.resize(n);
  overlap.resize(n); r_star.resize(n);
  history.resize(n * static_cast<std::size_t>(width));
}

// shift_b: j's periodic image shift, null when no axis is periodic.
inline void ContactPhase::Batch::put(std::size_t c, std::uint32_t a, std::uint32_t b, std::uint32_t where,
                                     const Touch& t, int width, const double* hist, const Vec3* shift_b) {
  i[c] = a; j[c] = b; slot[c] = where;
  if (shift_b) shift[c] = *shift_b;
  normal[c] = t.normal; point[c] = t.point;
  overlap[c] = t.overlap; r_star[c] = t.r_star;
  copy_history(hist, history.data() + c * static_cast<std::size_t>(width), width);
}

std::size_t ContactPhase::Batch::bytes() const {
  return (i.capacity() + j.capacity() + slot.capacity()) * sizeof(std::uint32_t) +
         (normal.capacity() + point.capacity() + shift.capacity() + force.capacity() + torque_i.capacity() +
          torque_j.capacity()) * sizeof(Vec3) +
         (overlap.capacity() + r_star.capacity() + history.capacity() + candidate_overlap.capacity()) *
             sizeof(double) +
         (candidate_owner.capacity() + touching.capacity()) * sizeof(std::uint32_t);
}

ContactBatch ContactPhase::Batch::view(bool is_wall) {
  ContactBatch v;
  v.count = count; v.is_wall = is_wall;
  v.i = i.data(); v.j = j.data(); v.normal = normal.data(); v.overlap = overlap.data();
  v.contact_point = point.data(); v.r_star = r_star.data(); v.history = history.data();
  v.shift_j = is_wall || shift.empty() ? nullptr : shift.data();
  v.force_on_i = force.data(); v.torque_on_i = torque_i.data(); v.torque_on_j = torque_j.data();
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
  for (const Spill& s : spill_) batches += s.bytes();
  return wall_list_.bytes() +
         travel_.capacity() * sizeof(double) + prepared_.capacity() * sizeof(geometry::PreparedEllipsoid) +
         batches;
}

namespace {
geometry::Ellipsoid body(const ParticleStore& p, std::size_t i, Vec3 shift) {
  const ParticleType& t = p.types[p.type[i]];
  return {p.position[i] + shift, p.orientation[i], t.a, t.b, t.c};
}
double smallest_semi_axis(const ParticleType& t) { return std::min({t.a, t.b, t.c}); }
}  // namespace

namespace {
// Perram-Wertheim: the bodies touch when both are scaled by mu = sqrt(F)
// about their centres. Scaling grows an ellipsoid by at least (mu - 1) times
// its smallest semi-axis in every direction, so the surfaces are at least
// (mu - 1)(c_A + c_B) apart. Until the two particles have together travelled
// (translation plus rotation sweep) that far, they cannot touch.
void remember_gap(NeighbourList& nl, std::uint32_t k, const geometry::ContactGeometry& g, const ParticleType& ti,
                  const ParticleType& tj, double travel) {
  const double mu = std::sqrt(std::max(g.contact_function, 0.0));
  const double gap = g.touching || mu <= 1 ? 0.0 : (mu - 1) * (smallest_semi_axis(ti) + smallest_semi_axis(tj));
  nl.gap[k] = std::nextafter(static_cast<float>(gap), 0.0f);  // never above the proven gap
  nl.travel_at_gap[k] = travel;
}
}  // namespace

// geometry::sphere_sphere inline, for the hot path of sphere scenes
// (d = x_j - x_i; coincident centres take +z as that function does).
inline void sphere_pair(Vec3 xi, double ri, Vec3 d, double rj, geometry::ContactGeometry& g) {
  const double dist = norm(d);
  g.overlap = ri + rj - dist;
  g.touching = g.overlap > 0;
  if (!g.touching) return;
  g.normal = dist > 0 ? (1 / dist) * d : Vec3{0, 0, 1};
  g.point = xi + (ri - 0.5 * g.overlap) * g.normal;
  g.r_star = ri * rj / (ri + rj);
}

// Travel and shape matrices of the particles [begin, end): once per particle
// and step, not once per pair; every thread's pairs read them. A sphere needs
// its matrices too, for its pairs with ellipsoids.
void ContactPhase::prepare_range(const ParticleStore& p, std::size_t begin, std::size_t end, double dt) {
  for (std::size_t i = begin; i < end; ++i) {
    const ParticleType& t = p.types[p.type[i]];
    travel_[i] += dt * (norm(p.velocity[i]) + norm(p.angular_velocity[i]) * t.bounding_radius);
    prepared_[i] = geometry::prepare(body(p, i, {}));
  }
}

void ContactPhase::pair_range(ParticleStore& p, NeighbourList& nl, std::size_t begin, std::size_t end,
                              Sink& sink, ContactStats& stats, double dt) {
  Batch& b = sink.batch;
  // The running maxima stay in registers, not in `stats` (a store and a load
  // per contact on the loop's critical path).
  double max_ratio = stats.max_overlap_ratio, max_overlap = stats.max_overlap;
  const double* inverse_smallest = inverse_smallest_.data();
  for (std::size_t i = begin; i < end; ++i) {
    if (b.count >= kChunk) flush(p, sink, dt);
    const std::uint32_t type_i = p.type[i];
    const ParticleType& ti = p.types[type_i];
    const Vec3 xi = p.position[i];
    for (std::uint32_t k = nl.first[i]; k < nl.first[i + 1]; ++k) {
      const std::uint32_t j = nl.partner[k];
      const std::uint32_t type_j = p.type[j];
      const ParticleType& tj = p.types[type_j];
      const Vec3 sh = nl.shift_of(k);
      const Vec3 d = p.position[j] + sh - xi;
      const double reach = ti.bounding_radius + tj.bounding_radius;
      geometry::ContactGeometry g;
      if (norm2(d) < reach * reach) {
        if (ti.is_sphere && tj.is_sphere) {
          sphere_pair(xi, ti.a, d, tj.a, g);
        } else if (nl.gap[k] > travel_[i] + travel_[j] - nl.travel_at_gap[k]) {
          // Still apart: they cannot have closed the last proven gap yet.
          g.touching = false;
        } else {
          g = geometry::ellipsoid_ellipsoid(prepared_[i], prepared_[j], nl.lambda[k], sh);
          nl.lambda[k] = g.lambda;
          if (!g.converged) ++stats.detection_failures;
          remember_gap(nl, k, g, ti, tj, travel_[i] + travel_[j]);
        }
      }
      double* hist = nl.history.data() + static_cast<std::size_t>(k) * width_;
      if (!g.touching) {
        if (nl.active[k]) { std::fill_n(hist, width_, 0.0); nl.active[k] = 0; }
        continue;
      }
      nl.active[k] = 1;
      max_ratio = std::max(max_ratio, g.overlap * std::max(inverse_smallest[type_i], inverse_smallest[type_j]));
      max_overlap = std::max(max_overlap, g.overlap);
      b.add(static_cast<std::uint32_t>(i), j, k, Touch{g.normal, g.point, g.overlap, g.r_star}, width_, hist,
            nl.shift.empty() ? nullptr : &nl.shift[k]);
    }
  }
  stats.max_overlap_ratio = max_ratio;
  stats.max_overlap = max_overlap;
}

// A scene of spheres only. About half of the candidate pairs touch: a branch
// on it, taken after a square root, stalls the processor on every
// mispredicted pair. So the overlaps of a block of candidates are computed
// first, in vector lanes; then the touching ones are picked by index
// (branch-free) and only they go to the chunk. Shifted: some axis is
// periodic. OneType: all spheres alike, so no per-particle type lookups.
template <bool Shifted, bool OneType>
void ContactPhase::sphere_pair_range(ParticleStore& p, NeighbourList& nl, std::size_t begin, std::size_t end,
                                     Sink& sink, ContactStats& stats, double dt) {
  Batch& b = sink.batch;
  double max_ratio = stats.max_overlap_ratio, max_overlap = stats.max_overlap;  // in registers
  const std::size_t types = p.types.size();
  const Vec3* x = p.position.data();
  const std::uint32_t* type = p.type.data();
  const double* radius = sphere_radius_.data();
  const auto type_of = [type](std::uint32_t particle) { return OneType ? 0u : type[particle]; };
  const auto width = static_cast<std::size_t>(width_);
  for (std::size_t i = begin; i < end;) {
    std::size_t last = i + 1;  // block [i, last): at most kChunk candidates, or one particle
    while (last < end && nl.first[last + 1] - nl.first[i] <= kChunk) ++last;
    const std::uint32_t k0 = nl.first[i];
    const std::size_t m = nl.first[last] - k0;
    if (b.count + m > kChunk) flush(p, sink, dt);
    b.reserve(b.count + m, width_, Shifted);
    if (b.candidate_owner.size() < m) {
      b.candidate_owner.resize(m); b.touching.resize(m); b.candidate_overlap.resize(m);
    }
    std::uint32_t* owner = b.candidate_owner.data();
    for (std::size_t o = i; o < last; ++o)
      for (std::uint32_t k = nl.first[o]; k < nl.first[o + 1]; ++k) owner[k - k0] = static_cast<std::uint32_t>(o);
    double* overlap = b.candidate_overlap.data();
    const std::uint32_t* partner = nl.partner.data() + k0;
    const Vec3* shift = Shifted ? nl.shift.data() + k0 : nullptr;
    #pragma GCC ivdep
    for (std::size_t q = 0; q < m; ++q) {
      const std::uint32_t a = owner[q], j = partner[q];
      // component by component: the vectoriser does not gather whole structs
      Vec3 d{x[j].x - x[a].x, x[j].y - x[a].y, x[j].z - x[a].z};
      if constexpr (Shifted) d += Vec3{shift[q].x, shift[q].y, shift[q].z};
      overlap[q] = radius[type_of(a)] + radius[type_of(j)] - std::sqrt(norm2(d));
    }
    std::size_t touched = 0;
    std::uint8_t* active = nl.active.data() + k0;
    double* history = nl.history.data() + k0 * width;
    for (std::size_t q = 0; q < m; ++q) {
      const unsigned touches = overlap[q] > 0;
      // A parted pair forgets its history: rare, so this branch is predicted.
      if (active[q] & (touches ^ 1u)) std::fill_n(history + q * width, width, 0.0);
      active[q] = static_cast<std::uint8_t>(touches);
      b.touching[touched] = static_cast<std::uint32_t>(q);
      touched += touches;
    }
    for (std::size_t c = 0; c < touched; ++c) {
      const std::uint32_t q = b.touching[c], a = owner[q], j = partner[q], k = k0 + q;
      const std::uint32_t ta = type_of(a), tj = type_of(j);
      Vec3 d = x[j] - x[a];
      if constexpr (Shifted) d += shift[q];
      Touch t;
      t.overlap = overlap[q];
      const double dist = radius[ta] + radius[tj] - t.overlap;
      // coincident centres take +z, as geometry::sphere_sphere does
      t.normal = dist > 0 ? (1 / std::max(dist, std::numeric_limits<double>::min())) * d : Vec3{0, 0, 1};
      t.point = x[a] + (radius[ta] - 0.5 * t.overlap) * t.normal;
      t.r_star = sphere_r_star_[ta * types + tj];
      b.put(b.count + c, a, j, k, t, width_, history + q * width, Shifted ? shift + q : nullptr);
      max_ratio = std::max(max_ratio, t.overlap * std::max(inverse_smallest_[ta], inverse_smallest_[tj]));
      max_overlap = std::max(max_overlap, t.overlap);
    }
    b.count += touched;
    i = last;
  }
  stats.max_overlap_ratio = max_ratio;
  stats.max_overlap = max_overlap;
}

void ContactPhase::sphere_pairs(ParticleStore& p, NeighbourList& nl, std::size_t begin, std::size_t end, Sink& sink,
                                ContactStats& stats, double dt) {
  const bool shifted = !nl.shift.empty(), one_type = p.types.size() == 1;
  if (shifted) {
    if (one_type) sphere_pair_range<true, true>(p, nl, begin, end, sink, stats, dt);
    else sphere_pair_range<true, false>(p, nl, begin, end, sink, stats, dt);
  } else {
    if (one_type) sphere_pair_range<false, true>(p, nl, begin, end, sink, stats, dt);
    else sphere_pair_range<false, false>(p, nl, begin, end, sink, stats, dt);
  }
}

// Per-type tables of this step; true when some type is not a sphere.
bool ContactPhase::tabulate_types(const ParticleStore& p) {
  bool ellipsoids = false;
  inverse_smallest_.clear();
  sphere_r_star_.clear();
  sphere_radius_.clear();
  for (const auto& t : p.types) {
    ellipsoids = ellipsoids || !t.is_sphere;
    inverse_smallest_.push_back(1 / smallest_semi_axis(t));
    sphere_radius_.push_back(t.a);
    for (const auto& u : p.types) sphere_r_star_.push_back(t.a * u.a / (t.a + u.a));
  }
  return ellipsoids;
}

// This range's spill: the j sides of its pairs outside it. Empty after add_spills.
ContactPhase::Spill* ContactPhase::spill_for(int range, std::size_t n) {
  Spill& spill = spill_[static_cast<std::size_t>(range)];
  if (spill.slot.size() != n) spill.slot.assign(n, Spill::kNone);
  spill.held.clear();
  spill.entry.clear();
  return &spill;
}

void ContactPhase::run(ParticleStore& p, NeighbourList& nl, const Box& box, const ThreadRanges& ranges, double dt,
                       ContactStats& stats) {
  stats.max_overlap_ratio = 0;
  stats.max_overlap = 0;
  model_->begin_step(ContactContext{&p, dt});
  const std::size_t n = p.size();
  const bool ellipsoids = tabulate_types(p);
  prepared_.resize(ellipsoids ? n : 0);
  if (ellipsoids) travel_.resize(n, 0.0);  // a size change comes with a list rebuild, which resets the gaps
  wall_list_.update(p, box, nl.skin, nl.builds, width_);
  const int count = ranges.count();
  const auto slots = static_cast<std::size_t>(count);
  if (batch_.size() < slots) batch_.resize(slots);
  if (count > 1 && spill_.size() < slots) spill_.resize(slots);
  std::vector<ContactStats> part(slots);
  std::vector<std::uint64_t> pair_contacts(slots, 0), wall_contacts(slots, 0);
  // Each range is swept chunk by chunk, pairs then walls; its particles' i
  // sides are its own, and j sides outside it go to its spill (with several
  // ranges), added after all ranges are done.
  const auto prepare = [&](int, std::size_t begin, std::size_t end) { prepare_range(p, begin, end, dt); };
  const auto sweep = [&](int r, std::size_t begin, std::size_t end) {
    const auto k = static_cast<std::size_t>(r);
    ContactStats local;  // on this thread's stack: part[] share cache lines
    Sink pairs{batch_[k], count > 1 ? spill_for(r, n) : nullptr, nl.history.data(), false, begin, end};
    pairs.batch.clear();
    if (ellipsoids) pair_range(p, nl, begin, end, pairs, local, dt);
    else sphere_pairs(p, nl, begin, end, pairs, local, dt);
    flush(p, pairs, dt);
    Sink walls{batch_[k], nullptr, wall_list_.history.data(), true, begin, end};
    wall_range(p, box, begin, end, walls, local, dt);
    flush(p, walls, dt);
    part[k] = local;
    pair_contacts[k] = pairs.contacts;
    wall_contacts[k] = walls.contacts;
  };
  // The sweeps sum contact forces into contact_force alone (one stream of
  // read-modify-writes, not two); the total force takes them here.
  const auto add = [&](int, std::size_t begin, std::size_t end) {
    if (count > 1) add_spills(p, begin, end, count);
    for (std::size_t i = begin; i < end; ++i) p.force[i] += p.contact_force[i];
  };
  if (ellipsoids) for_each_range(ranges, prepare, sweep, add);
  else for_each_range(ranges, sweep, add);
  stats.pair_contacts = stats.wall_contacts = 0;
  for (std::size_t k = 0; k < slots; ++k) {
    stats.detection_failures += part[k].detection_failures;
    stats.max_overlap_ratio = std::max(stats.max_overlap_ratio, part[k].max_overlap_ratio);
    stats.max_overlap = std::max(stats.max_overlap, part[k].max_overlap);
    stats.pair_contacts += pair_contacts[k];
    stats.wall_contacts += wall_contacts[k];
  }
}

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
      const double gap = dot(p.position[i] - wall.point, wall.normal);
      geometry::ContactGeometry g;
      if (gap < t.bounding_radius) {
        if (t.is_sphere) {
          g.overlap = t.a - gap;
          g.touching = g.overlap > 0;
          g.normal = -wall.normal;
          g.point = p.position[i] - (gap + 0.5 * g.overlap) * wall.normal;
          g.r_star = t.a;
        } else {
          g = geometry::ellipsoid_plane(body(p, i, {}), wall.point, wall.normal);
        }
      }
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

// The model computes one thread's chunk; its history goes home and its
// forces onto the particles. The i sides are in this thread's range (no other
// thread writes them); the j sides may be anywhere, so with several threads
// those outside the range go to this thread's spill. Each particle's sum runs
// in the same order in every run with the same thread count.
void ContactPhase::flush(ParticleStore& p, Sink& sink, double dt) {
  Batch& b = sink.batch;
  if (b.count == 0) return;
  model_->compute(ContactContext{&p, dt}, b.view(sink.is_wall));
  // One pass: each contact's history home, its i side, then its j side
  // (directly, or through the spill when j is outside this range).
  const bool pairs = !sink.is_wall;
  Spill* spill = sink.spill;
  for (std::size_t c = 0; c < b.count; ++c) {
    copy_history(b.history.data() + c * width_, sink.home + static_cast<std::size_t>(b.slot[c]) * width_, width_);
    const std::uint32_t i = b.i[c];
    const Vec3 f = b.force[c];
    p.contact_force[i] += f;
    p.torque[i] += b.torque_i[c];
    ++p.contacts[i];
    if (!pairs) continue;
    const std::uint32_t j = b.j[c];
    if (!spill || (j >= sink.begin && j < sink.end)) {
      p.contact_force[j] -= f;
      p.torque[j] += b.torque_j[c];
      ++p.contacts[j];
    } else {
      Spill::Entry& entry = spill->at(j);
      entry.force -= f;
      entry.torque += b.torque_j[c];
      ++entry.contacts;
    }
  }
  sink.contacts += b.count;
  b.clear();
}

// The ranges' j sides onto the particles [begin, end), in range order. Only
// the particles a spill holds are visited: with the particles in Morton
// order, few of a range's pairs reach outside it, and nothing else of the
// other thread's spill needs to cross between the cores.
void ContactPhase::add_spills(ParticleStore& p, std::size_t begin, std::size_t end, int count) {
  for (int r = 0; r < count; ++r) {
    Spill& s = spill_[static_cast<std::size_t>(r)];
    for (std::size_t k = 0; k < s.held.size(); ++k) {
      const std::uint32_t j = s.held[k];
      if (j < begin || j >= end) continue;
      const Spill::Entry& e = s.entry[k];
      p.contact_force[j] += e.force;
      p.torque[j] += e.torque;
      p.contacts[j] += e.contacts;
      s.slot[j] = Spill::kNone;
    }
  }
}

std::size_t ContactPhase::Spill::bytes() const {
  return (slot.capacity() + held.capacity()) * sizeof(std::uint32_t) + entry.capacity() * sizeof(Entry);
}

}  // namespace ovoid

namespace ovoid {

void ContactPhase::renumber_particles(const std::vector<std::uint32_t>& order) {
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
