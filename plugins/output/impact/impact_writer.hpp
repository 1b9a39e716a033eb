// impact: figures of one collision for verification scenes (Chung & Ooi 2011
// style): contact duration, largest overlap and contact force, and the rebound
// velocity and spin of one chosen particle and how far it moved. Nothing is written to disk; the
// figures go to summary.json under output.<label>.*. Start and end of the
// contact fall within a step: each is where the line through the overlaps of
// the first (last) two frames in contact reaches zero, and the largest overlap
// is the top of the parabola through the deepest frame and its two
// neighbours, so a study of dt shows the integrator's error and not the
// frames' spacing (use interval = 1). What has been
// seen so far is the writer's state in a checkpoint, so a collision that spans
// a restart is still one.
#pragma once
#include <cstdint>
#include <optional>
#include <string>

#include "ovoid/writer.hpp"

namespace ovoid::output {

class ImpactWriter final : public Writer {
 public:
  static void declare(ParamSpecs& specs);
  ImpactWriter(const ParamSet& params, const PluginContext& ctx);

  void write(const Frame& frame) override;
  void finish(const Frame& last, const std::string& status) override;
  void report(Figures& figures) const override;
  void save_state(std::ostream& out) const override;
  void load_state(std::istream& in) override;

 private:
  void track_contact(const Frame& frame);
  void track_extremes(const Frame& frame);
  void track_particle(const Frame& frame);

  std::size_t particle_ = 0;  // id of the watched particle
  Vec3 normal_;               // unit normal the rebound angle is measured from
  std::optional<std::uint64_t> last_step_;
  bool in_contact_ = false;
  std::uint64_t impacts_ = 0;           // contact episodes seen
  std::optional<double> first_start_;   // s: start of the first contact, interpolated
  std::optional<double> first_end_;     // s: its end, interpolated
  double max_overlap_ = 0;              // m, interpolated between frames
  // The last two frames: time (s) and largest overlap (m, 0 without contact).
  double time_1_ = 0, overlap_1_ = 0, time_2_ = 0, overlap_2_ = 0;
  int frames_in_contact_ = 0;           // of the current contact, up to 2
  double touch_frame_time_ = 0;         // s: first frame of the first contact
  double before_touch_time_ = 0;        // s: the frame before it
  double max_contact_force_ = 0;        // N
  bool seen_particle_ = false;
  Vec3 velocity_, angular_velocity_;    // of the watched particle, last frame
  Vec3 first_position_, position_;      // of the watched particle: first and last frame, m
};

}  // namespace ovoid::output
