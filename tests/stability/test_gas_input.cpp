// Bad input in the gas and a fluid solver that cannot go on.
//  - Negative (or zero) gas viscosity or density: refused before the run
//    (exit 2), naming [gas] and the key.
//  - A coupling interval of 1000 steps with the fvm: it runs (see below),
//    or would stop with a RunError naming [fluid] coupling_interval or
//    iterations; never a NaN.
//  - A fluid solver that does not converge (fvm with iterations = 1 and a
//    tight tolerance): exit 1, summary.json status carries the solver's
//    message with the phase, step and [fluid] coupling_interval, and
//    fluid_failures = 1.
#include <gtest/gtest.h>

#include <cmath>

#include "stability_support.hpp"

using namespace ovoid;

namespace {
std::string bed(const std::string& fluid_extra, const std::string& gas = "") {
  return R"([run]
dt = auto
steps = 400
seed = 2
[domain]
lo = 0,0,0
hi = 0.01,0.003,0.04
[gas]
)" + gas + R"(
[type.glass]
semi_axes = 0.0005,0.0005,0.0005
density = 2500
restitution = 0.3
[insert.bed]
type = glass
count = 40
region_lo = 0,0,0
region_hi = 0.01,0.003,0.03
[contact]
model = hertz-mindlin
[fluid]
model = fvm
cells = 5,1,20
viscosity_model = laminar
superficial_velocity = 0.4
)" + fluid_extra + R"(
[drag]
model = di-felice
)";
}
}  // namespace

TEST(GasInput, NegativeOrZeroViscosityAndDensityAreRefused) {
  const std::pair<const char*, const char*> cases[] = {
      {"viscosity = -1.8e-5\n", "[gas] viscosity"}, {"viscosity = 0\n", "[gas] viscosity"},
      {"density = -1.2\n", "[gas] density"}, {"density = 0\n", "[gas] density"}};
  for (const auto& [gas, where] : cases) {
    const auto r = stability::run_text(bed("coupling_interval = 10\n", gas));
    EXPECT_EQ(r.status, 2) << gas;
    EXPECT_NE(r.err.find(where), std::string::npos) << r.err;
    EXPECT_NE(r.err.find("not accepted"), std::string::npos) << r.err;
    EXPECT_TRUE(r.summary.is_null());
  }
}

// Measured: the fvm is implicit and converges at a fluid dt of 0.0104 s: no
// error and no NaN, but the gas lags the particles (rms particle speed 0.030
// against 0.0013 m/s at interval 10). The pressure drop, set by the bed's
// weight, agrees within 25 %. A warning says the gas lags (a particle
// crosses more than half a cell per fluid step); none at interval 10.
TEST(GasInput, CouplingIntervalOfAThousandStepsNeverGivesNaN) {
  // dt given (what auto gave at 10-20 steps per contact): 1000 steps are a fluid dt of 0.01045 s.
  const std::vector<std::string> sets = {"run.steps=50000", "fluid.superficial_velocity=3", "run.dt=1.045e-5"};
  auto with = [&](const char* interval) {
    auto s = sets;
    s.push_back(std::string("fluid.coupling_interval=") + interval);
    return stability::run_text(bed(""), s);
  };
  const auto ref = with("10"), r = with("1000");
  ASSERT_EQ(ref.status, 0) << ref.err;
  const std::string status = r.summary.value("status", "");
  std::printf("coupling_interval 1000: exit %d, %s; pressure drop %.4g Pa (%.4g at 10), rms speed %.3g m/s (%.3g)\n",
              r.status, status.c_str(), r.summary.value("pressure_drop", NAN), ref.summary.value("pressure_drop", NAN),
              r.summary.value("rms_speed", NAN), ref.summary.value("rms_speed", NAN));
  EXPECT_EQ(r.summary.value("non_finite", 1), 0) << status;
  if (r.status == 0) {
    EXPECT_EQ(r.summary["fluid_solver"].value("fluid_steps", 0.0), 51);
    EXPECT_NEAR(r.summary.value("pressure_drop", NAN) / ref.summary.value("pressure_drop", NAN), 1.0, 0.25);
    EXPECT_TRUE(std::isfinite(r.summary.value("kinetic_energy", NAN)));
    const std::string lag = stability::warning_with(r.summary, "the gas lags the particles");
    EXPECT_NE(lag.find("lower [fluid] coupling_interval"), std::string::npos) << r.summary.dump(1);
    EXPECT_EQ(stability::warning_with(ref.summary, "the gas lags"), "") << "not at interval 10";
    std::printf("%s\n", lag.c_str());
  } else {
    EXPECT_EQ(r.status, 1);
    EXPECT_TRUE(status.find("[fluid] coupling_interval") != std::string::npos ||
                status.find("[fluid] iterations") != std::string::npos) << status;
  }
}

TEST(GasInput, NonConvergingFluidStopsWithRunErrorInTheSummary) {
  const auto r = stability::run_text(bed("coupling_interval = 10\niterations = 1\ntolerance = 1e-12\n"));
  EXPECT_EQ(r.status, 1) << r.err;
  const std::string status = r.summary.value("status", "");
  for (const char* part : {"error: fluid phase at step", "[fluid] coupling_interval = 10", "fvm:",
                           "raise [fluid] iterations"})
    EXPECT_NE(status.find(part), std::string::npos) << part << " in " << status;
  EXPECT_EQ(r.summary.value("fluid_failures", 0), 1);
  EXPECT_EQ(r.summary.value("non_finite", 1), 0);
  EXPECT_NE(r.err.find("fluid phase"), std::string::npos);  // said on the terminal too
}
