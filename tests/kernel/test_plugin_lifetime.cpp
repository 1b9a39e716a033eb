// An exception thrown inside a plugin carries the plugin's vtable and
// type_info: it must stay usable after the registry that loaded the plugin is
// gone (a registry local to a command dies while the exception unwinds).
#include <gtest/gtest.h>

#include <cmath>
#include <limits>

#include "ovoid/drag.hpp"
#include "ovoid/particles.hpp"
#include "ovoid_testing.hpp"
#include "plugins/registry.hpp"

using namespace ovoid;

TEST(PluginLifetime, ExceptionFromAPluginOutlivesItsRegistry) {
  std::string message;
  try {
    PluginRegistry registry({ovoid::testing::plugin_dir()});
    const PluginEntry& e = registry.require("drag", "wen-yu", "test");
    PluginContext ctx;
    ctx.gas_density = 1.2;
    ctx.gas_viscosity = 1.8e-5;
    auto law = registry.create_as<DragLaw>(e, ParamSet("drag", e.params, {}), ctx);
    ParticleStore store;
    store.types.push_back(ParticleType::make("probe", 1e-3, 1e-3, 1e-3, 1000));
    store.add(0, Vec3{});
    // a NaN porosity is refused inside the plugin with a RunError
    single_particle_drag(*law, DragContext{&store, GasProperties{1.2, 1.8e-5}}, 0, store.orientation[0],
                         Vec3{1, 0, 0}, std::numeric_limits<double>::quiet_NaN());
  } catch (const std::exception& e) {
    message = e.what();  // the registry and the law are gone here
  }
  EXPECT_NE(message.find("non-finite input"), std::string::npos) << message;
}

// The reproducer of the crash: Re far above every law's range. K overflows;
// the command names the argument and exits 2 (it crashed when the registry
// unloaded the law before the message was read).
TEST(PluginLifetime, DragAtAHugeReynoldsNumberIsRefusedNamingIt) {
  for (const std::vector<std::string>& extra : {std::vector<std::string>{"wen-yu"},
                                              std::vector<std::string>{"--compare"}}) {
    std::vector<std::string> args = {"drag"};
    args.insert(args.end(), extra.begin(), extra.end());
    for (const char* a : {"--shape", "0.001,0.001,0.001", "--angle", "0", "--re", "1,1e160"}) args.push_back(a);
    const auto r = ovoid::testing::run_ovoid(args);
    EXPECT_EQ(r.status, 2) << extra[0] << ": " << r.err;
    EXPECT_NE(r.err.find("--re 1e+160"), std::string::npos) << r.err;
    EXPECT_EQ(r.out, "") << "no half table";  // the row at Re = 1 is not printed alone
  }
  const auto ok = ovoid::testing::run_ovoid({"drag", "wen-yu", "--shape", "0.001,0.001,0.001", "--re", "1e6"});
  EXPECT_EQ(ok.status, 0) << ok.err;
}
