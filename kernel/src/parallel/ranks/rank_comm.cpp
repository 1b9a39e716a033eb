#include "parallel/ranks/rank_comm.hpp"

#include <chrono>
#include <stdexcept>

#ifdef OVOID_HAVE_MPI
#include <mpi.h>
#endif

namespace ovoid {

namespace {
using Clock = std::chrono::steady_clock;
struct Timed {
  double& into;
  Clock::time_point t0 = Clock::now();
  ~Timed() { into += std::chrono::duration<double>(Clock::now() - t0).count(); }
};
#ifndef OVOID_HAVE_MPI
[[noreturn]] void no_mpi() { throw std::logic_error("ovoid was built without MPI (OVOID_MPI=OFF)"); }
#endif
}  // namespace

RankComm::RankComm() {
#ifdef OVOID_HAVE_MPI
  MPI_Comm_rank(MPI_COMM_WORLD, &rank_);
  MPI_Comm_size(MPI_COMM_WORLD, &size_);
#endif
}

std::vector<RankComm::Row> RankComm::gather(Row mine) {
  if (failed_) throw RankFailure("the run was already ended by a failure on another rank");
  std::vector<Row> all(static_cast<std::size_t>(size_));
#ifdef OVOID_HAVE_MPI
  {
    Timed t{seconds};
    MPI_Allgather(mine.data(), kSlots, MPI_DOUBLE, all.data(), kSlots, MPI_DOUBLE, MPI_COMM_WORLD);
  }
  ++collectives;
  bytes_sent += sizeof(Row);
#else
  (void)mine;
  no_mpi();
#endif
  for (int r = 0; r < size_; ++r)
    if (all[static_cast<std::size_t>(r)][0] != 0) {
      failed_ = true;
      throw RankFailure("rank " + std::to_string(r) + " failed (its message is in its own log); every rank ended");
    }
  return all;
}

void RankComm::announce_failure() {
  if (failed_) return;
  failed_ = true;
#ifdef OVOID_HAVE_MPI
  Row mine{};
  mine[0] = 1;
  std::vector<Row> all(static_cast<std::size_t>(size_));
  MPI_Allgather(mine.data(), kSlots, MPI_DOUBLE, all.data(), kSlots, MPI_DOUBLE, MPI_COMM_WORLD);
#endif
}

void RankComm::sum(std::vector<double>& v) {
#ifdef OVOID_HAVE_MPI
  Timed t{seconds};
  MPI_Allreduce(MPI_IN_PLACE, v.data(), static_cast<int>(v.size()), MPI_DOUBLE, MPI_SUM, MPI_COMM_WORLD);
  bytes_sent += v.size() * sizeof(double);
#else
  (void)v;
  no_mpi();
#endif
}

void RankComm::exchange(const std::vector<int>& peers, const std::vector<std::vector<char>>& out,
                        std::vector<std::vector<char>>& in, bool sizes_known) {
#ifdef OVOID_HAVE_MPI
  Timed t{seconds};
  const std::size_t n = peers.size();
  in.resize(n);
  std::vector<MPI_Request> req;
  req.reserve(2 * n);
  constexpr int kSizeTag = 71, kDataTag = 72;
  if (!sizes_known) {
    std::vector<std::uint64_t> out_size(n), in_size(n);
    for (std::size_t k = 0; k < n; ++k) {
      out_size[k] = out[k].size();
      req.emplace_back();
      MPI_Irecv(&in_size[k], 1, MPI_UINT64_T, peers[k], kSizeTag, MPI_COMM_WORLD, &req.back());
      req.emplace_back();
      MPI_Isend(&out_size[k], 1, MPI_UINT64_T, peers[k], kSizeTag, MPI_COMM_WORLD, &req.back());
    }
    MPI_Waitall(static_cast<int>(req.size()), req.data(), MPI_STATUSES_IGNORE);
    req.clear();
    for (std::size_t k = 0; k < n; ++k) in[k].resize(in_size[k]);
  }
  for (std::size_t k = 0; k < n; ++k) {
    req.emplace_back();
    MPI_Irecv(in[k].data(), static_cast<int>(in[k].size()), MPI_BYTE, peers[k], kDataTag, MPI_COMM_WORLD,
              &req.back());
    req.emplace_back();
    MPI_Isend(out[k].data(), static_cast<int>(out[k].size()), MPI_BYTE, peers[k], kDataTag, MPI_COMM_WORLD,
              &req.back());
    bytes_sent += out[k].size();
  }
  MPI_Waitall(static_cast<int>(req.size()), req.data(), MPI_STATUSES_IGNORE);
#else
  (void)peers; (void)out; (void)in; (void)sizes_known;
  no_mpi();
#endif
}

}  // namespace ovoid
