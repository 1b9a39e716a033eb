#include "study/study.hpp"

#include <algorithm>
#include <cmath>
#include <fstream>
#include <limits>
#include <sstream>

#include <boost/filesystem.hpp>
#include <nlohmann/json.hpp>

#include "core/text.hpp"
#include "ovoid/errors.hpp"
#include "ovoid/files.hpp"
#include "sim/kernel_sections.hpp"
#include "sim/simulation.hpp"
#include "sim/summary.hpp"

namespace ovoid::study {

namespace {
const char* kVaryExample = "e.g. --vary run.dt=4e-6,2e-6,1e-6,5e-7";

void parse_vary(const std::string& vary, StudyPlan& p) {
  if (vary.empty()) throw InputError(std::string("give the key to vary and its values: --vary section.key=V1,V2,... (") +
                                     kVaryExample + ")");
  const auto eq = vary.find('=');
  const std::string dotted = trim(vary.substr(0, eq));
  const auto dot = dotted.rfind('.');
  if (eq == std::string::npos || dot == std::string::npos || dot == 0 || dot + 1 == dotted.size())
    throw InputError("--vary " + vary + ": expected section.key=V1,V2,... (" + kVaryExample + ")");
  p.section = dotted.substr(0, dot);
  p.key = dotted.substr(dot + 1);
  p.value_text = split(vary.substr(eq + 1), ',');
  for (const auto& t : p.value_text) {
    double v = 0;
    if (!parse_double(t, v))
      throw InputError("--vary " + dotted + ": '" + t + "' is not a number; give comma-separated numbers (" +
                       kVaryExample + ")");
    if (!(v > 0))
      throw InputError("--vary " + dotted + ": " + t + " is not positive; the varied value is the h of the "
                       "observed order and of the log-log plot, so it must be > 0");
    if (std::find(p.values.begin(), p.values.end(), v) != p.values.end())
      throw InputError("--vary " + dotted + ": " + t + " is given twice; give each value once");
    p.values.push_back(v);
  }
  if (p.values.size() < 2)
    throw InputError("--vary " + dotted + ": give at least 2 values to compare (" + kVaryExample + ")");
}

// [study] quantities and reference, and --reference.
void parse_reference(const RawRunFile& file, const StudyOptions& o, StudyPlan& p) {
  if (!file.find("study"))
    throw InputError(file.path + " has no [study] section; add one naming the scene's quantities of interest "
                     "(summary.json keys) and, if known, their reference values, e.g.\n  [study]\n"
                     "  quantities = max_overlap\n  reference = 6.3e-5\n  reference_source = Hertz (Johnson 1985)");
  const ParamSet s = validate_section(file, "study", sections::study(), "the [study] section");
  for (const auto& q : split(s.text("quantities"), ','))
    if (!q.empty()) p.quantities.push_back(q);
  if (p.quantities.empty())
    throw InputError(file.where("study", "quantities") + " is empty; name at least one summary.json key");
  const std::string ref_text = trim(s.text("reference"));
  std::vector<double> analytic;
  const bool numbers = ref_text != "finest" && parse_doubles(ref_text, analytic);
  if (ref_text != "finest" && !numbers)
    throw InputError(file.where("study", "reference") + " = " + ref_text + ": expected 'finest' or "
                     "comma-separated numbers (one per quantity)");
  if (numbers && analytic.size() != p.quantities.size())
    throw InputError(file.where("study", "reference") + " gives " + std::to_string(analytic.size()) +
                     " values for " + std::to_string(p.quantities.size()) + " quantities (" +
                     join(p.quantities, ", ") + "); give one per quantity");
  const std::string source = trim(s.text("reference_source"));
  std::string mode = o.reference.empty() ? (numbers ? "analytic" : "finest") : o.reference;
  const std::string why = o.reference.empty() ? std::string(" (the default, as the run file gives ") +
                                                    (numbers ? "reference values)" : "no reference values)") : "";
  if (mode == "analytic") {
    if (!numbers)
      throw InputError("--reference analytic: " + file.where("study", "reference") + " is 'finest' or not given; "
                       "give reference = v1,v2,... (one per quantity) in the run file, or use --reference finest");
    p.reference_kind = "analytic";
    p.reference = analytic;
    p.reference_note = "analytic, from the run file's [study] reference" +
                       (source.empty() ? std::string() : " (" + source + ")") + why;
  } else if (mode == "finest") {
    p.reference_kind = "finest";
    p.reference_row = static_cast<std::size_t>(
        std::min_element(p.values.begin(), p.values.end()) - p.values.begin());
    p.reference_note = "finest run (" + p.dotted() + " = " + p.value_text[p.reference_row] +
                       "), which therefore has no error of its own" + why;
  } else {
    boost::system::error_code ec;
    if (!boost::filesystem::is_regular_file(mode, ec))
      throw InputError("--reference " + mode + ": not 'analytic', 'finest' or an existing summary.json file");
    std::ifstream in(mode);
    std::stringstream text;
    text << in.rdbuf();
    p.reference_kind = "file";
    p.reference = summary_values(text.str(), p.quantities, "--reference " + mode);
    p.reference_note = "the summary " + mode;
  }
}

void write_text(const std::string& path, const std::string& text) {
  replace_file_atomically(path, text);  // never through a planted link
}

RawRunFile at_value(const RawRunFile& file, const StudyPlan& plan, std::size_t i) {
  RawRunFile f = file;
  apply_overrides(f, {plan.dotted() + "=" + plan.value_text[i]});
  return f;
}

RunOptions run_options(const StudyPlan& plan, const StudyOptions& o, std::size_t i, const std::string& dir) {
  RunOptions r;
  r.threads = o.threads;
  r.threads_asked = o.threads_asked;
  r.threads_reason = o.threads_reason;
  r.output_dir = dir;
  r.overrides = o.sets;
  r.overrides.push_back(plan.dotted() + "=" + plan.value_text[i]);
  return r;
}

// Numeric leaves of a JSON value as dotted keys (for the message of a missing key).
void numeric_keys(const nlohmann::json& j, const std::string& prefix, std::vector<std::string>& out) {
  if (j.is_number()) { out.push_back(prefix); return; }
  if (!j.is_object()) return;
  for (auto it = j.begin(); it != j.end(); ++it)
    numeric_keys(it.value(), prefix.empty() ? it.key() : prefix + "." + it.key(), out);
}
}  // namespace

StudyPlan make_plan(const RawRunFile& file, const StudyOptions& o) {
  StudyPlan p;
  if (o.repeat < 1) throw InputError("--repeat must be at least 1");
  p.repeat = o.repeat;
  parse_vary(o.vary, p);
  parse_reference(file, o, p);
  return p;
}

std::size_t check_runs(const RawRunFile& file, PluginRegistry& registry, const StudyPlan& plan,
                       const StudyOptions& o) {
  std::size_t most = 0;
  for (std::size_t i = 0; i < plan.values.size(); ++i) {
    try {
      const auto sim = Simulation::build(at_value(file, plan, i), registry, run_options(plan, o, i, ""));
      most = std::max(most, static_cast<std::size_t>(sim->scene().planned_particles()));
    } catch (const InputError& e) {
      throw InputError("--vary " + plan.dotted() + " = " + plan.value_text[i] + ": " + e.what());
    }
  }
  return most;
}

std::vector<double> summary_values(const std::string& json_text, const std::vector<std::string>& keys,
                                   const std::string& what) {
  const nlohmann::json j = nlohmann::json::parse(json_text, nullptr, /*allow_exceptions=*/false);
  if (j.is_discarded() || !j.is_object()) throw InputError(what + ": not a summary.json (not a JSON object)");
  std::vector<double> out;
  for (const auto& key : keys) {
    const nlohmann::json* node = &j;
    for (const auto& part : split(key, '.')) {
      if (!node->is_object() || !node->contains(part)) { node = nullptr; break; }
      node = &(*node)[part];
    }
    if (!node || !node->is_number()) {
      std::vector<std::string> there;
      numeric_keys(j, "", there);
      throw InputError(what + ": no number at the quantity '" + key + "' ([study] quantities); "
                       "the numeric keys there are: " + join(there, ", "));
    }
    out.push_back(node->get<double>());
  }
  return out;
}

StudyResult run_study(const RawRunFile& file, PluginRegistry& registry, const StudyPlan& plan,
                      const StudyOptions& o, const std::function<std::string(std::size_t)>& run_dir,
                      const std::function<void(const StudyRow&)>& on_row) {
  StudyResult result;
  result.plan = plan;
  for (std::size_t i = 0; i < plan.values.size(); ++i) {
    const RawRunFile f = at_value(file, plan, i);
    const std::string dir = run_dir(i);
    const RunOptions options = run_options(plan, o, i, dir);
    StudyRow row;
    row.value = plan.values[i];
    row.value_text = plan.value_text[i];
    row.wall_seconds = std::numeric_limits<double>::infinity();
    std::string summary;
    for (int r = 0; r <= plan.repeat; ++r) {  // r = 0: warm-up, not timed
      auto sim = Simulation::build(f, registry, options);  // not timed
      try {
        row.status = sim->run([](double) {});
      } catch (const std::exception& e) {
        write_text(dir + "/summary.json", summary_json(*sim, std::string("error: ") + e.what(), options));
        const std::string where = plan.dotted() + " = " + row.value_text + " (" + dir + ")";
        if (dynamic_cast<const InputError*>(&e)) throw InputError(where + ": " + e.what());
        throw RunError("the run at " + where + " failed: " + e.what());
      }
      if (r > 0) row.wall_seconds = std::min(row.wall_seconds, sim->record().wall_seconds);
      if (r == plan.repeat) summary = summary_json(*sim, row.status, options);
    }
    write_text(dir + "/summary.json", summary);
    row.q = summary_values(summary, plan.quantities, dir + "/summary.json");
    result.rows.push_back(row);
    on_row(result.rows.back());
  }
  evaluate(result);
  return result;
}

std::optional<double> observed_order(double h_a, std::optional<double> e_a, double h_b, std::optional<double> e_b) {
  if (!e_a || !e_b || !(*e_a > 0) || !(*e_b > 0) || h_a == h_b) return std::nullopt;
  return std::log(*e_a / *e_b) / std::log(h_a / h_b);
}

void evaluate(StudyResult& res) {
  const StudyPlan& plan = res.plan;
  const bool finest = plan.reference_kind == "finest";
  const std::vector<double> ref = finest ? res.rows.at(plan.reference_row).q : plan.reference;
  res.absolute.assign(plan.quantities.size(), false);
  for (std::size_t k = 0; k < ref.size(); ++k) res.absolute[k] = ref[k] == 0;
  for (std::size_t i = 0; i < res.rows.size(); ++i) {
    StudyRow& row = res.rows[i];
    row.error.assign(plan.quantities.size(), std::nullopt);
    row.max_error.reset();
    if (!(finest && i == plan.reference_row))
      for (std::size_t k = 0; k < ref.size(); ++k) {
        const double e = std::abs(row.q[k] - ref[k]);
        row.error[k] = res.absolute[k] ? e : e / std::abs(ref[k]);
        row.max_error = std::max(row.max_error.value_or(0.0), *row.error[k]);
      }
    row.order = i == 0 ? std::nullopt
                       : observed_order(res.rows[i - 1].value, res.rows[i - 1].max_error, row.value, row.max_error);
  }
}

}  // namespace ovoid::study
