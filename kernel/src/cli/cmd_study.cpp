// ovoid study: error against run time over a sweep of one run-file value.
#include <iostream>

#include <boost/filesystem.hpp>

#include "cli/options.hpp"
#include "ovoid/files.hpp"
#include "plugins/registry.hpp"
#include "runfile/runfile.hpp"
#include "parallel/thread_binding.hpp"
#include "study/study.hpp"

namespace fs = boost::filesystem;

namespace ovoid::cli {

namespace {
void write_text(const fs::path& path, const std::string& text) {
  replace_file_atomically(path.string(), text);  // never through a planted link
}
}  // namespace

int cmd_study(const Args& args) {
  std::string file_path, out;
  std::vector<std::string> plugin_paths;
  study::StudyOptions o;
  bool force = false;
  po::options_description desc(
      "ovoid study FILE --vary section.key=V1,V2,... [--reference analytic|finest|FILE] [--repeat N] [--out DIR]\n"
      "            [--set section.key=value ...] [--threads N] [--plugin-path DIR] [--force]");
  desc.add_options()("help,h", "describe this command")
      ("file", po::value(&file_path), "run file (.ini) with a [study] section")
      ("vary", po::value(&o.vary), "the run-file key to vary and its values, e.g. run.dt=4e-6,2e-6,1e-6")
      ("reference", po::value(&o.reference), "analytic ([study] reference), finest (the smallest varied value) "
       "or a summary.json to compare against (default: analytic when the run file gives numbers, else finest)")
      ("repeat", po::value(&o.repeat)->default_value(1), "timed runs per value after one warm-up; the minimum counts")
      ("out,o", po::value(&out), "output folder (default: out/<run file stem>-study)")
      ("set", po::value(&o.sets)->composing(), "override a run-file value for every run: section.key=value")
      ("threads,t", po::value(&o.threads)->default_value(1), "OpenMP threads")
      ("plugin-path", po::value(&plugin_paths)->composing(), "folder to search for plugins first (repeatable)")
      ("force", po::bool_switch(&force), "write into an existing non-empty output folder");
  po::positional_options_description pos;
  pos.add("file", 1);
  po::variables_map vm;
  bool help = false;
  const std::string about =
      "Runs a scene once per value of one run-file key and reports, per run, the error of the [study]\n"
      "quantities against the reference, the wall time of Simulation::run and the observed order.\n"
      "Writes DIR/study.csv, DIR/study.svg and each run under DIR/runs/<index>/.";
  if (!parse_args(args, desc, pos, vm, about, help)) return 2;
  if (help) return 0;
  if (file_path.empty()) { std::cerr << "ovoid study: give the run file\n"; return 2; }
  if (const std::string bad = thread_count_problem(o.threads); !bad.empty()) {
    std::cerr << "ovoid study: --threads " << bad << "\n";
    return 2;
  }
  PluginRegistry registry(PluginRegistry::search_path(plugin_paths));
  RawRunFile file;
  study::StudyPlan plan;
  fs::path dir;
  try {
    file = read_run_file(file_path, o.sets);
    plan = study::make_plan(file, o);
    // As ovoid run does: a scene too small to gain runs on fewer threads.
    const ThreadChoice choice = threads_for_scene(o.threads, study::check_runs(file, registry, plan, o));
    o.threads_asked = o.threads;
    o.threads = choice.used;
    o.threads_reason = choice.why;
    if (!choice.why.empty())
      std::cerr << "ovoid study: --threads " << choice.asked << ": running on " << choice.used << " (" << choice.why
                << ")\n";
    set_threads(o.threads);
    dir = out.empty() ? fs::path(default_output_dir(file_path, "-study")) : fs::path(out);
    boost::system::error_code ec;
    if (fs::exists(dir, ec) && !fs::is_directory(dir, ec))
      throw InputError("--out " + dir.string() + " exists and is not a folder");
    if (fs::is_directory(dir, ec) && !fs::is_empty(dir, ec) && !force)
      throw InputError("output folder " + dir.string() + " exists and is not empty; choose another --out "
                       "or add --force to write into it");
    for (std::size_t i = 0; i < plan.values.size(); ++i) {
      fs::create_directories(dir / "runs" / std::to_string(i), ec);
      if (ec) throw InputError("cannot create " + (dir / "runs" / std::to_string(i)).string() + ": " + ec.message());
    }
  } catch (const InputError& e) {
    std::cerr << "ovoid study: " << e.what() << "\n";
    return 2;
  }
  std::cout << file_path << ": " << plan.dotted() << " over " << plan.values.size() << " values, "
            << plan.quantities.size() << " quantit" << (plan.quantities.size() == 1 ? "y" : "ies") << "; reference: "
            << plan.reference_note << "\n";
  study::StudyResult result;
  try {
    std::size_t n = 0;
    result = study::run_study(
        file, registry, plan, o, [&](std::size_t i) { return (dir / "runs" / std::to_string(i)).string(); },
        [&](const study::StudyRow& row) {
          std::cout << "  run " << ++n << "/" << plan.values.size() << ": " << plan.dotted() << " = "
                    << row.value_text << ", " << row.status << ", Simulation::run " << row.wall_seconds << " s\n"
                    << std::flush;
        });
  } catch (const InputError& e) {
    std::cerr << "ovoid study: " << e.what() << "\n";
    return 2;
  } catch (const RunError& e) {
    std::cerr << "ovoid study: " << e.what() << "\n";
    return 1;
  }
  std::cout << "\n" << study::table_text(result);
  write_text(dir / "study.csv", study::csv_text(result));
  write_text(dir / "study.svg", study::svg_text(result));
  std::cout << "\n  table: " << (dir / "study.csv").string() << "\n  plots: " << (dir / "study.svg").string()
            << "\n  runs:  " << (dir / "runs").string() << "/<index>/summary.json\n";
  return 0;
}

}  // namespace ovoid::cli
