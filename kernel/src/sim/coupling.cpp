#include "sim/coupling.hpp"

#include <algorithm>
#include <cmath>

#include "core/binary_io.hpp"
#include "core/renumber.hpp"

namespace ovoid {

void Coupling::configure(int samples_per_axis, double porosity_floor, double smoothing_width) {
  samples_ = samples_per_axis;
  floor_ = porosity_floor;
  smoothing_width_ = smoothing_width;
}

std::size_t Coupling::bytes() const {
  auto cap = [](const auto& v) { return v.capacity() * sizeof(v[0]); };
  std::size_t b = cap(pressure_force_) + cap(slip_);
  for (const RangePart& r : parts_)
    b += cap(r.first) + cap(r.cell) + cap(r.weight) + cap(r.solid) + cap(r.beta) + cap(r.momentum);
  return b;
}

namespace {
// Points of an n^3 grid over [-1,1]^3 that fall inside the unit sphere,
// scaled to the semi-axes: equal-volume samples of the ellipsoid.
std::vector<Vec3> body_samples(const ParticleType& t, int n) {
  std::vector<Vec3> pts;
  for (int i = 0; i < n; ++i)
    for (int j = 0; j < n; ++j)
      for (int k = 0; k < n; ++k) {
        const Vec3 u{-1 + (2 * i + 1.0) / n, -1 + (2 * j + 1.0) / n, -1 + (2 * k + 1.0) / n};
        if (norm2(u) <= 1.0) pts.push_back({u.x * t.a, u.y * t.b, u.z * t.c});
      }
  if (pts.empty()) pts.push_back({});
  return pts;
}

int cell_along(double x, double lo, double h, int n) {
  return std::clamp(static_cast<int>(std::floor((x - lo) / h)), 0, n - 1);
}
}  // namespace

// The cut the loops run on without a team: one range over all particles.
const ParticleRanges& Coupling::one_range(std::size_t n) {
  if (!one_range_.fits(n, 1)) one_range_.balance(n, nullptr, nullptr, 1);
  return one_range_;
}

void Coupling::particles_to_cells(ParticleStore& p, CellStore& cells, DragLaw& drag, const GasProperties& gas,
                                  CouplingStats& stats) {
  Team alone(one_range(p.size()));
  particles_to_cells(p, cells, drag, gas, stats, alone);
}

void Coupling::cells_to_particles(ParticleStore& p, CellStore& cells) {
  Team alone(one_range(p.size()));
  cells_to_particles(p, cells, alone);
}

void Coupling::build_weights(const ParticleStore& p, const CellStore& cells, RangePart& part,
                             std::size_t end) const {
  const std::size_t begin = part.begin;
  part.first.assign(end - begin + 1, 0);
  part.cell.clear();
  part.weight.clear();
  std::vector<std::pair<std::uint32_t, double>> local;
  for (std::size_t i = begin; i < end; ++i) {
    part.first[i - begin] = static_cast<std::uint32_t>(part.cell.size());
    const auto& samples = type_samples_[p.type[i]];
    const double w = 1.0 / samples.size();
    local.clear();
    for (const Vec3& s : samples) {
      const Vec3 x = p.position[i] + rotate(p.orientation[i], s);
      const auto c = static_cast<std::uint32_t>(cells.index(
          cell_along(x.x, cells.lo.x, cells.spacing.x, cells.nx),
          cell_along(x.y, cells.lo.y, cells.spacing.y, cells.ny),
          cell_along(x.z, cells.lo.z, cells.spacing.z, cells.nz)));
      auto it = std::find_if(local.begin(), local.end(), [c](const auto& e) { return e.first == c; });
      if (it == local.end()) local.emplace_back(c, w);
      else it->second += w;
    }
    for (const auto& [c, wc] : local) { part.cell.push_back(c); part.weight.push_back(wc); }
  }
  part.first[end - begin] = static_cast<std::uint32_t>(part.cell.size());
}

void Coupling::smooth(CellStore& cells, std::vector<double>& solid) const {  // solid: any cell field
  // Explicit diffusion of the solid fraction with zero-flux boundaries: the
  // total solid volume is conserved exactly; width ~ sqrt(2 D t).
  const double h2 = std::min({cells.spacing.x * cells.spacing.x,
                              cells.ny > 1 ? cells.spacing.y * cells.spacing.y : 1e300,
                              cells.spacing.z * cells.spacing.z});
  const double dim = cells.ny > 1 ? 3 : 2;
  const double step = 0.9 * h2 / (2 * dim);  // stable diffusion "time" per sweep (D = 1)
  const int sweeps = std::max(1, static_cast<int>(std::ceil(0.5 * smoothing_width_ * smoothing_width_ / step)));
  const double dt = 0.5 * smoothing_width_ * smoothing_width_ / sweeps;
  std::vector<double> next(solid.size());
  for (int s = 0; s < sweeps; ++s) {
    for (int k = 0; k < cells.nz; ++k)
      for (int j = 0; j < cells.ny; ++j)
        for (int i = 0; i < cells.nx; ++i) {
          const std::size_t c = cells.index(i, j, k);
          double lap = 0;
          auto add = [&](int ii, int jj, int kk, double h) {
            if (ii < 0 || jj < 0 || kk < 0 || ii >= cells.nx || jj >= cells.ny || kk >= cells.nz) return;
            lap += (solid[cells.index(ii, jj, kk)] - solid[c]) / (h * h);
          };
          add(i - 1, j, k, cells.spacing.x); add(i + 1, j, k, cells.spacing.x);
          add(i, j - 1, k, cells.spacing.y); add(i, j + 1, k, cells.spacing.y);
          add(i, j, k - 1, cells.spacing.z); add(i, j, k + 1, cells.spacing.z);
          next[c] = solid[c] + dt * lap;
        }
    solid.swap(next);
  }
}

void Coupling::smooth(CellStore& cells, std::vector<Vec3>& field) const {
  std::vector<double> c(field.size());
  for (int k = 0; k < 3; ++k) {
    for (std::size_t i = 0; i < field.size(); ++i) c[i] = field[i][k];
    smooth(cells, c);
    for (std::size_t i = 0; i < field.size(); ++i) field[i][k] = c[i];
  }
}

// The gas as the particles see it: with smoothing, the same (symmetric)
// diffusion operator D that spread the particle fields, so that the drag the
// gas gives equals the drag the particles get: (D b).u = b.(D u).
const std::vector<Vec3>& Coupling::seen_by_particles(CellStore& cells, const std::vector<Vec3>& field) {
  if (smoothing_width_ <= 0) return field;
  smoothed_ = field;
  smooth(cells, smoothed_);
  return smoothed_;
}

namespace {
// sum[c] = the parts' field[c] added in part order (the first part's as it is).
template <class T, class Field>
void add_parts(std::vector<T>& sum, const std::vector<Field>& parts, std::vector<T> Field::*field) {
  sum = parts.front().*field;
  for (std::size_t r = 1; r < parts.size(); ++r) {
    const std::vector<T>& add = parts[r].*field;
    for (std::size_t c = 0; c < sum.size(); ++c) sum[c] += add[c];
  }
}
}  // namespace

// The solid fraction summed over the ranges, smoothed, into the cells'
// porosity (clamped at the floor, counted).
void Coupling::cell_porosity(CellStore& cells, CouplingStats& stats) {
  std::vector<double> solid;
  add_parts(solid, parts_, &RangePart::solid);
  cells.solid_fraction_raw = solid;
  if (smoothing_width_ > 0) smooth(cells, solid);
  stats.min_porosity = 1;
  stats.max_porosity = 0;
  for (std::size_t c = 0; c < cells.size(); ++c) {
    const double eps = 1.0 - solid[c];
    stats.min_porosity = std::min(stats.min_porosity, eps);
    stats.max_porosity = std::max(stats.max_porosity, eps);
    if (eps < floor_) ++stats.porosity_clamps;
    cells.porosity[c] = std::clamp(eps, floor_, 1.0);
  }
}

void Coupling::particles_to_cells(ParticleStore& p, CellStore& cells, DragLaw& drag, const GasProperties& gas,
                                  CouplingStats& stats, Team& team) {
  const std::size_t n = p.owned();
  const double inv_cell_volume = 1.0 / cells.cell_volume;
  team.once([&] {
    if (type_samples_.size() != p.types.size()) {
      type_samples_.clear();
      for (const auto& t : p.types) type_samples_.push_back(body_samples(t, samples_));
    }
    parts_.resize(static_cast<std::size_t>(team.ranges().count()));
  });
  // Weights and each range's solid volume per cell.
  team.each_range([&](int r, std::size_t begin, std::size_t end) {
    RangePart& part = parts_[static_cast<std::size_t>(r)];
    part.begin = std::min(begin, n);
    build_weights(p, cells, part, std::min(end, n));
    part.solid.assign(cells.size(), 0.0);
    for (std::size_t i = part.begin; i < std::min(end, n); ++i) {
      const double vol = p.types[p.type[i]].volume / cells.cell_volume;
      for (std::uint32_t k = part.first[i - part.begin]; k < part.first[i - part.begin + 1]; ++k)
        part.solid[part.cell[k]] += part.weight[k] * vol;
    }
  });
  team.once([&] {
    cell_porosity(cells, stats);
    slip_.resize(n);
    gas_seen_ = &seen_by_particles(cells, cells.gas_velocity);
    drag.prepare(DragContext{&p, gas});
  });
  // Porosity and slip at each particle, then the drag law on the range.
  team.each_range([&](int r, std::size_t, std::size_t end) {
    RangePart& part = parts_[static_cast<std::size_t>(r)];
    const std::vector<Vec3>& gas_u = *gas_seen_;
    for (std::size_t i = part.begin; i < std::min(end, n); ++i) {
      double eps = 0;
      Vec3 u;
      for (std::uint32_t k = part.first[i - part.begin]; k < part.first[i - part.begin + 1]; ++k) {
        eps += part.weight[k] * cells.porosity[part.cell[k]];
        u += part.weight[k] * gas_u[part.cell[k]];
      }
      p.porosity[i] = eps;
      p.gas_velocity[i] = u;
      slip_[i] = u - p.velocity[i];
    }
    const std::size_t b = part.begin;
    DragBatch batch;
    batch.count = std::min(end, n) - b;
    batch.type = p.type.data() + b;
    batch.orientation = p.orientation.data() + b;
    batch.slip_velocity = slip_.data() + b;
    batch.porosity = p.porosity.data() + b;
    batch.drag_coefficient = p.drag_coefficient.data() + b;
    part.drag = DragTally{};
    batch.tally = &part.drag;
    drag.compute(DragContext{&p, gas}, batch);
  });
  team.each_range([&](int r, std::size_t, std::size_t end) {
    RangePart& part = parts_[static_cast<std::size_t>(r)];
    part.beta.assign(cells.size(), 0.0);
    part.momentum.assign(cells.size(), Vec3{});
    for (std::size_t i = part.begin; i < std::min(end, n); ++i) {
      const double K = p.drag_coefficient[i];
      for (std::uint32_t k = part.first[i - part.begin]; k < part.first[i - part.begin + 1]; ++k) {
        const double wk = part.weight[k] * K * inv_cell_volume;
        part.beta[part.cell[k]] += wk;
        part.momentum[part.cell[k]] += wk * p.velocity[i];
      }
    }
  });
  team.once([&] {
    drag_tally_ = DragTally{};
    for (const RangePart& part : parts_) drag_tally_.add(part.drag);
    add_parts(cells.drag_beta, parts_, &RangePart::beta);
    add_parts(cells.drag_solid_momentum, parts_, &RangePart::momentum);
    if (smoothing_width_ > 0) {  // the drag is spread like the solid volume
      smooth(cells, cells.drag_beta);
      smooth(cells, cells.drag_solid_momentum);
    }
  });
}

void Coupling::cells_to_particles(ParticleStore& p, CellStore& cells, Team& team) {
  const std::size_t n = p.owned();
  team.once([&] {
    pressure_force_.resize(n);
    grad_p_seen_ = seen_by_particles(cells, cells.pressure_gradient);
    gas_seen_ = &seen_by_particles(cells, cells.gas_velocity);
  });
  team.each_range([&](int r, std::size_t, std::size_t end) {
    const RangePart& part = parts_[static_cast<std::size_t>(r)];
    const std::vector<Vec3>& gas_u = *gas_seen_;
    for (std::size_t i = part.begin; i < std::min(end, n); ++i) {
      Vec3 u, grad;
      for (std::uint32_t k = part.first[i - part.begin]; k < part.first[i - part.begin + 1]; ++k) {
        u += part.weight[k] * gas_u[part.cell[k]];
        grad += part.weight[k] * grad_p_seen_[part.cell[k]];
      }
      p.gas_velocity[i] = u;
      pressure_force_[i] = -p.types[p.type[i]].volume * grad;
    }
  });
}

void Coupling::apply_fluid_forces(ParticleStore& p, std::size_t begin, std::size_t end) const {
  end = std::min({end, p.owned(), pressure_force_.size()});
  for (std::size_t i = begin; i < end; ++i) {
    p.force[i] += pressure_force_[i];
    p.fluid_force[i] = p.drag_coefficient[i] * (p.gas_velocity[i] - p.velocity[i]) + pressure_force_[i];
  }
}

}  // namespace ovoid

namespace ovoid {

void Coupling::renumber_particles(const std::vector<std::uint32_t>& order) { renumber(pressure_force_, order); }

void Coupling::save(std::ostream& out) const { io::put(out, pressure_force_); }
void Coupling::load(std::istream& in) { io::get(in, pressure_force_); }

}  // namespace ovoid
