#include "sim/kernel_sections.hpp"

#include "ovoid/errors.hpp"

namespace ovoid::sections {

// Bounds of what a DEM scene in SI units can mean: beyond them a mass, an
// energy or a step count is no longer a finite double (or no longer physics).
// Declared with the parameters, so `ovoid describe kernel` shows them and the
// shared validation refuses a value outside them, naming file, section, key.
namespace {
constexpr double kMaxLength = 1e6;         // m: a coordinate or the box
constexpr double kMinSize = 1e-8, kMaxSize = 1e2;  // m: a semi-axis or d_v
constexpr double kMaxSpeed = 1e4;          // m/s: a component of a velocity
constexpr double kMaxSpin = 1e8;           // rad/s: a component of an angular velocity
constexpr double kMaxAcceleration = 1e6;   // m/s^2: a component of gravity
constexpr double kMaxTime = 1e9;           // s
}  // namespace

ParamSpecs run() {
  return {
      real("dt", "auto", "s", "time step; auto: from the contact model's limits at impact_speed (Hertz: "
           "at least 50 steps per contact, more until the restitution is met within 1 %; Rayleigh time)")
          .range(0, kMaxTime).positive().allow_auto(),
      real("end_time", "", "s", "simulated time to run").range(0, kMaxTime).positive(),
      integer("steps", "", "number of steps to run (instead of, or as a cap with, end_time)")
          .range(1, kMaxSteps),
      vec3("gravity", "0,0,-9.81", "m/s^2", "gravitational acceleration g")
          .range(-kMaxAcceleration, kMaxAcceleration),
      integer("seed", "1", "seed of the random numbers (insertion)").at_least(0),
      real("impact_speed", "auto", "m/s", "largest expected speed of a particle at impact, for dt = auto "
           "and the dt check (two particles approach at up to twice it); auto: insertion speed plus free fall "
           "over the domain height").range(0, kMaxSpeed).positive().allow_auto(),
      real("settle_speed", "0", "m/s", "stop when every insertion is done and the rms particle speed "
           "falls below this (poured packing); 0: off").range(0, kMaxSpeed),
      real("skin", "auto", "m", "neighbour-list skin; auto: 0.2 x the smallest bounding radius")
          .range(0, kMaxSize).positive().allow_auto(),
      real("overlap_stop_ratio", "0.5", "-", "stop when an overlap exceeds this fraction of the "
           "smallest semi-axis of the pair (contacts far too soft or dt too large)").range(0.01, 1),
      text("name", "", "name of the run (default: the run file's stem)"),
      real("average_from", "", "s", "from this time on, summary.json's 'mean' holds the time average of "
           "every monitor (e.g. mean.pressure_drop of a fluidized bed)").range(0, kMaxTime),
      integer("average_interval", "100", "steps between the samples of those averages").range(1, kMaxSteps),
      path("restart", "", "continue from this checkpoint file or folder (as ovoid run --restart; "
           "relative to the run file)"),
      text("wall_loads", "", "walls whose load goes into the monitors and series.csv (force N and "
           "torque N m about the wall's point or axis point, by the particles): comma-separated wall "
           "names (box faces, [plane.NAME], [cylinder.NAME]) or all"),
  };
}

ParamSpecs domain() {
  return {
      vec3("lo", "", "m", "lower corner of the simulation box").range(-kMaxLength, kMaxLength).required(),
      vec3("hi", "", "m", "upper corner of the simulation box").range(-kMaxLength, kMaxLength).required(),
      text("walls", "x-,x+,y-,y+,z-,z+", "box faces that are walls (comma-separated of x-,x+,y-,y+,z-,z+; "
           "'none' for no walls)"),
      text("periodic", "", "periodic axes (comma-separated of x,y,z); a periodic axis has no walls"),
  };
}

ParamSpecs gas() {
  return {
      real("density", "1.2", "kg/m^3", "gas density rho_f").range(0, 1e4).positive(),
      real("viscosity", "1.8e-5", "Pa s", "gas dynamic viscosity mu_f").range(0, 1e3).positive(),
  };
}

ParamSpecs type() {
  return {
      vec3("semi_axes", "", "m", "semi-axes a,b,c along body x',y',z' (a sphere: a = b = c)")
          .range(kMinSize, kMaxSize),
      real("d_v", "", "m", "volume-equivalent diameter (with aspect_ratio, instead of semi_axes)")
          .range(2 * kMinSize, 2 * kMaxSize),
      real("aspect_ratio", "1", "-", "eta = a/b with b = c, used with d_v (prolate > 1, oblate < 1)")
          .range(0.01, 100),
      real("density", "", "kg/m^3", "particle density").range(1e-3, 1e5).required(),
      // The material keys are the contact model's (ovoid describe MODEL).
  };
}

ParamSpecs insert() {
  return {
      text("type", "", "particle type to insert (a [type.NAME] section)").required(),
      integer("count", "", "number of particles").required().at_least(1),
      vec3("region_lo", "", "m", "lower corner of the insertion region").range(-kMaxLength, kMaxLength).required(),
      vec3("region_hi", "", "m", "upper corner of the insertion region").range(-kMaxLength, kMaxLength).required(),
      vec3("velocity", "0,0,0", "m/s", "mean initial velocity").range(-kMaxSpeed, kMaxSpeed),
      real("velocity_spread", "0", "m/s", "random velocity, uniform in [-s, s] per component")
          .range(0, kMaxSpeed),
      boolean("random_orientation", "true", "random (uniform) initial orientations"),
      real("time", "0", "s", "when to insert").range(0, kMaxTime),
  };
}

ParamSpecs particle() {
  return {
      text("type", "", "particle type (a [type.NAME] section)").required(),
      vec3("position", "", "m", "centre (inside [domain] lo..hi)").range(-kMaxLength, kMaxLength).required(),
      vec3("velocity", "0,0,0", "m/s", "initial velocity").range(-kMaxSpeed, kMaxSpeed),
      vec3("angular_velocity", "0,0,0", "rad/s", "initial angular velocity (world frame)")
          .range(-kMaxSpin, kMaxSpin),
      real_list("orientation", "1,0,0,0", "-", "unit quaternion w,x,y,z (body -> world)").range(-1e6, 1e6),
  };
}

ParamSpecs plane() {
  return {
      vec3("point", "", "m", "a point of the plane").range(-kMaxLength, kMaxLength).required(),
      vec3("normal", "", "-", "the plane's normal, towards the particles' side (any length but zero)")
          .range(-kMaxLength, kMaxLength)
          .required(),
  };
}

ParamSpecs cylinder() {
  return {
      vec3("axis_point", "", "m", "a point of the cylinder's axis").range(-kMaxLength, kMaxLength).required(),
      vec3("axis", "", "-", "the axis direction (any length but zero)").range(-kMaxLength, kMaxLength).required(),
      real("radius", "", "m", "radius of the cylinder's surface").positive().range(0, kMaxLength).required(),
      choice("side", "inside", {"inside", "outside"},
             "where the particles are: inside (a column, a drum) or outside (an immersed tube)"),
  };
}

ParamSpecs contact() {
  return {text("model", "", "contact model plugin (ovoid plugins lists them)").required()};
}

ParamSpecs fluid() {
  return {
      text("model", "none", "fluid solver plugin; none: no gas"),
      integer("coupling_interval", "10", "DEM steps per fluid step").range(1, 1e6),
      integer("porosity_samples", "3", "sample points per axis over each particle's volume").range(1, 100),
      real("smoothing_width", "0", "m", "diffusive smoothing of the solid fraction (for cells "
           "comparable to particles); conserves solid volume").range(0, kMaxLength),
  };
}

ParamSpecs drag() {
  return {text("model", "", "drag law plugin").required()};
}

ParamSpecs output() {
  return {
      text("writer", "", "writer plugin (default: the section's LABEL)"),
      integer("interval", "1000", "steps between frames").range(1, kMaxSteps),
  };
}

ParamSpecs study() {
  return {
      text("quantities", "", "comma-separated summary.json keys that are this scene's quantities of "
           "interest (nested keys with dots, e.g. output.impact.contact_time)").required(),
      text("reference", "finest", "comma-separated reference values (one per quantity, analytic or "
           "published), or 'finest' to compare against the finest run of the sweep"),
      text("reference_source", "", "where the reference values come from (a formula or a citation)"),
      real_list("tolerance", "", "-", "relative error each quantity must meet at the scene's default "
                "settings (verification tests)").at_least(0),
  };
}

std::vector<std::string> known() {
  return {"run", "domain", "gas", "contact", "fluid", "drag", "type.NAME", "insert.NAME",
          "particle.NAME", "output.LABEL", "study", "walls", "wall.NAME", "plane.NAME", "cylinder.NAME"};
}

ParamSpecs merged(const ParamSpecs& kernel, const ParamSpecs& plugin, const std::string& plugin_name) {
  ParamSpecs all = kernel;
  for (const auto& s : plugin) {
    for (const auto& k : kernel)
      if (k.name == s.name)
        throw InputError("plugin " + plugin_name + " declares the parameter '" + s.name +
                         "', which the kernel uses in the same section; rename it in the plugin");
    all.push_back(s);
  }
  return all;
}

}  // namespace ovoid::sections
