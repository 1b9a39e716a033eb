#include "sim/kernel_sections.hpp"

#include "ovoid/errors.hpp"

namespace ovoid::sections {

ParamSpecs run() {
  return {
      real("dt", "auto", "s", "time step; auto: from the contact model's limits at impact_speed (Hertz: "
           "at least 50 steps per contact, more until the restitution is met within 1 %; Rayleigh time)")
          .positive().allow_auto(),
      real("end_time", "", "s", "simulated time to run").positive(),
      integer("steps", "", "number of steps to run (instead of, or as a cap with, end_time)").at_least(1),
      vec3("gravity", "0,0,-9.81", "m/s^2", "gravitational acceleration g"),
      integer("seed", "1", "seed of the random numbers (insertion)").at_least(0),
      real("impact_speed", "auto", "m/s", "largest expected speed of a particle at impact, for dt = auto "
           "and the dt check (two particles approach at up to twice it); auto: insertion speed plus free fall "
           "over the domain height").positive().allow_auto(),
      real("settle_speed", "0", "m/s", "stop when every insertion is done and the rms particle speed "
           "falls below this (poured packing); 0: off").at_least(0),
      real("skin", "auto", "m", "neighbour-list skin; auto: 0.2 x the smallest bounding radius")
          .positive().allow_auto(),
      real("overlap_stop_ratio", "0.5", "-", "stop when an overlap exceeds this fraction of the "
           "smallest semi-axis of the pair (contacts far too soft or dt too large)").range(0.01, 1),
      text("name", "", "name of the run (default: the run file's stem)"),
      real("average_from", "", "s", "from this time on, summary.json's 'mean' holds the time average of "
           "every monitor (e.g. mean.pressure_drop of a fluidized bed)").at_least(0),
      integer("average_interval", "100", "steps between the samples of those averages").at_least(1),
      path("restart", "", "continue from this checkpoint file or folder (as ovoid run --restart; "
           "relative to the run file)"),
      choice("thread_balance", "work", {"work", "measured"},
             "how the particles are shared among threads: work, by a fixed cost model (runs repeat bit for "
             "bit); measured, also by each thread's measured speed in a scene of particles alone (faster "
             "on cores of unequal speed; the cut then depends on timings, so runs do not repeat bit for bit)"),
  };
}

ParamSpecs domain() {
  return {
      vec3("lo", "", "m", "lower corner of the simulation box").required(),
      vec3("hi", "", "m", "upper corner of the simulation box").required(),
      text("walls", "x-,x+,y-,y+,z-,z+", "box faces that are walls (comma-separated of x-,x+,y-,y+,z-,z+; "
           "'none' for no walls)"),
      text("periodic", "", "periodic axes (comma-separated of x,y,z); a periodic axis has no walls"),
  };
}

ParamSpecs gas() {
  return {
      real("density", "1.2", "kg/m^3", "gas density rho_f").positive(),
      real("viscosity", "1.8e-5", "Pa s", "gas dynamic viscosity mu_f").positive(),
  };
}

ParamSpecs type() {
  return {
      vec3("semi_axes", "", "m", "semi-axes a,b,c along body x',y',z' (a sphere: a = b = c)").positive(),
      real("d_v", "", "m", "volume-equivalent diameter (with aspect_ratio, instead of semi_axes)").positive(),
      real("aspect_ratio", "1", "-", "eta = a/b with b = c, used with d_v (prolate > 1, oblate < 1)")
          .range(0.01, 100),
      real("density", "", "kg/m^3", "particle density").positive().required(),
      // The material keys are the contact model's (ovoid describe MODEL).
  };
}

ParamSpecs insert() {
  return {
      text("type", "", "particle type to insert (a [type.NAME] section)").required(),
      integer("count", "", "number of particles").required().at_least(1),
      vec3("region_lo", "", "m", "lower corner of the insertion region").required(),
      vec3("region_hi", "", "m", "upper corner of the insertion region").required(),
      vec3("velocity", "0,0,0", "m/s", "mean initial velocity"),
      real("velocity_spread", "0", "m/s", "random velocity, uniform in [-s, s] per component").at_least(0),
      boolean("random_orientation", "true", "random (uniform) initial orientations"),
      real("time", "0", "s", "when to insert").at_least(0),
  };
}

ParamSpecs particle() {
  return {
      text("type", "", "particle type (a [type.NAME] section)").required(),
      vec3("position", "", "m", "centre").required(),
      vec3("velocity", "0,0,0", "m/s", "initial velocity"),
      vec3("angular_velocity", "0,0,0", "rad/s", "initial angular velocity (world frame)"),
      real_list("orientation", "1,0,0,0", "-", "unit quaternion w,x,y,z (body -> world)"),
  };
}

ParamSpecs contact() {
  return {text("model", "", "contact model plugin (ovoid plugins lists them)").required()};
}

ParamSpecs fluid() {
  return {
      text("model", "none", "fluid solver plugin; none: no gas"),
      integer("coupling_interval", "10", "DEM steps per fluid step").at_least(1),
      real("porosity_floor", "0.1", "-", "porosity is clamped up to this (counted)").range(0.01, 0.9),
      integer("porosity_samples", "3", "sample points per axis over each particle's volume").at_least(1),
      real("smoothing_width", "0", "m", "diffusive smoothing of the solid fraction (for cells "
           "comparable to particles); conserves solid volume").at_least(0),
  };
}

ParamSpecs drag() {
  return {text("model", "", "drag law plugin").required()};
}

ParamSpecs output() {
  return {
      text("writer", "", "writer plugin (default: the section's LABEL)"),
      integer("interval", "1000", "steps between frames").at_least(1),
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
          "particle.NAME", "output.LABEL", "study", "walls", "wall.FACE"};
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
