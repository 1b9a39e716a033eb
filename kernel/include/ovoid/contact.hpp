// Contact models: the kernel finds the touching pairs and their geometry
// (normal, overlap, contact point, effective radius R*) for spheres and
// ellipsoids alike; a contact model turns each contact into forces and
// torques. One virtual call per batch; the model writes the force law once
// and loops over the batch itself (vectorise as it likes). A batch is a chunk
// of at most a few hundred contacts, so the kernel's working memory does not
// grow with the contact count and stays in cache.
#pragma once
#include <cstddef>
#include <cstdint>
#include <string>
#include <vector>

#include "ovoid/params.hpp"
#include "ovoid/particles.hpp"
#include "ovoid/plugin.hpp"
#include "ovoid/vec3.hpp"

namespace ovoid {

// Per-contact 3-vectors stored as three arrays, one per component (structure
// of arrays): a model's loop over a batch then loads the same component of
// several contacts with one vector load. Entry k is (x[k], y[k], z[k]).
// T is double (outputs) or const double (inputs).
template <class T>
struct Vec3Arrays {
  T* x = nullptr;
  T* y = nullptr;
  T* z = nullptr;
  Vec3 operator[](std::size_t k) const { return {x[k], y[k], z[k]}; }
  void set(std::size_t k, Vec3 v) const {  // outputs only
    x[k] = v.x;
    y[k] = v.y;
    z[k] = v.z;
  }
  explicit operator bool() const { return x != nullptr; }
};

// One contact's history: element w of a contact lives at first[w * stride]
// (the batch keeps each element of all its contacts in one array).
struct ContactHistory {
  double* first = nullptr;
  std::size_t stride = 1;
  double& operator[](int w) const { return first[static_cast<std::size_t>(w) * stride]; }
};

// One batch of touching contacts. For particle-particle contacts, j is a
// particle index; for particle-wall contacts (is_wall), j is a wall index
// (ContactMaterials::walls) and the wall is a fixed plane of infinite mass.
struct ContactBatch {
  std::size_t count = 0;
  bool is_wall = false;
  const std::uint32_t* i = nullptr;
  const std::uint32_t* j = nullptr;
  Vec3Arrays<const double> normal;         // unit normal pointing from i towards j
  const double* overlap = nullptr;         // delta_n > 0, m
  Vec3Arrays<const double> contact_point;  // C_ij, world frame, m
  const double* r_star = nullptr;          // effective radius R* at the contact, m
  // Periodic image shift of j: its centre as seen from i is x_j + shift_j, so
  // R_c,j = C - (x_j + shift_j). Null when no axis is periodic (zero shift).
  Vec3Arrays<const double> shift_j;
  // history_width() doubles per contact, zero when a contact begins; element
  // w of contact k at history[w * history_stride + k] (history_of(k)).
  double* history = nullptr;
  std::size_t history_stride = 1;
  // outputs, fully overwritten by the model:
  Vec3Arrays<double> force_on_i;   // N; j receives -force_on_i
  Vec3Arrays<double> torque_on_i;  // N m, world frame, about the centre of i
  Vec3Arrays<double> torque_on_j;  // N m, about the centre of j (ignored for walls)

  ContactHistory history_of(std::size_t k) const { return {history + k, history_stride}; }
};

// Relative error of the coefficient of restitution of a head-on impact
// resolved in `steps_per_contact` steps: (rebound speed / (e x approach
// speed)) - 1, lowest and highest over where in a step the contact begins.
struct RestitutionErrorPoint {
  double steps_per_contact = 0;
  double low = 0, high = 0;
};

struct TimeStepLimit {
  double recommended = 0;  // s: e.g. min(Hertz contact time / n, 0.3 Rayleigh time)
  double hard_limit = 0;   // s: above it the run is refused
  std::string reason;      // which criterion sets `recommended`, with its figures
  // The shortest contact (s) at its approach speed (twice the impact speed for
  // two particles, the impact speed on a wall), the pair it is, and the
  // restitution error of that pair by steps per contact (rising), for the
  // kernel's warning about a given dt. Empty when the model has none.
  double contact_time = 0;
  std::string contact_pair;
  std::vector<RestitutionErrorPoint> restitution_error;
};

// One wall's material as the run file gives it ([walls], then [wall.FACE]).
struct WallMaterial {
  std::string name;  // the box face, e.g. "z-"
  // The model's wall keys that the run file gives for this wall; a key it
  // does not give (has() false) takes the touching particle's value.
  ParamSet values;
};

// The materials of a scene, in the model's own keys (its MaterialKeys),
// validated against their bounds by the kernel.
struct ContactMaterials {
  std::vector<ParamSet> types;      // ParticleStore::types[k]'s [type.NAME] keys (defaults filled)
  std::vector<WallMaterial> walls;  // wall j of the wall batches
};

struct ContactContext {
  const ParticleStore* particles = nullptr;
  double dt = 0;  // s
};

class ContactModel : public Plugin {
 public:
  // Doubles of history the model keeps per contact (tangential spring...).
  // The kernel keys it by the pair's ids and keeps it across neighbour rebuilds.
  virtual int history_width() const = 0;
  // The scene's materials, once, before any other call but history_width.
  // Throws std::invalid_argument for a combination the model refuses (the
  // message names the section, e.g. "[type.glass] ...").
  virtual void set_materials(const ContactMaterials& materials) = 0;
  // Called once per step from one thread, before that step's compute() calls:
  // refresh here whatever depends on the particle types (tables of pair
  // constants).
  virtual void begin_step(const ContactContext& /*ctx*/) {}
  // Forces of one batch. The kernel's threads call it concurrently, each with
  // its own batches: it must not change state shared between calls (do that
  // in begin_step).
  virtual void compute(const ContactContext& ctx, const ContactBatch& batch) = 0;
  // Time-step limits (s) this model sets for the particle types in the store at
  // the given impact speed (m/s): used by run.dt = auto (recommended) and to
  // refuse a dt above hard_limit (e.g. fewer than ~3 steps per contact).
  virtual TimeStepLimit time_step_limit(const ParticleStore& particles, double impact_speed) const = 0;
};

}  // namespace ovoid
