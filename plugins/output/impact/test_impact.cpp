// Unit tests of the impact writer with hand-made frames: the contact time is
// the span from where the overlap of the first two frames in contact,
// extended back, is zero to where that of the last two, extended on, is zero;
// the largest overlap is the top of the parabola through the deepest frame
// and its neighbours; the contact force a maximum over frames; the rebound figures are the watched
// particle's last velocity and spin. References are the frames' own numbers
// (exact arithmetic on them, tolerance 1e-12 relative). The state saved for
// a restart continues an open contact.
#include <gtest/gtest.h>

#include <cmath>
#include <sstream>
#include <utility>

#include "impact_writer.hpp"
#include "output_common/testing.hpp"
#include "ovoid/errors.hpp"
#include "ovoid_testing.hpp"

using ovoid::Figures;
using ovoid::Frame;
using ovoid::ParticleStore;
using ovoid::Vec3;
using ovoid::output::ImpactWriter;
using ovoid::output::testing::context_in;
using ovoid::output::testing::make_writer;

namespace {
struct Scene {
  ParticleStore particles;
  Figures monitors;
  Scene() {
    particles.types = {ovoid::ParticleType::make("p", 1e-3, 1e-3, 1e-3, 2500)};
    particles.add(0, {0, 0, 1e-3});
    particles.add(0, {0, 0, 5e-3});
    particles.clear_forces();
  }
  // One frame: pair and wall contact counts, largest overlap (m), the contact
  // force on particle 1 (N) and particle 1's velocity (m/s) and spin (rad/s).
  Frame frame(std::uint64_t step, double time, int pairs, int walls, double overlap, Vec3 force,
              Vec3 v = {}, Vec3 w = {}) {
    particles.position[1] += 1e-6 * v;  // moved by v over 1 us
    monitors = Figures();
    monitors.set("contacts", pairs);
    monitors.set("wall_contacts", walls);
    monitors.set("max_overlap", overlap, "m");
    particles.contact_force[1] = force;
    particles.velocity[1] = v;
    particles.angular_velocity[1] = w;
    Frame f;
    f.step = step;
    f.time = time;
    f.particles = &particles;
    f.monitors = &monitors;
    return f;
  }
};

double figure(const Figures& f, const char* name) {
  const ovoid::Figure* x = f.find(name);
  EXPECT_NE(x, nullptr) << name;
  return x ? x->value : std::nan("");
}
}  // namespace

// A wall contact in the frames of t = 2 us to 4 us, then a second touch: the
// contact time is that of the first one, from 2 - 1/3 us (the overlaps 1, 4
// at 2, 3 us extended back) to 5 us (2, 4 at 4, 3 us extended on, where the
// next frame has none); overlap and force are maxima over all frames.
TEST(OutputImpact, ContactTimeIsTheFirstContactSpan) {
  Scene s;
  auto w = make_writer<ImpactWriter>({{"particle", "1"}}, context_in(""));
  const double dt = 1e-6;
  w->write(s.frame(0, 0, 0, 0, 0, {}));
  w->write(s.frame(1, dt, 0, 0, 0, {}));
  w->write(s.frame(2, 2 * dt, 0, 1, 1e-7, {0, 0, 3}));
  w->write(s.frame(3, 3 * dt, 0, 1, 4e-7, {0, 4, 12}));  // |F| = sqrt(160)
  w->write(s.frame(4, 4 * dt, 1, 0, 2e-7, {0, 0, 5}));   // pair contact keeps it in contact
  w->write(s.frame(5, 5 * dt, 0, 0, 0, {}));
  w->write(s.frame(6, 6 * dt, 0, 1, 5e-7, {0, 0, 1}));   // second touch: deeper, weaker
  w->finish(s.frame(7, 7 * dt, 0, 0, 0, {}, {0.3, 0, 0.4}, {0, -50, 0}), "completed");
  Figures r;
  w->report(r);
  EXPECT_NEAR(figure(r, "contact_time"), (3 + 1.0 / 3) * dt, 1e-12 * dt);
  EXPECT_EQ(figure(r, "impacts"), 2);
  EXPECT_EQ(figure(r, "max_overlap"), 5e-7);
  EXPECT_NEAR(figure(r, "max_contact_force"), std::sqrt(160.0), 1e-12);
  EXPECT_EQ(figure(r, "rebound_vx"), 0.3);
  EXPECT_EQ(figure(r, "rebound_vz"), 0.4);
  EXPECT_EQ(figure(r, "rebound_wy"), -50);
  EXPECT_NEAR(figure(r, "rebound_speed"), 0.5, 1e-15);
  // Only the last frame moved particle 1: by 1 us x (0.3, 0, 0.4) m/s.
  EXPECT_NEAR(figure(r, "displacement_x"), 0.3e-6, 1e-18);
  EXPECT_EQ(figure(r, "displacement_y"), 0);
  EXPECT_NEAR(figure(r, "displacement_z"), 0.4e-6, 1e-18);
  EXPECT_NEAR(figure(r, "rebound_normal_speed"), 0.4, 1e-15);
  EXPECT_NEAR(figure(r, "rebound_tangential_speed"), 0.3, 1e-15);
  // atan(0.3 / 0.4) from the default normal +z, in degrees.
  EXPECT_NEAR(figure(r, "rebound_angle"), std::atan(0.75) * 180 / std::acos(-1.0), 1e-12);
}

// Start and end within a step. The overlap rises at 0.1 um/us from 1.3 us and
// falls at 0.1 um/us to zero at 6.6 us (frames every 1 us): the contact lasts
// 5.3 us (whole frames: 5 us). The largest overlap of a parabolic overlap
// 3e-7 - 2e-8 (t - 4.3 us)^2 m sampled at whole us is its top, 3e-7 m (the
// deepest frame: 2.82e-7 m).
TEST(OutputImpact, ContactStartEndAndDeepestOverlapFallWithinSteps) {
  const double dt = 1e-6;
  {
    Scene s;
    auto w = make_writer<ImpactWriter>({{"particle", "1"}}, context_in(""));
    w->write(s.frame(0, 0, 0, 0, 0, {}));
    w->write(s.frame(1, dt, 0, 0, 0, {}));
    const double overlaps[] = {0.7e-7, 1.7e-7, 2.6e-7, 1.6e-7, 0.6e-7};
    for (int k = 0; k < 5; ++k) w->write(s.frame(2 + k, (2 + k) * dt, 0, 1, overlaps[k], {0, 0, 1}));
    w->finish(s.frame(7, 7 * dt, 0, 0, 0, {}), "completed");
    Figures r;
    w->report(r);
    EXPECT_NEAR(figure(r, "contact_time"), 5.3 * dt, 1e-9 * dt);
  }
  {
    Scene s;
    auto w = make_writer<ImpactWriter>({{"particle", "1"}}, context_in(""));
    w->write(s.frame(0, 0, 0, 0, 0, {}));
    for (int k = 1; k <= 7; ++k) {
      const double t = k - 4.3, overlap = 3e-7 - 2e-8 * t * t;
      w->write(s.frame(k, k * dt, 0, overlap > 0, std::max(overlap, 0.0), {0, 0, 1}));
    }
    w->finish(s.frame(8, 8 * dt, 0, 0, 0, {}), "completed");
    Figures r;
    w->report(r);
    EXPECT_NEAR(figure(r, "max_overlap"), 3e-7, 1e-9 * 3e-7);
  }
}

// A contact that spans a restart is one contact: the state saved while it is
// open and loaded into a new writer gives the figures of one writer that saw
// every frame (the reference), contact time and first position included.
TEST(OutputImpact, ContactOpenAtARestartIsOneContact) {
  const double dt = 1e-6;
  auto straight = make_writer<ImpactWriter>({{"particle", "1"}}, context_in(""));
  auto first = make_writer<ImpactWriter>({{"particle", "1"}}, context_in(""));
  Scene a, b;
  for (auto [w, s] : {std::pair{straight.get(), &a}, std::pair{first.get(), &b}}) {
    w->write(s->frame(0, 0, 0, 0, 0, {}, {0, 0, -1}));
    w->write(s->frame(1, dt, 0, 1, 2e-7, {0, 0, 3}, {0, 0, -0.5}));
  }
  std::stringstream state;
  first->save_state(state);
  auto resumed = make_writer<ImpactWriter>({{"particle", "1"}}, context_in(""));
  resumed->load_state(state);
  for (auto [w, s] : {std::pair{straight.get(), &a}, std::pair{resumed.get(), &b}}) {
    w->write(s->frame(2, 2 * dt, 0, 1, 1e-7, {0, 0, 1}, {0, 0, 0.4}));
    w->finish(s->frame(3, 3 * dt, 0, 0, 0, {}, {0.1, 0, 0.8}), "completed");
  }
  Figures want, got;
  straight->report(want);
  resumed->report(got);
  EXPECT_NEAR(figure(got, "contact_time"), 2 * dt, 1e-12 * dt);
  EXPECT_EQ(figure(got, "impacts"), 1);
  ASSERT_EQ(got.all().size(), want.all().size());
  for (const auto& f : want.all()) EXPECT_EQ(figure(got, f.name.c_str()), f.value) << f.name;
}

// A contact still open at the end has no contact time (it is not reported,
// never a made-up number); a repeated final frame is counted once.
TEST(OutputImpact, OpenContactHasNoContactTime) {
  Scene s;
  auto w = make_writer<ImpactWriter>({}, context_in(""));
  w->write(s.frame(0, 0, 0, 1, 1e-7, {}));
  const Frame last = s.frame(1, 1e-6, 0, 1, 2e-7, {0, 0, 2});
  w->write(last);
  w->finish(last, "completed");
  Figures r;
  w->report(r);
  EXPECT_EQ(r.find("contact_time"), nullptr);
  EXPECT_EQ(figure(r, "impacts"), 1);
  EXPECT_EQ(figure(r, "max_overlap"), 2e-7);
  EXPECT_EQ(figure(r, "rebound_speed"), 0);  // particle 0 never moved
  EXPECT_EQ(r.find("rebound_angle"), nullptr);
}

// The rebound angle is measured from the given normal (any length).
TEST(OutputImpact, ReboundAngleFromTheGivenNormal) {
  Scene s;
  auto w = make_writer<ImpactWriter>({{"particle", "1"}, {"normal", "-2,0,0"}}, context_in(""));
  w->finish(s.frame(0, 0, 0, 0, 0, {}, {-1, 1, 0}), "completed");
  Figures r;
  w->report(r);
  EXPECT_NEAR(figure(r, "rebound_angle"), 45, 1e-12);
  EXPECT_NEAR(figure(r, "rebound_normal_speed"), 1, 1e-15);
}

// A particle index outside the scene is named with the accepted range.
TEST(OutputImpact, BadParticleIndexIsNamed) {
  Scene s;
  auto w = make_writer<ImpactWriter>({{"particle", "5"}}, context_in(""));
  try {
    w->write(s.frame(0, 0, 0, 0, 0, {}));
    FAIL() << "particle 5 of 2 was accepted";
  } catch (const ovoid::RunError& e) {
    EXPECT_NE(std::string(e.what()).find("particle = 5"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("0 to 2 - 1"), std::string::npos) << e.what();
  }
  EXPECT_THROW(make_writer<ImpactWriter>({{"normal", "0,0,0"}}, context_in("")), std::invalid_argument);
}

// With the scene's particle count known (the kernel sets it when it builds
// the scene), an id beyond it is refused at construction, so ovoid check
// finds it without running.
TEST(OutputImpact, ParticleBeyondTheSceneIsRefusedWhenBuilt) {
  ovoid::PluginContext ctx = context_in("");
  ctx.particle_count = 2;
  try {
    make_writer<ImpactWriter>({{"particle", "2"}}, ctx);
    FAIL() << "particle 2 of 2 was accepted";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("particle = 2 is not a particle of this scene; accepted: 0 to 1"),
              std::string::npos) << e.what();
  }
  EXPECT_NO_THROW(make_writer<ImpactWriter>({{"particle", "1"}}, ctx));
}

// The built plugin loads by name and declares its parameters.
TEST(OutputImpact, LoadsByName) {
  auto w = ovoid::testing::make_plugin<ovoid::Writer>("output", "impact", {{"particle", "0"}},
                                                      context_in(ovoid::testing::temp_dir("impact")));
  ASSERT_NE(w, nullptr);
}
