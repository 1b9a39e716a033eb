#include "impact_writer.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "output_common/state_io.hpp"
#include "ovoid/errors.hpp"

namespace ovoid::output {

namespace {
constexpr std::uint32_t state_layout = 2;

double monitor(const Frame& f, const char* name) {
  const Figure* m = f.monitors ? f.monitors->find(name) : nullptr;
  return m ? m->value : 0.0;
}

// Time at which the line through (t_a, d_a) and (t_b, d_b) reaches d = 0.
double zero_of_line(double t_a, double d_a, double t_b, double d_b) {
  return t_b - d_b * (t_b - t_a) / (d_b - d_a);
}
}  // namespace

void ImpactWriter::declare(ParamSpecs& specs) {
  specs.push_back(integer("particle", "0", "id of the particle whose rebound velocity and spin are "
                                           "reported (ids count from 0 in the order of the "
                                           "[particle.*] sections)").at_least(0));
  specs.push_back(vec3("normal", "0,0,1", "-", "direction the rebound angle is measured from "
                                               "(the wall's normal into the domain); any length > 0"));
}

namespace {
Vec3 unit_normal(const ParamSet& params) {
  const Vec3 n = params.vec3("normal");
  if (!(norm2(n) > 0))  // checked before normalizing: 0/0 is NaN, and NaN == 0 is false
    throw std::invalid_argument("normal = 0,0,0 is not accepted; give a non-zero vector, "
                                "e.g. 0,0,1 for a floor");
  return normalized(n);
}

std::size_t checked_particle(const ParamSet& params, const PluginContext& ctx) {
  const auto id = static_cast<std::uint64_t>(params.integer("particle"));
  if (ctx.particle_count > 0 && id >= ctx.particle_count)  // 0: not known (a context outside a scene)
    throw std::invalid_argument("particle = " + std::to_string(id) + " is not a particle of this scene; accepted: 0 to " +
                                std::to_string(ctx.particle_count - 1) +
                                " (ids, in the order of the [particle.*] sections, then the insertions)");
  return static_cast<std::size_t>(id);
}
}  // namespace

ImpactWriter::ImpactWriter(const ParamSet& params, const PluginContext& ctx)
    : particle_(checked_particle(params, ctx)), normal_(unit_normal(params)) {}

void ImpactWriter::track_contact(const Frame& f) {
  // The kernel counts pair and wall contacts after each step's contact phase.
  const bool touching = monitor(f, "contacts") + monitor(f, "wall_contacts") > 0;
  const double overlap = touching ? monitor(f, "max_overlap") : 0.0;
  if (touching && !in_contact_) {
    ++impacts_;
    frames_in_contact_ = 0;
    if (!first_start_) {
      first_start_ = f.time;  // refined at the next frame in contact
      touch_frame_time_ = f.time;
      before_touch_time_ = time_1_;
    }
  }
  if (touching && frames_in_contact_ == 1 && impacts_ == 1 && !first_end_ && overlap > overlap_1_)
    // The overlap grows at the approach speed as the contact begins: back to zero along it.
    first_start_ = std::clamp(zero_of_line(f.time, overlap, time_1_, overlap_1_), before_touch_time_,
                              touch_frame_time_);
  if (!touching && in_contact_ && first_start_ && !first_end_) {
    first_end_ = f.time;
    // On along the last two overlaps to zero, within the step that ended the contact.
    if (frames_in_contact_ >= 2 && overlap_1_ < overlap_2_)
      first_end_ = std::clamp(zero_of_line(time_2_, overlap_2_, time_1_, overlap_1_), time_1_, f.time);
  }
  if (touching) frames_in_contact_ = std::min(frames_in_contact_ + 1, 2);
  in_contact_ = touching;
}

void ImpactWriter::track_extremes(const Frame& f) {
  const double overlap = monitor(f, "max_overlap");
  max_overlap_ = std::max(max_overlap_, overlap);
  // The previous frame was the deepest of three equally spaced ones: the
  // parabola through them peaks at d_1 + (d_0 - d_2)^2 / (8 (2 d_1 - d_0 - d_2)).
  const double curvature = 2 * overlap_1_ - overlap - overlap_2_;
  if (overlap_1_ > 0 && overlap_2_ > 0 && overlap > 0 && overlap_1_ >= overlap && overlap_1_ >= overlap_2_ &&
      curvature > 0 && std::abs((f.time - time_1_) - (time_1_ - time_2_)) <= 1e-9 * (f.time - time_2_))
    max_overlap_ = std::max(max_overlap_, overlap_1_ + (overlap - overlap_2_) * (overlap - overlap_2_) / (8 * curvature));
  if (!f.particles) return;
  for (const Vec3& force : f.particles->contact_force)
    max_contact_force_ = std::max(max_contact_force_, norm(force));
}

void ImpactWriter::track_particle(const Frame& f) {
  if (!f.particles) return;
  // By id: the kernel renumbers the local indices to keep neighbours near in memory.
  const std::size_t i = f.particles->index_of(particle_);
  if (i == f.particles->size())
    throw RunError("[output] impact: particle = " + std::to_string(particle_) +
                   " is not a particle of this scene; accepted: 0 to " +
                   std::to_string(f.particles->size()) + " - 1 (ids, in the order of "
                   "the [particle.*] sections)");
  if (!seen_particle_) first_position_ = f.particles->position[i];
  position_ = f.particles->position[i];
  velocity_ = f.particles->velocity[i];
  angular_velocity_ = f.particles->angular_velocity[i];
  seen_particle_ = true;
}

void ImpactWriter::write(const Frame& f) {
  if (last_step_ && *last_step_ == f.step) return;  // the final frame can come twice
  last_step_ = f.step;
  track_contact(f);
  track_extremes(f);
  track_particle(f);
  const bool touching = monitor(f, "contacts") + monitor(f, "wall_contacts") > 0;
  time_2_ = time_1_;
  overlap_2_ = overlap_1_;
  time_1_ = f.time;
  overlap_1_ = touching ? monitor(f, "max_overlap") : 0.0;
}

void ImpactWriter::finish(const Frame& last, const std::string& /*status*/) { write(last); }

void ImpactWriter::save_state(std::ostream& out) const {
  using namespace state;
  put_layout(out, state_layout);
  put(out, last_step_); put(out, in_contact_); put(out, impacts_); put(out, first_start_); put(out, first_end_);
  put(out, max_overlap_); put(out, max_contact_force_); put(out, seen_particle_);
  put(out, velocity_); put(out, angular_velocity_); put(out, first_position_); put(out, position_);
  put(out, time_1_); put(out, overlap_1_); put(out, time_2_); put(out, overlap_2_); put(out, frames_in_contact_);
  put(out, touch_frame_time_); put(out, before_touch_time_);
}

void ImpactWriter::load_state(std::istream& in) {
  using namespace state;
  expect_layout(in, state_layout, "impact");
  get(in, last_step_); get(in, in_contact_); get(in, impacts_); get(in, first_start_); get(in, first_end_);
  get(in, max_overlap_); get(in, max_contact_force_); get(in, seen_particle_);
  get(in, velocity_); get(in, angular_velocity_); get(in, first_position_); get(in, position_);
  get(in, time_1_); get(in, overlap_1_); get(in, time_2_); get(in, overlap_2_); get(in, frames_in_contact_);
  get(in, touch_frame_time_); get(in, before_touch_time_);
}

void ImpactWriter::report(Figures& out) const {
  out.set("impacts", static_cast<double>(impacts_), "-");
  if (first_start_ && first_end_) out.set("contact_time", *first_end_ - *first_start_, "s");
  out.set("max_overlap", max_overlap_, "m");
  out.set("max_contact_force", max_contact_force_, "N");
  if (!seen_particle_) return;
  const Vec3 v = velocity_, w = angular_velocity_;
  out.set("rebound_vx", v.x, "m/s");
  out.set("rebound_vy", v.y, "m/s");
  out.set("rebound_vz", v.z, "m/s");
  out.set("rebound_wx", w.x, "rad/s");
  out.set("rebound_wy", w.y, "rad/s");
  out.set("rebound_wz", w.z, "rad/s");
  out.set("rebound_speed", norm(v), "m/s");
  const Vec3 moved = position_ - first_position_;  // e.g. a rolling sphere's stopping distance
  out.set("displacement_x", moved.x, "m");
  out.set("displacement_y", moved.y, "m");
  out.set("displacement_z", moved.z, "m");
  const double vn = dot(v, normal_);
  const double vt = norm(v - vn * normal_);
  out.set("rebound_normal_speed", vn, "m/s");
  out.set("rebound_tangential_speed", vt, "m/s");
  // From the normal: 0 straight back along it, 90 grazing, > 90 still approaching.
  if (norm2(v) > 0) out.set("rebound_angle", std::atan2(vt, vn) * 180 / std::acos(-1.0), "deg");
}

}  // namespace ovoid::output
