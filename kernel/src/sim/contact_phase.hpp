// The contact phase: for every candidate pair of the neighbour list and every
// particle near a wall, the kernel computes the contact geometry (sphere fast
// path, ellipsoids by Perram-Wertheim), gathers the touching ones into one
// batch with their history, lets the contact model compute forces, then
// scatters forces and torques onto the particles.
#pragma once
#include <cstdint>
#include <iosfwd>
#include <vector>

#include "ovoid/contact.hpp"
#include "ovoid/contact_geometry.hpp"
#include "sim/box.hpp"
#include "sim/neighbour.hpp"

namespace ovoid {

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
  void run(ParticleStore& p, NeighbourList& nl, const Box& box, double dt, ContactStats& stats);
  std::size_t bytes() const;
  void save(std::ostream& out) const;
  void load(std::istream& in);
  // Wall history in particle order (for checkpoints): size() * walls * width.
  std::vector<double> wall_history;
  std::vector<std::uint8_t> wall_active;

 private:
  struct alignas(64) Batch {  // one per thread, filled at once: no shared cache lines
    std::vector<std::uint32_t> i, j, slot;
    std::vector<Vec3> normal, point, shift, force, torque_i, torque_j;
    std::vector<double> overlap, r_star, history;
    void clear();
    void add(std::uint32_t a, std::uint32_t b, std::uint32_t where, const struct Touch& t, int width,
             const double* hist, Vec3 shift_b = {});
    ContactBatch view(bool is_wall);
  };
  // One batch per thread's range of particles, in particle order: handed to
  // the model one after the other, never copied into one.
  struct Batches {
    std::vector<Batch> part;
    int used = 0;  // parts filled this step
    std::size_t count() const;
  };
  void pair_range(ParticleStore& p, NeighbourList& nl, std::size_t begin, std::size_t end, Batch& b,
                  ContactStats& stats);
  void pairs(ParticleStore& p, NeighbourList& nl, ContactStats& stats);
  void update_travel(const ParticleStore& p, double dt);
  void walls(ParticleStore& p, const Box& box, ContactStats& stats);
  void wall_range(ParticleStore& p, const Box& box, std::size_t begin, std::size_t end, Batch& b,
                  ContactStats& stats);
  template <class RangeFn>
  void detect(std::size_t n, const std::uint32_t* work_prefix, Batches& out, ContactStats& stats, RangeFn&& range);
  void scatter(ParticleStore& p, const Batches& all, bool is_wall);
  ContactModel* model_ = nullptr;
  int width_ = 0;
  std::size_t nwalls_ = 0;
  Batches pair_batches_, wall_batches_;
  std::vector<double> travel_;  // path of each particle's surface since the start, m
  std::vector<geometry::PreparedEllipsoid> prepared_;  // this step's shape matrices per particle
};

}  // namespace ovoid
