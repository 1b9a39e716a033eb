// The batch layout: a batch of several contacts, each vector a column per
// component and the history strided by the batch's capacity (as the kernel
// passes them), must give every contact exactly what it gets alone.
#include <gtest/gtest.h>

#include <cmath>
#include <vector>

#include "contact_test_scene.hpp"
#include "hertz_mindlin_model.hpp"
#include "ovoid_testing.hpp"

namespace {

using namespace ovoid;
using namespace ovoid::contact::testing;
using ovoid::contact::hertz::HertzMindlin;

// Contacts in the kernel's layout: column c of a vector at c * capacity, the
// history's element w at w * capacity (capacity > count, as in the kernel).
struct Columns {
  std::size_t capacity;
  std::vector<double> data;
  explicit Columns(std::size_t cap, int n) : capacity(cap), data(cap * static_cast<std::size_t>(n), 0.0) {}
  double* at(int c) { return data.data() + static_cast<std::size_t>(c) * capacity; }
  Vec3Arrays<double> vec(int c) { return {at(c), at(c + 1), at(c + 2)}; }
};

TEST(HertzMindlinBatch, ManyContactsMatchOneByOne) {
  // Reference: the same law on each contact alone (a batch of one, stride 1).
  // Tolerance 1e-12 relative: vector lanes and the scalar path may round
  // differently; a history read from another contact's slot (wrong stride)
  // changes the tangential force by ~100 %.
  ParticleStore s;
  s.types = {sphere_type("p", 1.85e-3, 950)};
  const int n = 7;  // six contacts of a chain; more than one vector's lanes
  for (int k = 0; k < n; ++k)
    s.add(0, {k * (3.7e-3 - 1e-5 * (1 + 0.3 * k)), 1e-4 * k, 0}, {},
          {0.01 * std::sin(k), 0.02 * std::cos(k), 0.003 * k}, {0.5 * k, -0.2, 0.1 * k});
  const int m = n - 1;
  HertzMindlin model = [] {
    ParamSpecs specs;
    HertzMindlin::declare(specs);
    return HertzMindlin(ParamSet("contact", specs, {}), PluginContext{});
  }();
  give_materials(model, {seed_material(0.5, 3.7e-5)});
  const double dt = 3.696e-5;
  std::vector<OneContact> alone(static_cast<std::size_t>(m));
  Columns cols(11, 9 + 3 + 2 + 3 + 9);  // normal, point, overlap r_star, history, outputs
  std::vector<std::uint32_t> is(static_cast<std::size_t>(m)), js(static_cast<std::size_t>(m));
  for (int k = 0; k < m; ++k) {
    OneContact& c = alone[static_cast<std::size_t>(k)];
    c.i = static_cast<std::uint32_t>(k);
    c.j = static_cast<std::uint32_t>(k + 1);
    ASSERT_TRUE(c.from_spheres(s));
    for (int w = 0; w < 3; ++w) c.history[w] = 1e-7 * (w + 1) * (k % 2 ? 1 : -1);
    is[static_cast<std::size_t>(k)] = c.i;
    js[static_cast<std::size_t>(k)] = c.j;
    cols.vec(0).set(static_cast<std::size_t>(k), c.normal);
    cols.vec(3).set(static_cast<std::size_t>(k), c.point);
    cols.at(6)[k] = c.overlap;
    cols.at(7)[k] = c.r_star;
    for (int w = 0; w < 3; ++w) cols.at(8 + w)[k] = c.history[w];
  }
  ContactBatch b;
  b.count = static_cast<std::size_t>(m);
  b.i = is.data();
  b.j = js.data();
  b.normal = {cols.at(0), cols.at(1), cols.at(2)};
  b.contact_point = {cols.at(3), cols.at(4), cols.at(5)};
  b.overlap = cols.at(6);
  b.r_star = cols.at(7);
  b.history = cols.at(8);
  b.history_stride = cols.capacity;
  b.force_on_i = cols.vec(11);
  b.torque_on_i = cols.vec(14);
  b.torque_on_j = cols.vec(17);
  model.compute({&s, dt}, b);
  for (int k = 0; k < m; ++k) {
    OneContact& c = alone[static_cast<std::size_t>(k)];
    model.compute({&s, dt}, c.batch());
    const auto kk = static_cast<std::size_t>(k);
    const double scale = norm(c.force);
    ASSERT_GT(norm(c.force - dot(c.force, c.normal) * c.normal), 1e-3 * scale);  // friction acts
    for (int d = 0; d < 3; ++d) {
      EXPECT_NEAR(b.force_on_i[kk][d], c.force[d], 1e-12 * scale) << "contact " << k;
      EXPECT_NEAR(b.torque_on_i[kk][d], c.torque_i[d], 1e-12 * scale * 1.85e-3) << "contact " << k;
      EXPECT_NEAR(b.torque_on_j[kk][d], c.torque_j[d], 1e-12 * scale * 1.85e-3) << "contact " << k;
      EXPECT_NEAR(b.history_of(kk)[d], c.history[d], 1e-12 * 1e-6) << "contact " << k;
    }
  }
}

}  // namespace
