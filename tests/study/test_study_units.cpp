// The pieces of `ovoid study` on made-up numbers: error norms, observed
// order, summary look-up and the log-log plot.
#include <gtest/gtest.h>

#include <cmath>

#include "hertz_impact_scene.hpp"
#include "ovoid/errors.hpp"
#include "ovoid_testing.hpp"
#include "runfile/runfile.hpp"
#include "study/study.hpp"

using namespace ovoid::study;

namespace {
StudyResult made_up(const std::string& kind, const std::vector<double>& h, const std::vector<std::vector<double>>& q,
                    const std::vector<double>& reference) {
  StudyResult r;
  r.plan.section = "run";
  r.plan.key = "dt";
  r.plan.quantities = {"a", "b"};
  r.plan.reference_kind = kind;
  r.plan.reference = reference;
  r.plan.values = h;
  if (kind == "finest") r.plan.reference_row = std::min_element(h.begin(), h.end()) - h.begin();
  for (std::size_t i = 0; i < h.size(); ++i) {
    StudyRow row;
    row.value = h[i];
    row.value_text = std::to_string(h[i]);
    row.wall_seconds = 1.0 / h[i];
    row.q = q[i];
    r.rows.push_back(row);
  }
  return r;
}
}  // namespace

TEST(StudyUnits, ObservedOrderOfAKnownPowerLaw) {
  // e = 3 h^2: p = 2 for any pair; e = 3 h^0.5: p = 0.5.
  EXPECT_NEAR(*observed_order(0.4, 3 * 0.16, 0.1, 3 * 0.01), 2.0, 1e-12);
  EXPECT_NEAR(*observed_order(4, 3 * 2.0, 1, 3 * 1.0), 0.5, 1e-12);
  EXPECT_FALSE(observed_order(2, 1.0, 1, 0.0));            // zero error: no order
  EXPECT_FALSE(observed_order(2, 1.0, 1, std::nullopt));   // reference row
}

TEST(StudyUnits, RelativeErrorsMaxAndAbsoluteWhenTheReferenceIsZero) {
  // a -> 10 with error 10 h^2 (relative h^2); b -> 0 with error 0.5 h (absolute).
  StudyResult r = made_up("analytic", {0.2, 0.1, 0.05},
                          {{10 + 0.4, 0.1}, {10 + 0.1, 0.05}, {10 - 0.025, -0.025}}, {10, 0});
  evaluate(r);
  EXPECT_FALSE(r.absolute[0]);
  EXPECT_TRUE(r.absolute[1]);
  EXPECT_NEAR(*r.rows[0].error[0], 0.04, 1e-12);
  EXPECT_NEAR(*r.rows[0].error[1], 0.1, 1e-12);
  EXPECT_NEAR(*r.rows[0].max_error, 0.1, 1e-12);        // b dominates at coarse h
  EXPECT_NEAR(*r.rows[2].error[0], 0.0025, 1e-12);       // |q - q_ref| for a value below the reference
  EXPECT_NEAR(*r.rows[2].max_error, 0.025, 1e-12);
  EXPECT_FALSE(r.rows[0].order);
  EXPECT_NEAR(*r.rows[1].order, 1.0, 1e-9);              // the max error is b's, first order
  const std::string csv = csv_text(r);
  EXPECT_NE(csv.find("index,run.dt,wall_seconds,a,a_rel_error,b,b_abs_error,max_error,order\n"), std::string::npos)
      << csv;
  const std::string table = table_text(r);
  EXPECT_NE(table.find("absolute |q - q_ref| for b (reference 0)"), std::string::npos) << table;
}

TEST(StudyUnits, FinestIsTheSmallestValueWhateverTheOrder) {
  StudyResult r = made_up("finest", {0.1, 0.4, 0.2}, {{1.01, 2}, {1.16, 2}, {1.04, 2}}, {});
  evaluate(r);
  ASSERT_EQ(r.plan.reference_row, 0u);
  EXPECT_FALSE(r.rows[0].max_error);
  EXPECT_NEAR(*r.rows[1].error[0], 0.15 / 1.01, 1e-12);
  EXPECT_NEAR(*r.rows[2].error[0], 0.03 / 1.01, 1e-12);
  EXPECT_NEAR(*r.rows[1].error[1], 0.0, 1e-15);
  EXPECT_NEAR(*r.rows[2].order, std::log(5.0) / std::log(2.0), 1e-9);  // 0.15/0.03 over h 0.4/0.2
  EXPECT_NE(table_text(r).find("reference"), std::string::npos);
}

TEST(StudyUnits, SummaryValuesFollowDottedKeysAndNameWhatIsThere) {
  const std::string j = R"({"max_overlap": 2.5e-5, "status": "completed", "output": {"impact": {"contact_time": 1e-4}}})";
  const auto v = summary_values(j, {"max_overlap", "output.impact.contact_time"}, "s.json");
  EXPECT_EQ(v, (std::vector<double>{2.5e-5, 1e-4}));
  try {
    summary_values(j, {"output.impact.rebound"}, "s.json");
    FAIL() << "no error";
  } catch (const ovoid::InputError& e) {
    const std::string m = e.what();
    EXPECT_NE(m.find("'output.impact.rebound'"), std::string::npos) << m;
    EXPECT_NE(m.find("max_overlap, output.impact.contact_time"), std::string::npos) << m;
    EXPECT_EQ(m.find("status"), std::string::npos) << m;  // not a number
  }
  EXPECT_THROW(summary_values(j, {"status"}, "s.json"), ovoid::InputError);
  EXPECT_THROW(summary_values("not json", {"a"}, "s.json"), ovoid::InputError);
}

TEST(StudyUnits, ExampleSceneOfTheDocsIsTheTestedScene) {
  // tests/study/hertz-impact.ini (the scene of docs/study.md) against the generator of the tests.
  const study_test::HertzImpact s;
  const auto f = ovoid::read_run_file(ovoid::testing::source_dir() + "/tests/study/hertz-impact.ini", {});
  EXPECT_NEAR(std::stod(f.get("study", "reference")), s.delta_max(), 1e-12 * s.delta_max());
  EXPECT_NEAR(std::stod(f.get("run", "end_time")), s.end_time(), 1e-12 * s.end_time());
  EXPECT_NEAR(std::stod(f.get("run", "dt")), s.dt(40), 1e-12 * s.dt(40));
  const std::string z = f.get("particle.ball", "position").substr(f.get("particle.ball", "position").rfind(',') + 1);
  EXPECT_NEAR(std::stod(z), s.r + s.v0 * s.t_half(), 1e-15);
  EXPECT_EQ(f.get("type.glass", "youngs_modulus"), "1e8");
  EXPECT_EQ(f.get("type.glass", "density"), "2500");
}
