#include "sim/contact_phase.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

#include <omp.h>

#include "ovoid/contact_geometry.hpp"
#include "sim/binary_io.hpp"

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

void ContactPhase::update_travel(const ParticleStore& p, double dt) {
  const std::size_t n = p.size();
  travel_.resize(n, 0.0);  // a size change comes with a list rebuild, which resets the gaps
  #pragma omp parallel for schedule(static)
  for (std::size_t i = 0; i < n; ++i)
    travel_[i] += dt * (norm(p.velocity[i]) + norm(p.angular_velocity[i]) * p.types[p.type[i]].bounding_radius);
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
// (branch-free) and only they go to the chunk.
void ContactPhase::sphere_pair_range(ParticleStore& p, NeighbourList& nl, std::size_t begin, std::size_t end,
                                     Sink& sink, ContactStats& stats, double dt) {
  Batch& b = sink.batch;
  double max_ratio = stats.max_overlap_ratio, max_overlap = stats.max_overlap;  // in registers
  const bool shifted = !nl.shift.empty();
  const std::size_t types = p.types.size();
  const Vec3* x = p.position.data();
  const std::uint32_t* type = p.type.data();
  const double* radius = sphere_radius_.data();
  for (std::size_t i = begin; i < end;) {
    std::size_t last = i + 1;  // block [i, last): at most kChunk candidates, or one particle
    while (last < end && nl.first[last + 1] - nl.first[i] <= kChunk) ++last;
    const std::uint32_t k0 = nl.first[i];
    const std::size_t m = nl.first[last] - k0;
    if (b.count + m > kChunk) flush(p, sink, dt);
    b.reserve(b.count + m, width_, shifted);
    if (b.candidate_owner.size() < m) {
      b.candidate_owner.resize(m); b.touching.resize(m); b.candidate_overlap.resize(m);
    }
    std::uint32_t* owner = b.candidate_owner.data();
    for (std::size_t o = i; o < last; ++o)
      for (std::uint32_t k = nl.first[o]; k < nl.first[o + 1]; ++k) owner[k - k0] = static_cast<std::uint32_t>(o);
    double* overlap = b.candidate_overlap.data();
    const std::uint32_t* partner = nl.partner.data() + k0;
    const Vec3* shift = shifted ? nl.shift.data() + k0 : nullptr;
    #pragma omp simd
    for (std::size_t q = 0; q < m; ++q) {
      const std::uint32_t a = owner[q], j = partner[q];
      const Vec3 d = x[j] + (shifted ? shift[q] : Vec3{}) - x[a];
      overlap[q] = radius[type[a]] + radius[type[j]] - std::sqrt(norm2(d));
    }
    std::size_t touched = 0;
    for (std::size_t q = 0; q < m; ++q) {
      const bool touches = overlap[q] > 0;
      double* hist = nl.history.data() + (k0 + q) * static_cast<std::size_t>(width_);
      for (int w = 0; w < width_; ++w) hist[w] = touches ? hist[w] : 0.0;  // a parted pair forgets
      nl.active[k0 + q] = touches;
      b.touching[touched] = static_cast<std::uint32_t>(q);
      touched += touches;
    }
    for (std::size_t c = 0; c < touched; ++c) {
      const std::uint32_t q = b.touching[c], a = owner[q], j = partner[q], k = k0 + q;
      const std::uint32_t ta = type[a], tj = type[j];
      const Vec3 d = x[j] + (shifted ? shift[q] : Vec3{}) - x[a];
      Touch t;
      t.overlap = overlap[q];
      const double dist = radius[ta] + radius[tj] - t.overlap;
      // coincident centres take +z, as geometry::sphere_sphere does
      t.normal = dist > 0 ? (1 / std::max(dist, std::numeric_limits<double>::min())) * d : Vec3{0, 0, 1};
      t.point = x[a] + (radius[ta] - 0.5 * t.overlap) * t.normal;
      t.r_star = sphere_r_star_[ta * types + tj];
      b.put(b.count + c, a, j, k, t, width_, nl.history.data() + static_cast<std::size_t>(k) * width_,
            shifted ? shift + q : nullptr);
      max_ratio = std::max(max_ratio, t.overlap * std::max(inverse_smallest_[ta], inverse_smallest_[tj]));
      max_overlap = std::max(max_overlap, t.overlap);
    }
    b.count += touched;
    i = last;
  }
  stats.max_overlap_ratio = max_ratio;
  stats.max_overlap = max_overlap;
}

template <class RangeFn>
std::uint64_t ContactPhase::sweep(ParticleStore& p, std::size_t n, const std::uint32_t* work_prefix, bool is_wall,
                                  double* home, double dt, ContactStats& stats, RangeFn&& range) {
  // Each thread sweeps its own contiguous range of particles, chunk by
  // chunk. The ranges are cut at equal shares of work_prefix (the neighbour
  // list's first[]: a half list by index gives low indices most of the
  // pairs), or of particles if null.
  const int threads = omp_get_max_threads();
  if (static_cast<int>(batch_.size()) < threads) batch_.resize(static_cast<std::size_t>(threads));
  const bool spills = !is_wall && threads > 1;
  if (spills && static_cast<int>(spill_.size()) < threads) spill_.resize(static_cast<std::size_t>(threads));
  std::vector<ContactStats> part(static_cast<std::size_t>(threads));
  std::vector<std::uint64_t> contacts(static_cast<std::size_t>(threads), 0);
  int used = 1;
  #pragma omp parallel num_threads(threads)
  {
    const int t = omp_get_thread_num(), nt = omp_get_num_threads();
    if (t == 0) used = nt;  // the runtime may give fewer threads than asked
    auto cut = [&](int k) -> std::size_t {
      if (k == nt) return n;
      if (!work_prefix) return n * static_cast<std::size_t>(k) / static_cast<std::size_t>(nt);
      const std::uint64_t share = static_cast<std::uint64_t>(work_prefix[n]) * static_cast<std::uint64_t>(k) /
                                  static_cast<std::uint64_t>(nt);
      return static_cast<std::size_t>(std::lower_bound(work_prefix, work_prefix + n, share) - work_prefix);
    };
    const std::size_t begin = cut(t), end = cut(t + 1);
    Spill* spill = nullptr;
    if (spills && nt > 1) {
      spill = &spill_[static_cast<std::size_t>(t)];
      if (spill->first != end || spill->force.size() != n - end) {  // all zero after add_spills
        spill->first = end;
        spill->force.assign(n - end, Vec3{});
        spill->torque.assign(n - end, Vec3{});
        spill->contacts.assign(n - end, 0);
      }
    }
    Sink sink{batch_[static_cast<std::size_t>(t)], spill, home, is_wall};
    sink.batch.clear();
    ContactStats local;  // on this thread's stack: part[] share cache lines
    range(begin, end, sink, local);
    flush(p, sink, dt);
    part[static_cast<std::size_t>(t)] = local;
    contacts[static_cast<std::size_t>(t)] = sink.contacts;
  }
  if (spills && used > 1) add_spills(p, used);
  std::uint64_t total = 0;
  for (int t = 0; t < used; ++t) {
    const ContactStats& st = part[static_cast<std::size_t>(t)];
    stats.detection_failures += st.detection_failures;
    stats.max_overlap_ratio = std::max(stats.max_overlap_ratio, st.max_overlap_ratio);
    stats.max_overlap = std::max(stats.max_overlap, st.max_overlap);
    total += contacts[static_cast<std::size_t>(t)];
  }
  return total;
}

void ContactPhase::pairs(ParticleStore& p, NeighbourList& nl, double dt, ContactStats& stats) {
  const std::size_t n = p.size();
  // Shape matrices once per particle and step, not once per pair (a scene of
  // spheres needs none).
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
  prepared_.resize(ellipsoids ? n : 0);
  if (ellipsoids) {  // travel: for the proven-gap skip of ellipsoid pairs only
    update_travel(p, dt);
    #pragma omp parallel for schedule(static)
    for (std::size_t i = 0; i < n; ++i)
      if (!p.types[p.type[i]].is_sphere) prepared_[i] = geometry::prepare(body(p, i, {}));
  }
  stats.pair_contacts = sweep(p, n, nl.first.data(), false, nl.history.data(), dt, stats,
                              [&](std::size_t b, std::size_t e, Sink& sink, ContactStats& st) {
                                if (ellipsoids) pair_range(p, nl, b, e, sink, st, dt);
                                else sphere_pair_range(p, nl, b, e, sink, st, dt);
                              });
}

void ContactPhase::walls(ParticleStore& p, const Box& box, const NeighbourList& nl, double dt, ContactStats& stats) {
  wall_list_.update(p, box, nl.skin, nl.builds, width_);
  stats.wall_contacts = sweep(p, p.size(), wall_list_.first.data(), true, wall_list_.history.data(), dt, stats,
                              [&](std::size_t b, std::size_t e, Sink& sink, ContactStats& st) {
                                wall_range(p, box, b, e, sink, st, dt);
                              });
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
// they go to this thread's spill. Each particle's sum runs in the same order
// in every run with the same thread count.
void ContactPhase::flush(ParticleStore& p, Sink& sink, double dt) {
  Batch& b = sink.batch;
  if (b.count == 0) return;
  model_->compute(ContactContext{&p, dt}, b.view(sink.is_wall));
  for (std::size_t c = 0; c < b.count; ++c)
    copy_history(b.history.data() + c * width_, sink.home + static_cast<std::size_t>(b.slot[c]) * width_, width_);
  for (std::size_t c = 0; c < b.count; ++c) {
    const std::uint32_t i = b.i[c];
    p.force[i] += b.force[c];
    p.contact_force[i] += b.force[c];
    p.torque[i] += b.torque_i[c];
    ++p.contacts[i];
  }
  if (!sink.is_wall) {
    Spill* spill = sink.spill;
    const std::size_t beyond = spill ? spill->first : p.size();  // j from here on: spill
    for (std::size_t c = 0; c < b.count; ++c) {
      const std::uint32_t j = b.j[c];
      if (j < beyond) {
        p.force[j] -= b.force[c];
        p.contact_force[j] -= b.force[c];
        p.torque[j] += b.torque_j[c];
        ++p.contacts[j];
      } else {
        const std::size_t k = j - beyond;
        spill->force[k] -= b.force[c];
        spill->torque[k] += b.torque_j[c];
        ++spill->contacts[k];
      }
    }
  }
  sink.contacts += b.count;
  b.clear();
}

// The threads' j sides onto the particles, in thread order; the spills are
// left zero for the next step.
void ContactPhase::add_spills(ParticleStore& p, int used) {
  const long n = static_cast<long>(p.size());
  #pragma omp parallel for schedule(static)
  for (long jj = 0; jj < n; ++jj) {
    const std::size_t j = static_cast<std::size_t>(jj);
    for (int t = 0; t < used; ++t) {
      Spill& s = spill_[static_cast<std::size_t>(t)];
      if (j < s.first || s.force.empty()) continue;
      const std::size_t k = j - s.first;
      p.force[j] += s.force[k];
      p.contact_force[j] += s.force[k];
      p.torque[j] += s.torque[k];
      p.contacts[j] += s.contacts[k];
      s.force[k] = Vec3{};
      s.torque[k] = Vec3{};
      s.contacts[k] = 0;
    }
  }
}

std::size_t ContactPhase::Spill::bytes() const {
  return (force.capacity() + torque.capacity()) * sizeof(Vec3) + contacts.capacity() * sizeof(std::uint32_t);
}

void ContactPhase::run(ParticleStore& p, NeighbourList& nl, const Box& box, double dt,
                       ContactStats& stats) {
  stats.max_overlap_ratio = 0;
  stats.max_overlap = 0;
  model_->begin_step(ContactContext{&p, dt});
  pairs(p, nl, dt, stats);
  walls(p, box, nl, dt, stats);
}

}  // namespace ovoid

namespace ovoid {

void ContactPhase::save(std::ostream& out) const {
  wall_list_.save(out, nwalls_, width_);
  io::put(out, travel_);
}

void ContactPhase::load(std::istream& in) {
  wall_list_.load(in);
  io::get(in, travel_);
}

}  // namespace ovoid
