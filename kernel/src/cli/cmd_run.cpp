// ovoid run / ovoid check.
#include <algorithm>
#include <cstdio>
#include <functional>
#include <fstream>
#include <iomanip>
#include <sstream>
#include <chrono>

#include <boost/filesystem.hpp>
#include <spdlog/spdlog.h>
#include <unistd.h>

#include "cli/options.hpp"
#include "ovoid/files.hpp"
#include "core/text.hpp"
#include "plugins/registry.hpp"
#include "runfile/runfile.hpp"
#include "core/binary_io.hpp"
#include "parallel/ranks/mpi_session.hpp"
#include "parallel/ranks/rank_domain.hpp"
#include "sim/simulation.hpp"
#include "sim/stop_signals.hpp"
#include "parallel/thread_binding.hpp"
#include "sim/summary.hpp"

namespace fs = boost::filesystem;

namespace ovoid::cli {

namespace {
struct Common {
  std::string file;
  std::vector<std::string> sets, plugin_paths;
};

void add_common(po::options_description& d, Common& c) {
  d.add_options()("help,h", "describe this command")
      ("file", po::value(&c.file), "run file (.ini)")
      ("set", po::value(&c.sets)->composing(), "override a run-file value: section.key=value (repeatable)")
      ("plugin-path", po::value(&c.plugin_paths)->composing(), "folder to search for plugins first (repeatable)");
}

// A file means itself; a folder its checkpoints, newest first (temporary
// files are ignored).
std::vector<std::string> checkpoint_files(const std::string& path) {
  boost::system::error_code ec;
  if (!fs::is_directory(path, ec)) {
    if (!fs::is_regular_file(path, ec)) throw InputError("--restart " + path + ": no such checkpoint file or folder");
    return {path};
  }
  std::vector<std::string> found;
  for (fs::directory_iterator it(path, ec), end; !ec && it != end; it.increment(ec)) {
    const std::string name = it->path().filename().string();
    if (name.rfind("checkpoint-", 0) == 0 && it->path().extension() == ".ovoid") found.push_back(it->path().string());
  }
  if (found.empty()) throw InputError("--restart " + path + ": the folder holds no checkpoint-*.ovoid file");
  std::sort(found.begin(), found.end(), [](const std::string& a, const std::string& b) {
    return fs::path(a).filename() > fs::path(b).filename();  // steps are zero-padded
  });
  return found;
}

fs::path checkpoint_folder(const std::string& path) {
  boost::system::error_code ec;
  return fs::is_directory(path, ec) ? fs::path(path) : fs::path(path).parent_path();
}

bool same_folder(fs::path a, const fs::path& b) {
  if (a.empty()) a = ".";
  boost::system::error_code ec;
  return fs::exists(a, ec) && fs::exists(b, ec) && fs::equivalent(a, b, ec) && !ec;
}

// Restores the newest checkpoint of `path` that is whole: one that is
// truncated or damaged (a run killed while the disk was full, a copy cut
// short) is passed over for the next older one, with a warning. Each try
// starts from a scene built anew, as a failed one may have read part of its
// state already. Anything else wrong (a contradicting run file) is refused.
void restore_checkpoint(std::unique_ptr<Simulation>& sim, const std::string& path,
                        const std::function<std::unique_ptr<Simulation>()>& rebuild) {
  const std::vector<std::string> files = checkpoint_files(path);
  std::vector<std::string> passed_over;
  for (std::size_t k = 0; k < files.size(); ++k) {
    std::ifstream in(files[k], std::ios::binary);
    try {
      if (!in) throw InputError("cannot be read");
      sim->restore(in);
      for (const auto& w : passed_over) sim->add_warning(w + "; restarted from " + files[k] + " instead");
      return;
    } catch (const DamagedCheckpoint& e) {
      if (k + 1 == files.size() || files.size() == 1) {
        std::string msg = "--restart " + files[k] + ": " + e.what();
        if (!passed_over.empty()) msg += " (and every newer one: " + join(passed_over, "; ") + ")";
        throw InputError(msg);
      }
      passed_over.push_back(files[k] + ": " + e.what());
      sim = rebuild();
    } catch (const InputError& e) {
      throw InputError("--restart " + files[k] + ": " + e.what());
    }
  }
}

std::string human_seconds(double s) {
  std::ostringstream o;
  if (s < 60) o << std::fixed << std::setprecision(1) << s << " s";
  else if (s < 3600) o << static_cast<int>(s / 60) << " min " << static_cast<int>(s) % 60 << " s";
  else o << std::fixed << std::setprecision(1) << s / 3600 << " h";
  return o.str();
}
}  // namespace

int cmd_check(const Args& args) {
  Common c;
  po::options_description desc("ovoid check FILE [--set section.key=value ...] [--plugin-path DIR]");
  add_common(desc, c);
  po::positional_options_description pos;
  pos.add("file", 1);
  po::variables_map vm;
  bool help = false;
  if (!parse_args(args, desc, pos, vm, "Validates a run file and prints the phase plan.", help)) return 2;
  if (help) return 0;
  if (c.file.empty()) { std::cerr << "ovoid check: give the run file\n"; return 2; }
  try {
    PluginRegistry registry(PluginRegistry::search_path(c.plugin_paths));
    const RawRunFile file = read_run_file(c.file, c.sets);
    RunOptions options;
    auto sim = Simulation::build(file, registry, options);
    sim->initial_forces();  // inserts particles: checks the insertion regions too
    std::cout << c.file << ": valid\n" << sim->plan();
  } catch (const InputError& e) {
    std::cerr << "ovoid check: " << e.what() << "\n";
    return 2;
  }
  return 0;
}

int cmd_run(const Args& args) {
  Common c;
  std::string out;
  int threads = 1;
  bool quiet = false, force = false;
  std::string restart;
  po::options_description desc(
      "ovoid run FILE [--set section.key=value ...] [--out DIR] [--threads N] [--quiet] [--force]");
  add_common(desc, c);
  desc.add_options()("out,o", po::value(&out), "output folder (default: out/<run name>)")
      ("threads,t", po::value(&threads)->default_value(1), "OpenMP threads")
      ("quiet,q", po::bool_switch(&quiet), "no progress display")
      ("force", po::bool_switch(&force), "write into an existing non-empty output folder")
      ("restart", po::value(&restart), "continue from a checkpoint file, or a folder's newest checkpoint");
  po::positional_options_description pos;
  pos.add("file", 1);
  po::variables_map vm;
  bool help = false;
  if (!parse_args(args, desc, pos, vm, "Runs a scenario.", help)) return 2;
  if (help) return 0;
  if (c.file.empty()) { std::cerr << "ovoid run: give the run file\n"; return 2; }
  if (const std::string bad = thread_count_problem(threads); !bad.empty()) {
    std::cerr << "ovoid run: --threads " << bad << "\n";
    return 2;
  }
  // Under mpirun the kernel starts MPI (and ends it on return): each rank
  // runs its brick of the scene; rank 0 writes the files.
  MpiSession mpi;
  if (const std::string why = MpiSession::problem(); !why.empty()) {
    std::cerr << "ovoid run: " << why << "\n";
    return 2;
  }
  const bool lead = MpiSession::rank() == 0;
  if (!lead) spdlog::set_level(spdlog::level::err);  // every rank parses the same file: its warnings once
  // From here on a stop signal ends the run with its summary, even one that
  // comes while the scene is built (sim/stop_signals.hpp).
  stop::install();
  ThreadBinding binding;
  PluginRegistry registry(PluginRegistry::search_path(c.plugin_paths));
  std::unique_ptr<Simulation> sim;
  RunOptions options;
  options.threads = options.threads_asked = threads;
  options.overrides = c.sets;
  fs::path dir;
  int refused = 0;  // exit status of a refusal on this rank
  try {
    const RawRunFile file = read_run_file(c.file, c.sets);
    dir = out.empty() ? fs::path(default_output_dir(c.file)) : fs::path(out);
    boost::system::error_code ec;
    if (fs::exists(dir, ec) && !fs::is_directory(dir, ec))
      throw InputError("--out " + dir.string() + " exists and is not a folder");
    // Validate fully before creating anything on disk: building writes
    // nothing (writers create their files at their first write).
    options.output_dir = dir.string();
    sim = Simulation::build(file, registry, options);
    if (restart.empty()) restart = sim->scene().restart_from;  // --restart wins over [run] restart
    if (!restart.empty() && sim->ranks())
      throw InputError("--restart " + restart + ": checkpoints are not read on several ranks yet (mpirun -np " +
                       std::to_string(MpiSession::size()) + "); continue the run without mpirun");
    const ThreadChoice choice = threads_for_scene(threads, static_cast<std::size_t>(sim->scene().planned_particles()));
    options.threads = choice.used;
    options.threads_reason = choice.why;
    binding = set_threads(options.threads);
    // Continuing a run in the folder its checkpoint is in is what --restart is for: no --force needed.
    const bool continues_here = !restart.empty() && same_folder(checkpoint_folder(restart), dir);
    if (lead && fs::is_directory(dir, ec) && !fs::is_empty(dir, ec) && !force && !continues_here)
      throw InputError("output folder " + dir.string() + " exists and is not empty; choose another --out, "
                       "add --force to write into it, or --restart " + dir.string() + " to continue its run");
    if (lead) fs::create_directories(dir, ec);
    if (lead && ec) throw InputError("cannot create output folder " + dir.string() + ": " + ec.message());
    if (!restart.empty())
      restore_checkpoint(sim, restart, [&] { return Simulation::build(file, registry, options); });
  } catch (const InputError& e) {
    std::cerr << "ovoid run: " << e.what() << "\n";
    refused = 2;
  }
  // On several ranks a refusal on one (its output folder) ends them all.
  if (sim && sim->ranks() && sim->ranks()->any(refused != 0)) {
    if (!refused) std::cerr << "ovoid run: rank 0 refused the run (its message above)\n";
    return 2;
  }
  if (refused) return refused;
  const SimState& state = sim->state();
  const RunRecord& record = sim->record();
  for (const auto& w : record.warnings) spdlog::warn("{}", w);
  if (!options.threads_reason.empty())
    spdlog::info("--threads {}: running on {} ({})", threads, options.threads, options.threads_reason);
  if (!quiet)
    spdlog::info("{}: {} of dt = {:.6g} s ({})", sim->scene().name, sim->steps_text(), state.dt, sim->scene().dt_reason);
  if (!quiet && binding.threads > 1) spdlog::info("{}", binding.summary);
  const bool tty = !quiet && lead && isatty(STDERR_FILENO);
  const auto t0 = std::chrono::steady_clock::now();
  auto progress = [&](double f) {
    if (!tty) return;
    const double wall = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    const double eta = f > 0 ? wall * (1 - f) / f : 0;
    const double rate = wall > 0 ? state.particles.size() * static_cast<double>(state.step) / wall : 0;
    std::fprintf(stderr, "\r%5.1f%%  t = %.4g s  wall %s  ETA %s  %.3g particle-steps/s   ", 100 * f, state.time,
                 human_seconds(wall).c_str(), human_seconds(eta).c_str(), rate);
  };
  std::string status;
  int code = 0;
  sim->set_stop_checks(stop::requested, stop::cut_short);
  try {
    status = sim->run(progress);
  } catch (const InputError& e) {
    status = std::string("error: ") + e.what();
    code = 2;
  } catch (const std::exception& e) {
    status = std::string("error: ") + e.what();
    code = 1;
  }
  if (tty) std::fprintf(stderr, "\n");
  const bool cut_short = stop::cut_short();
  if (cut_short)
    sim->add_warning("a second stop signal came while the run was ending: what was left of its final frame "
                     "and checkpoint was not written");
  // a signal now is still the same request: the summary is written regardless
  if (lead) replace_file_atomically((dir / "summary.json").string(), summary_json(*sim, status, options));
  stop::release();
  if (status == "interrupted") {  // the shell's convention: 128 + the signal
    const int sig = stop::first_signal();
    std::cerr << "ovoid run: interrupted by " << stop::name(sig) << " at step " << state.step << ", t = " << state.time
              << " s\n(summary" << (cut_short ? "" : ", final frame and, with [output.checkpoint], a checkpoint to "
                                                    "--restart from")
              << " in " << dir.string() << ")\n";
    return 128 + sig;
  }
  if (code != 0) {
    std::cerr << "ovoid run: " << status << "\n(summary and the files written so far are in " << dir.string() << ")\n";
    return code;
  }
  if (!quiet && lead) {
    const double wall = record.wall_seconds;
    const Figure* total = sim->ranks() ? record.monitors.find("particles") : nullptr;  // over the ranks
    const double count = total ? total->value : static_cast<double>(state.particles.size());
    std::cout << sim->scene().name << ": " << status << ", " << state.step << " steps, t = " << state.time << " s, "
              << count << " particles, wall " << human_seconds(wall) << ", " << std::setprecision(3)
              << (wall > 0 ? count * state.step / wall : 0) << " particle-steps/s\n  time by phase:";
    for (const auto& p : record.phases)
      std::cout << " " << p.name << " " << std::setprecision(3) << p.seconds << " s;";
    std::cout << "\n";
    if (const std::string note = sim->team_governor().note(); !note.empty()) std::cout << "  threads: " << note << "\n";
    std::cout << "  summary: " << (dir / "summary.json").string() << "\n";
  }
  return 0;
}

}  // namespace ovoid::cli
