// The only calls to MPI in a step: every collective is one gather of a
// fixed-size row of figures per rank, whose first slot is a failure flag.
// A rank whose stage failed makes the same call with the flag set
// (announce_failure), so whatever collective the other ranks wait in, they
// learn of the failure there and end too: a failure never hangs a run.
// Point-to-point exchanges with neighbouring ranks (ghosts, migrants) only
// ever follow a gather that found no failure, with nothing between that
// can throw.
#pragma once
#include <array>
#include <cstdint>
#include <string>
#include <vector>

#include "ovoid/errors.hpp"

namespace ovoid {

// Another rank failed; its own message is in its log.
struct RankFailure : RunError {
  using RunError::RunError;
};

class RankComm {
 public:
  static constexpr int kSlots = 16;
  using Row = std::array<double, kSlots>;  // slot 0: this rank failed (1) or not (0)

  RankComm();
  int rank() const { return rank_; }
  int size() const { return size_; }

  // Every rank's row (rank order); throws RankFailure naming the first
  // failed rank when one failed. After a failure no collective is made.
  std::vector<Row> gather(Row mine);
  // The failing rank's side of whatever gather the others wait in.
  void announce_failure();
  bool failed() const { return failed_; }

  // Sums v over the ranks in place. Only directly after a gather that found
  // no failure (every rank then makes the same call).
  void sum(std::vector<double>& v);

  // Byte messages to and from each peer (peers symmetric: each lists the
  // other). sizes_known: `in` already holds the right sizes.
  void exchange(const std::vector<int>& peers, const std::vector<std::vector<char>>& out,
                std::vector<std::vector<char>>& in, bool sizes_known);

  // Figures of the communication: wall time in MPI calls, bytes sent.
  double seconds = 0;
  std::uint64_t bytes_sent = 0;
  std::uint64_t collectives = 0;

 private:
  int rank_ = 0, size_ = 1;
  bool failed_ = false;
};

}  // namespace ovoid
