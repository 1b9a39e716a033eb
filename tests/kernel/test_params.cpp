// Parameter declarations: value checks and the suggestion of near names.
#include <gtest/gtest.h>

#include "core/text.hpp"
#include "ovoid/params.hpp"
#include "ovoid/schedule.hpp"

using namespace ovoid;

TEST(Params, RealRangeIsInclusiveUnlessExclusive) {
  const ParamSpec p = real("e", "0.5", "-", "restitution").range(0, 1);
  EXPECT_EQ(check_value(p, "0"), "");
  EXPECT_EQ(check_value(p, "1"), "");
  EXPECT_NE(check_value(p, "1.01"), "");
  EXPECT_NE(check_value(p, "abc"), "");
  EXPECT_NE(check_value(p, "nan"), "");
  EXPECT_NE(check_value(p, "inf"), "");
  const ParamSpec q = real("E", "1e7", "Pa", "modulus").positive();
  EXPECT_NE(check_value(q, "0"), "");
  EXPECT_EQ(check_value(q, "2e11"), "");
}

TEST(Params, AutoOnlyWhereDeclared) {
  EXPECT_EQ(check_value(real("dt", "auto", "s", "").positive().allow_auto(), "auto"), "");
  EXPECT_NE(check_value(real("dt", "1", "s", "").positive(), "auto"), "");
}

TEST(Params, Vec3NeedsThreeNumbers) {
  const ParamSpec v = vec3("lo", "", "m", "");
  EXPECT_EQ(check_value(v, "0, 0.1, -2"), "");
  EXPECT_NE(check_value(v, "0, 0.1"), "");
  EXPECT_NE(check_value(v, "0, x, 1"), "");
}

TEST(Params, IntegerAndBoolAndChoice) {
  EXPECT_EQ(check_value(integer("n", "1", "").at_least(1), "1e6"), "");
  EXPECT_NE(check_value(integer("n", "1", "").at_least(1), "0"), "");
  EXPECT_NE(check_value(integer("n", "1", ""), "1.5"), "");
  EXPECT_EQ(check_value(boolean("b", "true", ""), "off"), "");
  EXPECT_NE(check_value(boolean("b", "true", ""), "maybe"), "");
  const ParamSpec c = choice("m", "paper", {"paper", "seed"}, "");
  EXPECT_EQ(check_value(c, "seed"), "");
  EXPECT_NE(check_value(c, "sed").find("paper, seed"), std::string::npos);
}

TEST(Params, DefaultsAreFilledAndGettersConvert) {
  ParamSpecs specs = {real("a", "150", "-", ""), vec3("g", "0,0,-9.81", "m/s^2", "")};
  ParamSet s("drag", specs, {{"a", "102.93"}});
  EXPECT_DOUBLE_EQ(s.real("a"), 102.93);
  EXPECT_DOUBLE_EQ(s.vec3("g").z, -9.81);
  EXPECT_THROW(s.real("missing"), std::invalid_argument);
}

TEST(Text, NearestFindsOneTypoButNotUnrelatedWords) {
  EXPECT_EQ(nearest("coupling_intervall", {"coupling_interval", "model"}), "coupling_interval");
  EXPECT_EQ(nearest("densty", {"density", "viscosity"}), "density");
  EXPECT_EQ(nearest("zzzzzz", {"density", "viscosity"}), "");
}

TEST(Schedule, PiecewiseLinearAndConstantOutside) {
  const TimeSchedule s = TimeSchedule::parse("0:0.5, 2:1.5, 4:0.5");
  EXPECT_DOUBLE_EQ(s.at(-1), 0.5);
  EXPECT_DOUBLE_EQ(s.at(1), 1.0);
  EXPECT_DOUBLE_EQ(s.at(3), 1.0);
  EXPECT_DOUBLE_EQ(s.at(10), 0.5);
  EXPECT_DOUBLE_EQ(TimeSchedule::parse("2.5").at(7), 2.5);
  EXPECT_THROW(TimeSchedule::parse("1:0, 1:2"), std::invalid_argument);
  EXPECT_THROW(TimeSchedule::parse("1-2"), std::invalid_argument);
}
