#include "sim/contact_phase.hpp"

#include <algorithm>
#include <cmath>

#include <omp.h>

#include "ovoid/contact_geometry.hpp"
#include "sim/binary_io.hpp"

namespace ovoid {

struct Touch {
  Vec3 normal, point;
  double overlap, r_star;
};

void ContactPhase::Batch::clear() {
  i.clear(); j.clear(); slot.clear(); normal.clear(); point.clear(); shift.clear();
  overlap.clear(); r_star.clear(); history.clear();
}

void ContactPhase::Batch::add(std::uint32_t a, std::uint32_t b, std::uint32_t where, const Touch& t,
                              int width, const double* hist, Vec3 shift_b) {
  i.push_back(a); j.push_back(b); slot.push_back(where);
  shift.push_back(shift_b);
  normal.push_back(t.normal); point.push_back(t.point);
  overlap.push_back(t.overlap); r_star.push_back(t.r_star);
  history.insert(history.end(), hist, hist + width);
}

std::size_t ContactPhase::Batches::count() const {
  std::size_t n = 0;
  for (int t = 0; t < used; ++t) n += part[static_cast<std::size_t>(t)].i.size();
  return n;
}

ContactBatch ContactPhase::Batch::view(bool is_wall) {
  const std::size_t n = i.size();
  force.resize(n); torque_i.resize(n); torque_j.resize(n);
  ContactBatch v;
  v.count = n; v.is_wall = is_wall;
  v.i = i.data(); v.j = j.data(); v.normal = normal.data(); v.overlap = overlap.data();
  v.contact_point = point.data(); v.r_star = r_star.data(); v.history = history.data();
  v.shift_j = is_wall ? nullptr : shift.data();
  v.force_on_i = force.data(); v.torque_on_i = torque_i.data(); v.torque_on_j = torque_j.data();
  return v;
}

void ContactPhase::configure(ContactModel* model, std::size_t walls) {
  model_ = model;
  width_ = model ? model->history_width() : 0;
  nwalls_ = walls;
}

std::size_t ContactPhase::bytes() const {
  return wall_history.capacity() * sizeof(double) + wall_active.capacity() +
         travel_.capacity() * sizeof(double) + prepared_.capacity() * sizeof(geometry::PreparedEllipsoid);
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
  g.normal = dist > 0 ? d / dist : Vec3{0, 0, 1};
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
                              Batch& b, ContactStats& stats) {
  for (std::size_t i = begin; i < end; ++i) {
    const ParticleType& ti = p.types[p.type[i]];
    for (std::uint32_t k = nl.first[i]; k < nl.first[i + 1]; ++k) {
      const std::uint32_t j = nl.partner[k];
      const ParticleType& tj = p.types[p.type[j]];
      const Vec3 sh = nl.shift_of(k);
      const Vec3 xj = p.position[j] + sh;
      const Vec3 d = xj - p.position[i];
      const double reach = ti.bounding_radius + tj.bounding_radius;
      geometry::ContactGeometry g;
      if (norm2(d) < reach * reach) {
        if (ti.is_sphere && tj.is_sphere) {
          sphere_pair(p.position[i], ti.a, d, tj.a, g);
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
      const double ratio = g.overlap / std::min(smallest_semi_axis(ti), smallest_semi_axis(tj));
      stats.max_overlap_ratio = std::max(stats.max_overlap_ratio, ratio);
      stats.max_overlap = std::max(stats.max_overlap, g.overlap);
      b.add(static_cast<std::uint32_t>(i), j, k, Touch{g.normal, g.point, g.overlap, g.r_star}, width_, hist, sh);
    }
  }
}

template <class RangeFn>
void ContactPhase::detect(std::size_t n, const std::uint32_t* work_prefix, Batches& out, ContactStats& stats,
                          RangeFn&& range) {
  // Each thread detects over its own contiguous range of particles into its
  // own batch; the batches go to the model in thread order, so the contact
  // order (and the result) does not depend on where the ranges are cut. They
  // are cut at equal shares of work_prefix (the neighbour list's first[]: a
  // half list by index gives low indices most of the pairs), or of particles
  // if null.
  const int threads = omp_get_max_threads();
  if (static_cast<int>(out.part.size()) < threads) out.part.resize(static_cast<std::size_t>(threads));
  std::vector<ContactStats> part(static_cast<std::size_t>(threads));
  int used = 1;
  #pragma omp parallel num_threads(threads)
  {
    const int t = omp_get_thread_num(), nt = omp_get_num_threads();
    if (t == 0) used = nt;  // the runtime may give fewer threads than asked
    Batch& mine = out.part[static_cast<std::size_t>(t)];
    mine.clear();
    ContactStats local;  // on this thread's stack: part[] share cache lines
    auto cut = [&](int k) -> std::size_t {
      if (k == nt) return n;
      if (!work_prefix) return n * static_cast<std::size_t>(k) / static_cast<std::size_t>(nt);
      const std::uint64_t share = static_cast<std::uint64_t>(work_prefix[n]) * static_cast<std::uint64_t>(k) /
                                  static_cast<std::uint64_t>(nt);
      return static_cast<std::size_t>(std::lower_bound(work_prefix, work_prefix + n, share) - work_prefix);
    };
    range(cut(t), cut(t + 1), mine, local);
    part[static_cast<std::size_t>(t)] = local;
  }
  out.used = used;
  for (int t = 0; t < used; ++t) {
    const ContactStats& st = part[static_cast<std::size_t>(t)];
    stats.detection_failures += st.detection_failures;
    stats.max_overlap_ratio = std::max(stats.max_overlap_ratio, st.max_overlap_ratio);
    stats.max_overlap = std::max(stats.max_overlap, st.max_overlap);
  }
}

void ContactPhase::pairs(ParticleStore& p, NeighbourList& nl, ContactStats& stats) {
  const std::size_t n = p.size();
  // Shape matrices once per particle and step, not once per pair (a scene of
  // spheres needs none).
  bool ellipsoids = false;
  for (const auto& t : p.types) ellipsoids = ellipsoids || !t.is_sphere;
  prepared_.resize(ellipsoids ? n : 0);
  if (ellipsoids) {
    #pragma omp parallel for schedule(static)
    for (std::size_t i = 0; i < n; ++i)
      if (!p.types[p.type[i]].is_sphere) prepared_[i] = geometry::prepare(body(p, i, {}));
  }
  detect(n, nl.first.data(), pair_batches_, stats, [&](std::size_t b, std::size_t e, Batch& batch, ContactStats& st) {
    pair_range(p, nl, b, e, batch, st);
  });
}

void ContactPhase::walls(ParticleStore& p, const Box& box, ContactStats& stats) {
  const std::size_t n = p.size();
  // New particles come last: resizing keeps every existing wall contact's history.
  wall_history.resize(n * nwalls_ * width_, 0.0);
  wall_active.resize(n * nwalls_, 0);
  detect(n, nullptr, wall_batches_, stats, [&](std::size_t b, std::size_t e, Batch& batch, ContactStats& st) {
    wall_range(p, box, b, e, batch, st);
  });
}

void ContactPhase::wall_range(ParticleStore& p, const Box& box, std::size_t begin, std::size_t end, Batch& b,
                              ContactStats& stats) {
  for (std::size_t i = begin; i < end; ++i) {
    const ParticleType& t = p.types[p.type[i]];
    for (std::size_t w = 0; w < nwalls_; ++w) {
      const Wall& wall = box.walls[w];
      const std::size_t slot = i * nwalls_ + w;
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
      double* hist = wall_history.data() + slot * width_;
      if (!g.touching) {
        if (wall_active[slot]) { std::fill_n(hist, width_, 0.0); wall_active[slot] = 0; }
        continue;
      }
      wall_active[slot] = 1;
      stats.max_overlap_ratio = std::max(stats.max_overlap_ratio, g.overlap / smallest_semi_axis(t));
      stats.max_overlap = std::max(stats.max_overlap, g.overlap);
      b.add(static_cast<std::uint32_t>(i), static_cast<std::uint32_t>(w), static_cast<std::uint32_t>(slot),
            Touch{g.normal, g.point, g.overlap, g.r_star}, width_, hist);
    }
  }
}

// Forces and torques onto the particles. Contacts in a part come in order of
// i and parts cover disjoint ranges of i, so the i sides of all parts are
// added in parallel; the j sides (any index above i) then one part after
// the other. Each particle's sum runs in the same order for any thread count.
void ContactPhase::scatter(ParticleStore& p, const Batches& all, bool is_wall) {
  #pragma omp parallel for schedule(static, 1)
  for (int t = 0; t < all.used; ++t) {
    const Batch& b = all.part[static_cast<std::size_t>(t)];
    for (std::size_t c = 0; c < b.i.size(); ++c) {
      const std::uint32_t i = b.i[c];
      p.force[i] += b.force[c];
      p.contact_force[i] += b.force[c];
      p.torque[i] += b.torque_i[c];
      ++p.contacts[i];
    }
  }
  if (is_wall) return;
  for (int t = 0; t < all.used; ++t) {
    const Batch& b = all.part[static_cast<std::size_t>(t)];
    for (std::size_t c = 0; c < b.i.size(); ++c) {
      const std::uint32_t j = b.j[c];
      p.force[j] -= b.force[c];
      p.contact_force[j] -= b.force[c];
      p.torque[j] += b.torque_j[c];
      ++p.contacts[j];
    }
  }
}

void ContactPhase::run(ParticleStore& p, NeighbourList& nl, const Box& box, double dt,
                       ContactStats& stats) {
  stats.max_overlap_ratio = 0;
  stats.max_overlap = 0;
  update_travel(p, dt);
  pairs(p, nl, stats);
  walls(p, box, stats);
  ContactContext ctx{&p, dt};
  for (bool is_wall : {false, true}) {
    Batches& all = is_wall ? wall_batches_ : pair_batches_;
    double* home = is_wall ? wall_history.data() : nl.history.data();  // where history lives between steps
    for (int t = 0; t < all.used; ++t) {
      Batch& b = all.part[static_cast<std::size_t>(t)];
      if (!b.i.empty()) model_->compute(ctx, b.view(is_wall));
    }
    #pragma omp parallel for schedule(static, 1)
    for (int t = 0; t < all.used; ++t) {  // distinct slots: no two parts write the same
      const Batch& b = all.part[static_cast<std::size_t>(t)];
      for (std::size_t c = 0; c < b.i.size(); ++c)
        std::copy_n(b.history.data() + c * width_, width_, home + static_cast<std::size_t>(b.slot[c]) * width_);
    }
    scatter(p, all, is_wall);
  }
  stats.pair_contacts = pair_batches_.count();
  stats.wall_contacts = wall_batches_.count();
}

}  // namespace ovoid

namespace ovoid {

void ContactPhase::save(std::ostream& out) const {
  io::put(out, wall_history); io::put(out, wall_active); io::put(out, travel_);
}

void ContactPhase::load(std::istream& in) {
  io::get(in, wall_history); io::get(in, wall_active); io::get(in, travel_);
}

}  // namespace ovoid
