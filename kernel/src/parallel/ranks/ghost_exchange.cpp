// Ghosts: at a list build each rank sends its neighbours copies of its
// owned particles within the neighbour cutoff of their bricks (every
// per-particle array); after every drift it sends the new position,
// orientation, velocity and angular velocity of the same particles, in the
// same order, into the same ghost slots.
#include <cstring>

#include "parallel/ranks/particle_pack.hpp"
#include "parallel/ranks/rank_domain.hpp"
#include "sim/simulation.hpp"

namespace ovoid {

void RankDomain::send_ghosts(Simulation& sim) {
  ParticleStore& p = sim.state_.particles;
  const std::size_t owned = p.size();  // no ghosts now
  const double c2 = cutoff_ * cutoff_;
  for (std::size_t k = 0; k < peers_.size(); ++k) {
    send_[k].clear();
    out_[k].assign(sizeof(std::uint64_t), 0);
  }
  for (std::size_t i = 0; i < owned; ++i)
    for (std::size_t k = 0; k < peers_.size(); ++k)
      if (grid_.distance2(p.position[i], peers_[k]) <= c2) {
        send_[k].push_back(static_cast<std::uint32_t>(i));
        pack::put_particle(out_[k], p, i);
      }
  for (std::size_t k = 0; k < peers_.size(); ++k) {
    const std::uint64_t n = send_[k].size();
    std::memcpy(out_[k].data(), &n, sizeof n);
  }
  comm_.exchange(peers_, out_, in_, false);
  for (std::size_t k = 0; k < peers_.size(); ++k) {
    recv_[k].clear();
    const char* at = in_[k].data();
    const auto n = pack::get<std::uint64_t>(at);
    for (std::uint64_t c = 0; c < n; ++c) {
      recv_[k].push_back(static_cast<std::uint32_t>(p.size()));
      pack::append_particle(at, p);
    }
  }
  p.set_owned(owned);
}

void RankDomain::refresh_ghosts(Simulation& sim) {
  ParticleStore& p = sim.state_.particles;
  for (std::size_t k = 0; k < peers_.size(); ++k) {
    out_[k].clear();
    for (std::uint32_t i : send_[k]) pack::put_motion(out_[k], p, i);
    in_[k].resize(recv_[k].size() * pack::kMotionBytes);
  }
  comm_.exchange(peers_, out_, in_, true);
  for (std::size_t k = 0; k < peers_.size(); ++k) {
    const char* at = in_[k].data();
    for (std::uint32_t i : recv_[k]) pack::get_motion(at, p, i);
  }
  ++refreshes_;
}

}  // namespace ovoid
