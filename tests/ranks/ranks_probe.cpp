// Runs a scene step by step on the ranks it is launched on (mpirun, or one
// rank without it) and checks after every step that the particles over all
// ranks are exactly the scene's: their count per type (so the total mass)
// and the sums of their ids and squared ids (none lost, none doubled).
// Rank 0 writes what the tests compare with one rank (test_ranks.cpp):
//   ovoid_ranks_probe FILE STEPS OUT.json [--drive ID AMPLITUDE_M PERIOD_S]
//                                         [--fail RANK STEP]
#include <cmath>
#include <cstdlib>
#include <fstream>
#include <iostream>
#include <string>
#include <vector>

#include <mpi.h>
#include <nlohmann/json.hpp>

#include "parallel/ranks/mpi_session.hpp"
#include "parallel/thread_binding.hpp"
#include "parallel/ranks/rank_domain.hpp"
#include "plugins/registry.hpp"
#include "runfile/runfile.hpp"
#include "sim/simulation.hpp"

using namespace ovoid;

namespace {
bool several() { return MpiSession::size() > 1; }

void sum(std::vector<double>& v) {
  if (several()) MPI_Allreduce(MPI_IN_PLACE, v.data(), static_cast<int>(v.size()), MPI_DOUBLE, MPI_SUM, MPI_COMM_WORLD);
}
void sum(std::vector<std::uint64_t>& v) {
  if (several())
    MPI_Allreduce(MPI_IN_PLACE, v.data(), static_cast<int>(v.size()), MPI_UINT64_T, MPI_SUM, MPI_COMM_WORLD);
}

// Per type the owned count, then the sums of ids and of squared ids.
std::vector<std::uint64_t> census(const ParticleStore& p) {
  std::vector<std::uint64_t> c(p.types.size() + 2, 0);
  for (std::size_t i = 0; i < p.owned(); ++i) {
    ++c[p.type[i]];
    c[p.types.size()] += p.id[i];
    c[p.types.size() + 1] += p.id[i] * p.id[i];
  }
  sum(c);
  return c;
}

// Every owned particle's id and state, gathered to rank 0 (a test's check,
// not the step's).
nlohmann::json gather_particles(const ParticleStore& p) {
  std::vector<double> mine;
  for (std::size_t i = 0; i < p.owned(); ++i)
    mine.insert(mine.end(), {static_cast<double>(p.id[i]), p.position[i].x, p.position[i].y, p.position[i].z,
                             p.velocity[i].x, p.velocity[i].y, p.velocity[i].z});
  std::vector<double> all = mine;
  if (several()) {
    int n = static_cast<int>(mine.size());
    std::vector<int> counts(static_cast<std::size_t>(MpiSession::size())), at(counts.size(), 0);
    MPI_Gather(&n, 1, MPI_INT, counts.data(), 1, MPI_INT, 0, MPI_COMM_WORLD);
    int total = 0;
    for (std::size_t r = 0; r < counts.size(); ++r) { at[r] = total; total += counts[r]; }
    all.resize(static_cast<std::size_t>(total));
    MPI_Gatherv(mine.data(), n, MPI_DOUBLE, all.data(), counts.data(), at.data(), MPI_DOUBLE, 0, MPI_COMM_WORLD);
  }
  nlohmann::json out = nlohmann::json::object();
  for (std::size_t k = 0; k + 6 < all.size(); k += 7)
    out[std::to_string(static_cast<std::uint64_t>(all[k]))] = {all[k + 1], all[k + 2], all[k + 3],
                                                               all[k + 4], all[k + 5], all[k + 6]};
  return out;
}
}  // namespace

int main(int argc, char** argv) {
  if (argc < 4) {
    std::cerr << "usage: ovoid_ranks_probe FILE STEPS OUT.json [--drive ID A T] [--fail RANK STEP]\n";
    return 2;
  }
  MpiSession mpi;
  set_threads(1);  // one thread per rank: the ranks are what is tested
  const std::string file = argv[1], out_path = argv[3];
  const auto steps = std::stoull(argv[2]);
  long drive_id = -1, fail_rank = -1, fail_step = -1;
  double amplitude = 0, period = 1;
  for (int a = 4; a < argc; ++a) {
    const std::string k = argv[a];
    if (k == "--drive" && a + 3 < argc) {
      drive_id = std::stol(argv[++a]);
      amplitude = std::stod(argv[++a]);
      period = std::stod(argv[++a]);
    } else if (k == "--fail" && a + 2 < argc) {
      fail_rank = std::stol(argv[++a]);
      fail_step = std::stol(argv[++a]);
    }
  }
  const bool lead = MpiSession::rank() == 0;
  nlohmann::json result;
  result["ranks"] = MpiSession::size();
  int status = 0;
  std::unique_ptr<Simulation> sim;
  try {
    PluginRegistry registry(PluginRegistry::search_path({}));
    RunOptions options;
    sim = Simulation::build(read_run_file(file, {}), registry, options);
    sim->initial_forces();
    if (sim->ranks()) sim->ranks()->any(false);
    const std::vector<std::uint64_t> expected = census(sim->state().particles);
    result["census"] = expected;
    std::uint64_t mismatches = 0;
    std::vector<double> force_x, owner;
    const double omega = 2 * M_PI / period;
    for (std::uint64_t s = 0; s < steps; ++s) {
      ParticleStore& p = sim->particles_mut();
      if (drive_id >= 0) {  // the driver's x velocity, set on its owner
        const std::size_t i = p.index_of(static_cast<std::uint64_t>(drive_id));
        if (i < p.owned()) p.velocity[i].x = amplitude * omega * std::cos(omega * sim->state().time);
      }
      if (static_cast<long>(s) == fail_step && MpiSession::rank() == fail_rank) {
        // as a failing stage would: the others must end at their next exchange
        sim->ranks()->fail(std::runtime_error("probe: a failure on this rank"));
        result["failed_here"] = true;
        status = 1;
        break;
      }
      sim->advance(1);
      // The probe's own sums follow a gather that would carry another
      // rank's failure, as the kernel's exchanges do (rank_comm.hpp).
      if (sim->ranks()) sim->ranks()->any(false);
      if (census(sim->state().particles) != expected) ++mismatches;
      if (drive_id >= 0) {
        const std::size_t i = p.index_of(static_cast<std::uint64_t>(drive_id));
        std::vector<double> f{i < p.owned() ? p.contact_force[i].x : 0.0,
                              i < p.owned() ? static_cast<double>(MpiSession::rank()) : 0.0};
        sum(f);
        force_x.push_back(f[0]);
        owner.push_back(f[1]);
      }
    }
    if (status == 0) {
      if (sim->ranks()) sim->ranks()->any(false);
      result["census_mismatches"] = mismatches;
      result["force_x"] = force_x;
      result["owner"] = owner;
      sim->compute_monitors();
      result["contacts"] = sim->record().monitors.find("contacts")->value;
      result["wall_contacts"] = sim->record().monitors.find("wall_contacts")->value;
      if (const Figure* eps = sim->record().monitors.find("porosity")) result["porosity"] = eps->value;
      result["bed_height"] = sim->record().monitors.find("bed_height")->value;
      result["kinetic_energy"] = sim->record().monitors.find("kinetic_energy")->value;
      std::vector<double> owned(static_cast<std::size_t>(MpiSession::size()), 0.0);
      owned[static_cast<std::size_t>(MpiSession::rank())] = static_cast<double>(sim->state().particles.owned());
      sum(owned);
      result["owned_per_rank"] = owned;
      result["particles"] = gather_particles(sim->state().particles);
      if (sim->ranks()) {  // the decomposition's own figures (summary.json's "ranks")
        sim->ranks()->gather_figures(*sim);
        nlohmann::ordered_json summary;
        sim->ranks()->summarise(sim->state().particles, summary);
        result["recuts"] = summary["ranks"]["recuts"];
        result["migrated"] = summary["ranks"]["migrated"];
      }
    }
  } catch (const RankFailure& e) {
    result["rank_failure"] = e.what();
    result["failure_step"] = sim ? sim->state().step : 0;
    status = 1;
  } catch (const std::exception& e) {
    std::cerr << "ovoid_ranks_probe: " << e.what() << "\n";
    if (sim && sim->ranks()) sim->ranks()->fail(e);
    return dynamic_cast<const InputError*>(&e) ? 2 : 1;
  }
  if (lead || result.contains("failed_here")) {
    std::ofstream(lead ? out_path : out_path + ".rank" + std::to_string(MpiSession::rank())) << result.dump() << "\n";
  }
  return status;
}
