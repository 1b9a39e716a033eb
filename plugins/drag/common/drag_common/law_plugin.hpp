// The batch loop every drag law runs, written once. A law is a small struct:
//   struct Law {
//     struct TypeData { ... };                       // per particle type, precomputed
//     static constexpr const char* name = "...";
//     static constexpr double re_max = ...;          // upper end of the fitted Re range
//     TypeData prepare(const ParticleType&) const;
//     double k(const TypeData&, const ParticleState&) const;  // K, kg/s
//   };
// LawPlugin<Law> calls Law::k directly (a template, no virtual call per
// particle), clamps porosity to the law's range and counts the clamps in
// the batch's tally, and refuses a non-finite input or result with a
// RunError naming the particle. compute() writes only the batch's outputs,
// so the kernel's threads call it at once on their own particles.
#pragma once
#include <algorithm>
#include <cmath>
#include <cstdint>
#include <sstream>
#include <stdexcept>
#include <string>
#include <utility>
#include <vector>

#include "drag_common/closures.hpp"
#include "ovoid/drag.hpp"
#include "ovoid/errors.hpp"
#include "ovoid/params.hpp"

namespace ovoid::drag {

struct PorosityRange {
  double min = 0.3;  // -
  double max = 1.0;  // -
};

// Declares min_porosity / max_porosity with the law's own defaults.
inline void declare_porosity_range(ParamSpecs& specs, const std::string& min_default,
                                   const std::string& max_default, const std::string& why) {
  specs.push_back(real("min_porosity", min_default, "-",
                       "porosity below this is clamped to it (" + why + ")")
                      .range(0.01, 1));
  specs.push_back(real("max_porosity", max_default, "-",
                       "porosity above this is clamped to it (" + why + ")")
                      .range(0.01, 1));
}

inline PorosityRange porosity_range(const ParamSet& p) {
  PorosityRange r{p.real("min_porosity"), p.real("max_porosity")};
  if (!(r.min < r.max)) {
    std::ostringstream msg;
    msg << "min_porosity (" << r.min << ") must be below max_porosity (" << r.max << ")";
    throw std::invalid_argument(msg.str());
  }
  return r;
}

// What a law sees of one particle; porosity already clamped.
struct ParticleState {
  const ParticleType* type = nullptr;
  Quat orientation;
  Vec3 slip;               // u - v, world frame, m/s
  double slip_speed = 0;   // |u - v|, m/s
  double porosity = 1;     // -
  double re = 0;           // rho_f d_v eps |u - v| / mu_f
  GasProperties gas;
};

// Sphericity a law should use: exactly 1 for a sphere. Laws with
// (-log10 phi)^0.2 or ^0.5743 have an infinite slope at phi = 1, so the
// round-off of an exact area (1 - 1e-16) would otherwise show up at 1e-9..1e-3.
inline double law_sphericity(const ParticleType& t) { return t.is_sphere ? 1.0 : t.sphericity; }

// Unit slip direction in the body frame; the body x' axis when there is no
// slip (K is then only used as the implicit coupling coefficient).
inline Vec3 slip_direction_body(const ParticleState& p) {
  if (!(p.slip_speed > 0)) return {1, 0, 0};
  return rotate_inverse(p.orientation, p.slip / p.slip_speed);
}

template <class Law>
class LawPlugin : public DragLaw {
 public:
  LawPlugin(Law law, PorosityRange range) : law_(std::move(law)), range_(range) {}

  void prepare(const DragContext& ctx) override {
    check_context(ctx);
    prepared_ = type_data(*ctx.particles);
    prepared_for_ = ctx.particles;
  }

  void compute(const DragContext& ctx, const DragBatch& batch) const override {
    check_context(ctx);
    const ParticleStore& store = *ctx.particles;
    // A probe without prepare() (or with other types) makes its own.
    std::vector<typename Law::TypeData> own;
    if (prepared_for_ != &store || prepared_.size() != store.types.size()) own = type_data(store);
    const std::vector<typename Law::TypeData>& types = own.empty() ? prepared_ : own;
    DragTally s;
    for (std::size_t i = 0; i < batch.count; ++i) {
      const std::uint32_t t = batch.type[i];
      const ParticleType& type = store.types[t];
      ParticleState p;
      p.type = &type;
      p.orientation = batch.orientation[i];
      p.slip = batch.slip_velocity[i];
      p.slip_speed = norm(p.slip);
      p.gas = ctx.gas;
      const double eps_raw = batch.porosity[i];
      if (!std::isfinite(eps_raw) || !std::isfinite(p.slip_speed)) refuse_input(i, eps_raw, p.slip);
      p.porosity = std::clamp(eps_raw, range_.min, range_.max);
      s.porosity_clamps += (p.porosity != eps_raw);
      s.min_porosity_seen = std::min(s.min_porosity_seen, eps_raw);
      p.re = reynolds(ctx.gas.density, type.d_v, p.porosity, p.slip_speed, ctx.gas.viscosity);
      s.max_reynolds_seen = std::max(s.max_reynolds_seen, p.re);
      s.above_fitted_re += (p.re > Law::re_max);
      const double k = law_.k(types[t], p);
      if (!(std::isfinite(k) && k >= 0)) refuse_result(i, k, p);
      batch.drag_coefficient[i] = k;
    }
    s.evaluations = batch.count;
    if (batch.tally) batch.tally->add(s);
  }

  const Law& law() const { return law_; }

 private:
  void check_context(const DragContext& ctx) const {
    if (!ctx.particles) throw RunError(std::string(Law::name) + ": drag context has no particle store");
    if (!(ctx.gas.density > 0 && ctx.gas.viscosity > 0 && std::isfinite(ctx.gas.density) &&
          std::isfinite(ctx.gas.viscosity))) {
      std::ostringstream msg;
      msg << Law::name << ": gas density and viscosity must be finite and > 0; got rho_f = "
          << ctx.gas.density << " kg/m^3, mu_f = " << ctx.gas.viscosity << " Pa s";
      throw RunError(msg.str());
    }
  }

  // Per-type constants (types are few).
  std::vector<typename Law::TypeData> type_data(const ParticleStore& store) const {
    std::vector<typename Law::TypeData> data;
    data.reserve(store.types.size());
    for (const auto& t : store.types) data.push_back(law_.prepare(t));
    return data;
  }

  [[noreturn]] void refuse_input(std::size_t i, double eps, Vec3 slip) const {
    std::ostringstream msg;
    msg << Law::name << ": particle " << i << " has a non-finite input (porosity = " << eps
        << ", slip velocity = " << slip.x << ", " << slip.y << ", " << slip.z
        << " m/s); the gas field or the particle state has blown up";
    throw RunError(msg.str());
  }

  [[noreturn]] void refuse_result(std::size_t i, double k, const ParticleState& p) const {
    std::ostringstream msg;
    msg << Law::name << ": drag coefficient K = " << k << " kg/s for particle " << i
        << " (Re = " << p.re << ", porosity = " << p.porosity << "); K must be finite and >= 0";
    throw RunError(msg.str());
  }

  Law law_;
  PorosityRange range_;
  std::vector<typename Law::TypeData> prepared_;  // by prepare(), for the types of prepared_for_
  const ParticleStore* prepared_for_ = nullptr;
};

}  // namespace ovoid::drag
