// The contact phase's pair sweeps: one range of particles, block by
// block of candidate pairs. A first pass over a block runs in vector lanes and
// picks the candidates worth the geometry (spheres: those that touch;
// ellipsoids: those within reach of their bounding spheres and not proven
// apart); only those take the per-pair work. A branch per candidate on either
// test would be mispredicted about every other pair.
#include <algorithm>
#include <cmath>
#include <limits>

#include "ovoid/contact_geometry.hpp"
#include "sim/contact_phase.hpp"

namespace ovoid {

using contact_detail::body;
using contact_detail::smallest_semi_axis;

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

// geometry::sphere_sphere inline (d = x_j - x_i; coincident centres take +z
// as that function does).
inline geometry::ContactGeometry sphere_pair(Vec3 xi, double ri, Vec3 d, double rj) {
  geometry::ContactGeometry g;
  const double dist = norm(d);
  g.overlap = ri + rj - dist;
  g.touching = g.overlap > 0;
  if (!g.touching) return g;
  g.normal = dist > 0 ? (1 / dist) * d : Vec3{0, 0, 1};
  g.point = xi + (ri - 0.5 * g.overlap) * g.normal;
  g.r_star = ri * rj / (ri + rj);
  return g;
}

// x_j - x_a (+ the periodic shift), component by component: the vectoriser
// does not gather whole structs.
template <bool Shifted>
inline Vec3 separation(const Vec3* x, std::uint32_t a, std::uint32_t j, const Vec3* shift, std::size_t q) {
  Vec3 d{x[j].x - x[a].x, x[j].y - x[a].y, x[j].z - x[a].z};
  if constexpr (Shifted) d += Vec3{shift[q].x, shift[q].y, shift[q].z};
  return d;
}

inline Vec3 load_vec3(const Vec3* v) { return {v->x, v->y, v->z}; }
// std::max by value: its references take the operands' addresses, which keeps
// an omp simd loop out of the vector lanes.
inline double larger(double a, double b) { return a < b ? b : a; }

// A candidate the first pass left out: a pair that was touching forgets its
// history. Rare, so this branch is predicted.
inline void forget_if_parted(NeighbourList& nl, std::size_t k, bool touches, int width) {
  if (nl.active[k] & static_cast<std::uint8_t>(!touches))
    std::fill_n(nl.history.data() + k * static_cast<std::size_t>(width), width, 0.0);
  nl.active[k] = touches;
}
}  // namespace

// Travel and shape matrices of the particles [begin, end): once per particle
// and step, not once per pair; every range's pairs read them. A sphere needs
// its matrices too, for its pairs with ellipsoids.
void ContactPhase::prepare_range(const ParticleStore& p, std::size_t begin, std::size_t end, double dt) {
  for (std::size_t i = begin; i < end; ++i) {
    const ParticleType& t = p.types[p.type[i]];
    travel_[i] += dt * (norm(p.velocity[i]) + norm(p.angular_velocity[i]) * t.bounding_radius);
    prepared_[i] = geometry::prepare(body(p, i, {}));
  }
}

// The block of particles [i, last) whose candidates (at most kChunk, or one
// particle's) are swept together; fills b.candidate_owner with each
// candidate's i. Returns last.
std::size_t ContactPhase::candidate_block(const NeighbourList& nl, std::size_t i, std::size_t end,
                                          Batch& b) const {
  std::size_t last = i + 1;
  while (last < end && nl.first[last + 1] - nl.first[i] <= kChunk) ++last;
  const std::uint32_t k0 = nl.first[i];
  const std::size_t m = nl.first[last] - k0;
  if (b.candidate_owner.size() < m + 1) {
    b.candidate_owner.resize(m + 1); b.touching.resize(m + 1);
    b.candidate_overlap.resize(m + 1); b.candidate_open.resize(m + 1);
  }
  // Without a loop per particle (its exit, at 0 to ~10 partners, is
  // mispredicted): mark where each next particle's candidates start, then
  // a running sum gives every candidate its owner.
  std::uint32_t* owner = b.candidate_owner.data();
  std::fill_n(owner, m + 1, 0u);
  for (std::size_t o = i + 1; o < last; ++o) ++owner[nl.first[o] - k0];
  std::uint32_t running = static_cast<std::uint32_t>(i);
  for (std::size_t q = 0; q < m; ++q) owner[q] = running += owner[q];
  return last;
}

void ContactPhase::pairs(ParticleStore& p, NeighbourList& nl, std::size_t begin, std::size_t end, Sink& sink,
                         ContactStats& stats, double dt, bool ellipsoids) {
  const bool shifted = !nl.shift.empty(), one_type = p.types.size() == 1;
  if (ellipsoids) {
    if (shifted) pair_range<true>(p, nl, begin, end, sink, stats, dt);
    else pair_range<false>(p, nl, begin, end, sink, stats, dt);
  } else if (shifted) {
    if (one_type) sphere_pair_range<true, true>(p, nl, begin, end, sink, stats, dt);
    else sphere_pair_range<true, false>(p, nl, begin, end, sink, stats, dt);
  } else {
    if (one_type) sphere_pair_range<false, true>(p, nl, begin, end, sink, stats, dt);
    else sphere_pair_range<false, false>(p, nl, begin, end, sink, stats, dt);
  }
}

// Scenes with ellipsoids (spheres among them take the sphere formula). The
// first pass keeps a candidate when the bounding spheres reach and the last
// proven gap may have closed (a pair never checked has gap 0: always open).
template <bool Shifted>
void ContactPhase::pair_range(ParticleStore& p, NeighbourList& nl, std::size_t begin, std::size_t end,
                              Sink& sink, ContactStats& stats, double dt) {
  Batch& b = sink.batch;
  // The running maxima stay in registers, not in `stats` (a store and a load
  // per contact on the loop's critical path).
  double max_ratio = stats.max_overlap_ratio, max_overlap = stats.max_overlap;
  const Vec3* x = p.position.data();
  const std::uint32_t* type = p.type.data();
  const double* bounding = bounding_radius_.data();
  const double* travel = travel_.data();
  for (std::size_t i = begin; i < end;) {
    const std::size_t last = candidate_block(nl, i, end, b);
    const std::uint32_t k0 = nl.first[i];
    const std::size_t m = nl.first[last] - k0;
    if (b.count + m > kChunk) flush(p, sink, dt);
    const std::uint32_t* owner = b.candidate_owner.data();
    const std::uint32_t* partner = nl.partner.data() + k0;
    const Vec3* shift = Shifted ? nl.shift.data() + k0 : nullptr;
    const float* gap = nl.gap.data() + k0;
    const double* travel_at_gap = nl.travel_at_gap.data() + k0;
    std::uint8_t* open = b.candidate_open.data();
    #pragma GCC ivdep
    for (std::size_t q = 0; q < m; ++q) {
      const std::uint32_t a = owner[q], j = partner[q];
      const Vec3 d = separation<Shifted>(x, a, j, shift, q);
      const double reach = bounding[type[a]] + bounding[type[j]];
      const bool apart = static_cast<double>(gap[q]) > travel[a] + travel[j] - travel_at_gap[q];
      open[q] = (norm2(d) < reach * reach) & !apart;
    }
    std::size_t picked = 0;
    for (std::size_t q = 0; q < m; ++q) {
      // Left out: apart, and a pair that was touching forgets its history
      // (rare: a predicted branch). Picked ones are settled below.
      if (nl.active[k0 + q] & (open[q] ^ 1u))
        std::fill_n(nl.history.data() + static_cast<std::size_t>(k0 + q) * width_, width_, 0.0);
      nl.active[k0 + q] &= open[q];
      b.touching[picked] = static_cast<std::uint32_t>(q);
      picked += open[q];
    }
    for (std::size_t c = 0; c < picked; ++c) {
      const std::uint32_t q = b.touching[c], a = owner[q], j = partner[q], k = k0 + q;
      const ParticleType& ta = p.types[type[a]];
      const ParticleType& tj = p.types[type[j]];
      const Vec3 sh = Shifted ? shift[q] : Vec3{};
      const bool spheres = ta.is_sphere && tj.is_sphere;
      // Built in place (one expression, no copy): a copy of the returned
      // struct read back what the call had just stored, and stalled.
      const geometry::ContactGeometry g =
          spheres ? sphere_pair(x[a], ta.a, x[j] + sh - x[a], tj.a)
                  : geometry::ellipsoid_ellipsoid(prepared_[a], prepared_[j], nl.lambda[k], sh);
      if (!spheres) {
        nl.lambda[k] = g.lambda;
        if (!g.converged) ++stats.detection_failures;
        remember_gap(nl, k, g, ta, tj, travel[a] + travel[j]);
      }
      forget_if_parted(nl, k, g.touching, width_);
      if (!g.touching) continue;
      max_ratio = std::max(max_ratio, g.overlap * std::max(inverse_smallest_[type[a]], inverse_smallest_[type[j]]));
      max_overlap = std::max(max_overlap, g.overlap);
      b.add(a, j, k, Touch{g.normal, g.point, g.overlap, g.r_star}, width_,
            nl.history.data() + static_cast<std::size_t>(k) * width_, Shifted ? shift + q : nullptr);
    }
    i = last;
  }
  stats.max_overlap_ratio = max_ratio;
  stats.max_overlap = max_overlap;
}

// The geometry of a block's touching sphere pairs, written straight into the
// chunk's columns at b.count on, in vector lanes (each contact its own
// entry: gathers of the two centres, contiguous stores). The caller has
// reserved the room.
template <bool Shifted, bool OneType>
void ContactPhase::settle_sphere_contacts(const ParticleStore& p, const NeighbourList& nl, std::uint32_t k0,
                                          std::size_t touched, const Vec3* shift, Batch& b, double& max_ratio,
                                          double& max_overlap) const {
  const std::size_t types = p.types.size(), at = b.count;
  const Vec3* x = p.position.data();
  const std::uint32_t* type = p.type.data();
  const double* radius = sphere_radius_.data();
  const double* inverse_smallest = inverse_smallest_.data();
  const auto type_of = [type](std::uint32_t particle) { return OneType ? 0u : type[particle]; };
  const std::uint32_t* picked = b.touching.data();
  const std::uint32_t* owner = b.candidate_owner.data();
  const double* overlap = b.candidate_overlap.data();
  const std::uint32_t* partner = nl.partner.data() + k0;
  std::uint32_t *bi = b.i.data() + at, *bj = b.j.data() + at, *slot = b.slot.data() + at;
  const Vec3Arrays<double> normal = b.vec3(Batch::kNormal), point = b.vec3(Batch::kPoint);
  double* out_overlap = b.column(Batch::kOverlap) + at;
  double* r_star = b.column(Batch::kRStar) + at;
  #pragma GCC ivdep
  for (std::size_t c = 0; c < touched; ++c) {
    const std::uint32_t q = picked[c], a = owner[q], j = partner[q];
    const std::uint32_t ta = type_of(a), tj = type_of(j);
    const Vec3 d = separation<Shifted>(x, a, j, shift, q);
    const double delta = overlap[q];
    const double dist = radius[ta] + radius[tj] - delta;
    // coincident centres take +z, as geometry::sphere_sphere does
    const double inverse = 1 / larger(dist, std::numeric_limits<double>::min());
    const bool apart = dist > 0;
    const Vec3 n{apart ? inverse * d.x : 0.0, apart ? inverse * d.y : 0.0, apart ? inverse * d.z : 1.0};
    const double reach = radius[ta] - 0.5 * delta;
    bi[c] = a; bj[c] = j; slot[c] = k0 + q;
    normal.set(at + c, n);
    point.set(at + c, Vec3{x[a].x + reach * n.x, x[a].y + reach * n.y, x[a].z + reach * n.z});
    out_overlap[c] = delta;
    r_star[c] = sphere_r_star_[ta * types + tj];
  }
  double ratio = max_ratio, deepest = max_overlap;
  #pragma omp simd reduction(max : ratio, deepest)
  for (std::size_t c = 0; c < touched; ++c) {
    const double scale =
        OneType ? inverse_smallest[0] : larger(inverse_smallest[type[bi[c]]], inverse_smallest[type[bj[c]]]);
    ratio = larger(ratio, out_overlap[c] * scale);
    deepest = larger(deepest, out_overlap[c]);
  }
  max_ratio = ratio;
  max_overlap = deepest;
  // Each history element and shift component over the block: gathers again.
  const auto width = static_cast<std::size_t>(width_);
  const double* history = nl.history.data() + static_cast<std::size_t>(k0) * width;
  for (std::size_t w = 0; w < width; ++w) {
    double* column = b.column(Batch::kHistory + static_cast<int>(w)) + at;
    #pragma omp simd
    for (std::size_t c = 0; c < touched; ++c) column[c] = history[picked[c] * width + w];
  }
  if constexpr (Shifted) {
    const Vec3Arrays<double> to = b.vec3(Batch::kShift);
    #pragma omp simd
    for (std::size_t c = 0; c < touched; ++c) to.set(at + c, load_vec3(shift + picked[c]));
  }
}

// A scene of spheres only: the first pass computes the overlaps; the touching
// candidates are picked by index (branch-free) and only they go to the chunk.
// OneType: all spheres alike, so no per-particle type lookups.
template <bool Shifted, bool OneType>
void ContactPhase::sphere_pair_range(ParticleStore& p, NeighbourList& nl, std::size_t begin, std::size_t end,
                                     Sink& sink, ContactStats& stats, double dt) {
  Batch& b = sink.batch;
  double max_ratio = stats.max_overlap_ratio, max_overlap = stats.max_overlap;  // in registers
  const Vec3* x = p.position.data();
  const std::uint32_t* type = p.type.data();
  const double* radius = sphere_radius_.data();
  const auto type_of = [type](std::uint32_t particle) { return OneType ? 0u : type[particle]; };
  for (std::size_t i = begin; i < end;) {
    const std::size_t last = candidate_block(nl, i, end, b);
    const std::uint32_t k0 = nl.first[i];
    const std::size_t m = nl.first[last] - k0;
    if (b.count + m > kChunk) flush(p, sink, dt);
    b.reserve(b.count + m, width_);
    const std::uint32_t* owner = b.candidate_owner.data();
    double* overlap = b.candidate_overlap.data();
    const std::uint32_t* partner = nl.partner.data() + k0;
    const Vec3* shift = Shifted ? nl.shift.data() + k0 : nullptr;
    #pragma GCC ivdep
    for (std::size_t q = 0; q < m; ++q) {
      const std::uint32_t a = owner[q], j = partner[q];
      const Vec3 d = separation<Shifted>(x, a, j, shift, q);
      overlap[q] = radius[type_of(a)] + radius[type_of(j)] - std::sqrt(norm2(d));
    }
    std::size_t touched = 0;
    for (std::size_t q = 0; q < m; ++q) {
      const bool touches = overlap[q] > 0;
      forget_if_parted(nl, k0 + q, touches, width_);
      b.touching[touched] = static_cast<std::uint32_t>(q);
      touched += touches;
    }
    settle_sphere_contacts<Shifted, OneType>(p, nl, k0, touched, shift, b, max_ratio, max_overlap);
    b.count += touched;
    i = last;
  }
  stats.max_overlap_ratio = max_ratio;
  stats.max_overlap = max_overlap;
}

}  // namespace ovoid
