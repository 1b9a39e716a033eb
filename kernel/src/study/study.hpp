// `ovoid study`: runs one scene once per value of a varied run-file key (a
// time-step or grid sweep) and reports, per run, the error of the scene's
// quantities of interest ([study] quantities, summary.json keys) against a
// reference, the wall time of Simulation::run and the observed order of
// convergence between successive values.
#pragma once
#include <cstddef>
#include <functional>
#include <optional>
#include <string>
#include <vector>

#include "runfile/runfile.hpp"

namespace ovoid {
class PluginRegistry;
}

namespace ovoid::study {

struct StudyOptions {
  std::string vary;                  // "section.key=V1,V2,..." as given to --vary
  std::string reference;             // "", "analytic", "finest" or a summary.json path
  int repeat = 1;                    // timed runs per value (after one warm-up run)
  int threads = 1;                   // threads each run uses
  int threads_asked = 1;             // --threads
  std::string threads_reason;        // why fewer were used than asked (threads_for_scene)
  std::vector<std::string> sets;     // --set overrides applied to every run
};

// What the sweep compares, settled from the run file and the options before
// anything runs (every InputError a plan can raise is raised here).
struct StudyPlan {
  static constexpr std::size_t npos = static_cast<std::size_t>(-1);
  std::string section, key;               // the varied key
  std::vector<std::string> value_text;    // values as given (written into the run files)
  std::vector<double> values;             // h: the varied values, > 0, distinct
  std::vector<std::string> quantities;    // summary.json keys (dotted)
  std::string reference_kind;             // "analytic", "finest" or "file"
  std::string reference_note;             // one line for the table and docs
  std::vector<double> reference;          // analytic or file values (empty for finest until run)
  std::size_t reference_row = npos;       // finest: the row that is the reference
  int repeat = 1;
  std::string dotted() const { return section + "." + key; }
};

struct StudyRow {
  std::string value_text;
  double value = 0;                       // h
  double wall_seconds = 0;                // min over the timed repeats of Simulation::run
  std::string status;                     // of the last run
  std::vector<double> q;                  // each quantity's value
  std::vector<std::optional<double>> error;  // relative (absolute when the reference is 0); none for the reference row
  std::optional<double> max_error;        // over the quantities that have an error
  std::optional<double> order;            // against the previous row
};

struct StudyResult {
  StudyPlan plan;
  std::vector<bool> absolute;             // per quantity: reference is 0, error is absolute
  std::vector<StudyRow> rows;
};

// Parses --vary, the [study] section and --reference; throws InputError with a
// message naming what is wrong and what is accepted.
StudyPlan make_plan(const RawRunFile& file, const StudyOptions& options);

// Builds (without running) the scene at every value, so that a key the scene
// does not accept, or a value it refuses, stops the study before any run.
// Returns the most particles any of the scenes will hold.
std::size_t check_runs(const RawRunFile& file, PluginRegistry& registry, const StudyPlan& plan,
                const StudyOptions& options);

// The numbers of a summary.json text at the dotted keys; a missing or
// non-numeric key is an InputError naming it and listing the numeric keys there.
std::vector<double> summary_values(const std::string& json_text, const std::vector<std::string>& keys,
                                   const std::string& what);

// Runs the sweep: each value into run_dir(index) (summary.json and the scene's
// writers' files). Timing covers Simulation::run only. on_row is called after
// each value with the row so far (values, wall time; errors come in evaluate).
// A run that fails throws RunError naming the value (its summary.json is kept).
StudyResult run_study(const RawRunFile& file, PluginRegistry& registry, const StudyPlan& plan,
                      const StudyOptions& options, const std::function<std::string(std::size_t)>& run_dir,
                      const std::function<void(const StudyRow&)>& on_row);

// Errors, max error and observed orders from the rows' values and the plan's
// reference (for finest: the row with the smallest h). Pure; safe to repeat.
void evaluate(StudyResult& result);

// Observed order between two rows: log(e_a/e_b) / log(h_a/h_b); none when an
// error is missing or zero.
std::optional<double> observed_order(double h_a, std::optional<double> e_a, double h_b, std::optional<double> e_b);

// Reports: the terminal table, study.csv, study.svg.
std::string table_text(const StudyResult& result);
std::string csv_text(const StudyResult& result);
std::string svg_text(const StudyResult& result);

}  // namespace ovoid::study
