// The contact phase: for every candidate pair of the neighbour list and every
// particle near a wall, the kernel computes the contact geometry (sphere fast
// path, ellipsoids by Perram-Wertheim), gathers the touching ones into a
// chunk with their history, lets the contact model compute the chunk's
// forces, and adds them onto the particles. Each range of particles is swept
// chunk by chunk, so the working memory is a few chunks however
// many contacts there are.
#pragma once
#include <algorithm>
#include <cstdint>
#include <iosfwd>
#include <vector>

#include "ovoid/contact.hpp"
#include "ovoid/contact_geometry.hpp"
#include "sim/box.hpp"
#include "sim/neighbour.hpp"
#include "parallel/executor.hpp"
#include "parallel/halo.hpp"
#include "sim/wall_candidates.hpp"

namespace ovoid {

// One touching contact's geometry, as it goes into a chunk.
struct Touch {
  Vec3 normal, point;
  double overlap, r_star;
};

// What the particles exert on a wall in a step: the force (N) and the
// torque (N m) about the wall's reference point (a plane's point, a
// cylinder's axis point), the reactions of the wall's contacts.
struct WallLoad {
  Vec3 force, torque;
};

struct ContactStats {
  std::uint64_t pair_contacts = 0;    // particle-particle contacts this step
  std::uint64_t wall_contacts = 0;    // particle-wall contacts this step
  std::uint64_t detection_failures = 0;  // since the start: Perram-Wertheim did not converge
  double max_overlap_ratio = 0;       // this step: overlap / smallest semi-axis of the pair
  double max_overlap = 0;             // this step: largest overlap, m
};

class ContactPhase {
 public:
  void configure(ContactModel* model, std::size_t walls);
  // The step's contacts, in stages of the team over its ranges of
  // particles, into contact_force and torque (j sides beyond a range into
  // its spill). They reach the total force only when the caller then runs,
  // for every particle range, add_spills and then add_contact_forces (the
  // Simulation does it in the next step's first pass: no stage of its own).
  void run(ParticleStore& p, NeighbourList& nl, const Box& box, double dt, ContactStats& stats, Team& team);
  // run() in its parts, for a step that fuses them with its other stages
  // (sim/step.cpp). prepare_steps: the tables, halos and sizes that change
  // only with the store, the list or the cut; begin_step: the model's, once
  // per step, before any range is swept; prepare_range (ellipsoid scenes,
  // needs_prepare()) for every range, then sweep_range for every range in
  // a later stage; end_step gathers the step's figures into stats.
  void prepare_steps(const ParticleStore& p, const NeighbourList& nl, const Box& box, const ParticleRanges& ranges);
  void begin_step(const ParticleStore& p, double dt);
  bool needs_prepare() const { return ellipsoids_; }
  void prepare_range(const ParticleStore& p, std::size_t begin, std::size_t end, double dt);
  void sweep_range(ParticleStore& p, NeighbourList& nl, const Box& box, int range, std::size_t begin,
                   std::size_t end, double dt);
  void end_step(ContactStats& stats);
  // The particles' load on each wall in the last step (end_step), and a
  // checkpoint's.
  const std::vector<WallLoad>& wall_loads() const { return wall_loads_; }
  void set_wall_loads(std::vector<WallLoad> loads) { wall_loads_ = std::move(loads); }
  // This step's largest overlap / smallest semi-axis in a range (after its
  // sweep_range).
  double overlap_ratio(int range) const { return range_stats_[static_cast<std::size_t>(range)].step.max_overlap_ratio; }
  // The spills' j sides onto the particles [begin, end) (each particle is
  // added once whatever the cut), and contact_force into force.
  void add_spills(ParticleStore& p, std::size_t begin, std::size_t end) const;
  static void add_contact_forces(ParticleStore& p, std::size_t begin, std::size_t end);
  // ParticleStore::contacts from the pairs and walls that touched at the last
  // step: for frames and monitors only, so the step's flush does not keep
  // two counts per contact that no phase reads.
  void count_contacts(ParticleStore& p, const NeighbourList& nl) const;
  std::size_t bytes() const;
  // Follows a renumbering of the particles (NeighbourList::renumbered).
  void renumber_particles(const std::vector<std::uint32_t>& order);
  // The walls each particle may touch, with their history (carried by id
  // across a list build on several ranks).
  WallCandidates& wall_candidates() { return wall_list_; }
  void save(std::ostream& out) const;
  void load(std::istream& in);

 private:
  struct alignas(64) Batch {  // one per range, filled at once: no shared cache lines
    // Arrays only grow (doubling); `count` of their entries are this step's.
    std::size_t count = 0;
    std::size_t capacity = 0;  // entries each array and column holds
    std::vector<std::uint32_t> i, j, slot;
    // Every per-contact double in one block, a column per component
    // (ContactBatch's layout): column c holds entry k at c * capacity + k.
    // The shift columns are filled in periodic scenes only.
    enum Column : int {
      kNormal = 0, kPoint = 3, kShift = 6, kForce = 9, kTorqueI = 12, kTorqueJ = 15,
      kOverlap = 18, kRStar = 19, kHistory = 20  // then history_width columns
    };
    std::vector<double> columns;
    double* column(int c) { return columns.data() + static_cast<std::size_t>(c) * capacity; }
    Vec3Arrays<double> vec3(int c) { return {column(c), column(c + 1), column(c + 2)}; }
    // One block of candidate pairs at a time, at most kChunk long unless one
    // particle has more: each one's owner i; spheres: its overlap; and the
    // picked ones (spheres: touching; ellipsoids: within reach and not
    // proven apart).
    std::vector<std::uint32_t> candidate_owner, touching;
    std::vector<double> candidate_overlap;
    std::vector<std::uint8_t> candidate_open;
    void clear() { count = 0; }
    // Room for `entries` contacts.
    void reserve(std::size_t entries, int width) {
      if (entries > capacity) grow(entries, width);
    }
    // Writes entry c (within the reserved room); `count` is the caller's.
    void put(std::size_t c, std::uint32_t a, std::uint32_t b, std::uint32_t where, const Touch& t,
             int width, const double* hist, const Vec3* shift_b);
    void add(std::uint32_t a, std::uint32_t b, std::uint32_t where, const Touch& t, int width,
             const double* hist, const Vec3* shift_b) {
      reserve(count + 1, width);
      put(count++, a, b, where, t, width, hist, shift_b);
    }
    ContactBatch view(bool is_wall, bool shifted);  // a flushed batch: count > 0
    std::size_t bytes() const;

   private:
    void grow(std::size_t entries, int width);
  };
  // Where one range's chunk goes when it is full.
  struct Sink {
    Batch& batch;
    RangeHalos::Spill* spill;  // null: add j sides to the particles directly
    double* home;        // where the history lives between steps
    bool is_wall;
    bool shifted;        // pairs of a periodic scene: the batch carries j's image shifts
    std::size_t begin, end;  // the range: its j sides go to the particles directly
    std::uint64_t contacts = 0;  // flushed so far
    WallLoad* loads = nullptr;   // walls: the range's load on each wall
  };
  static constexpr std::size_t kChunk = 256;  // contacts per model call
  // The pair sweeps (contact_pairs.cpp): ellipsoid scenes (any mix) and
  // scenes of spheres only; Shifted: some axis is periodic.
  void pairs(ParticleStore& p, NeighbourList& nl, std::size_t begin, std::size_t end, Sink& sink,
             ContactStats& stats, double dt, bool ellipsoids);
  template <bool Shifted>
  void pair_range(ParticleStore& p, NeighbourList& nl, std::size_t begin, std::size_t end, Sink& sink,
                  ContactStats& stats, double dt);
  template <bool Shifted, bool OneType>
  void sphere_pair_range(ParticleStore& p, NeighbourList& nl, std::size_t begin, std::size_t end, Sink& sink,
                         ContactStats& stats, double dt);
  template <bool Shifted, bool OneType>
  void settle_sphere_contacts(const ParticleStore& p, const NeighbourList& nl, std::uint32_t k0, std::size_t touched,
                              const Vec3* shift, Batch& b, double& max_ratio, double& max_overlap) const;
  std::size_t candidate_block(const NeighbourList& nl, std::size_t i, std::size_t end, Batch& b) const;
  bool tabulate_types(const ParticleStore& p);
  void wall_range(ParticleStore& p, const Box& box, std::size_t begin, std::size_t end, Sink& sink,
                  ContactStats& stats, double dt);
  void flush(ParticleStore& p, Sink& sink, double dt);
  // One range's figures of the last sweep (detection_failures: summed over
  // the sweeps since the last end_step). A line each: each range's sweep writes its own.
  struct alignas(64) RangeStats {
    ContactStats step;
    std::uint64_t wall_contacts = 0;
    std::vector<WallLoad> loads;  // per wall, this step's
  };
  std::vector<Vec3> wall_reference_;  // per wall: the point its torque is about
  std::vector<WallLoad> wall_loads_;  // the last step's, summed over the ranges in range order
  std::vector<RangeStats> range_stats_;
  bool ellipsoids_ = false;  // some type is not a sphere (prepare_steps)
  ContactModel* model_ = nullptr;
  int width_ = 0;
  std::size_t nwalls_ = 0;
  std::vector<Batch> batch_;  // one per range of particles
  RangeHalos halos_;           // each range's halo and spill (parallel/halo.hpp)
  WallCandidates wall_list_;  // walls each particle may touch, with their history
  std::vector<double> inverse_smallest_;  // per type: 1 / smallest semi-axis, 1/m
  std::vector<double> sphere_r_star_;     // per type pair of a spheres-only scene: r_i r_j / (r_i + r_j), m
  std::vector<double> sphere_radius_;     // per type of a spheres-only scene, m
  std::vector<double> bounding_radius_;   // per type: largest semi-axis, m
  std::vector<double> travel_;  // path of each particle's surface since the start, m
  std::vector<geometry::PreparedEllipsoid> prepared_;  // this step's shape matrices per particle
};

// Helpers of the sweeps in both files.
namespace contact_detail {
inline double smallest_semi_axis(const ParticleType& t) { return std::min({t.a, t.b, t.c}); }
inline geometry::Ellipsoid body(const ParticleStore& p, std::size_t i, Vec3 shift) {
  const ParticleType& t = p.types[p.type[i]];
  return {p.position[i] + shift, p.orientation[i], t.a, t.b, t.c};
}
}  // namespace contact_detail

// Batch::put, for the sweeps in both files. shift_b: j's periodic image
// shift, null when no axis is periodic.
inline void ContactPhase::Batch::put(std::size_t c, std::uint32_t a, std::uint32_t b, std::uint32_t where,
                                     const Touch& t, int width, const double* hist, const Vec3* shift_b) {
  i[c] = a; j[c] = b; slot[c] = where;
  if (shift_b) vec3(kShift).set(c, *shift_b);
  vec3(kNormal).set(c, t.normal);
  vec3(kPoint).set(c, t.point);
  column(kOverlap)[c] = t.overlap;
  column(kRStar)[c] = t.r_star;
  double* history = column(kHistory) + c;
  for (int w = 0; w < width; ++w) history[static_cast<std::size_t>(w) * capacity] = hist[w];
}

}  // namespace ovoid
