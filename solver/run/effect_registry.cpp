#include "run/effect_registry.h"

#include <optional>
#include <stdexcept>

#include "effects/body/body_boundary_adami.h"
#include "effects/body/body_ground_contact.h"
#include "effects/body/body_output.h"
#include "effects/body/fluid_body_force.h"
#include "effects/body/keel_uplift.h"
#include "effects/body/rigid_body_6dof.h"
#include "effects/body/shelter_hull.h"
#include "effects/checks/health_check.h"
#include "effects/fluid/neighbour_grid.h"
#include "effects/fluid/outflow.h"
#include "effects/fluid/particle_shifting.h"
#include "effects/isph/pressure_isph.h"
#include "effects/isph/time_integration_isph.h"
#include "effects/mooring/bond_breaking.h"
#include "effects/mooring/mooring_edem.h"
#include "effects/mooring/mooring_hydrodynamics.h"
#include "effects/output/front_tracking.h"
#include "effects/output/probes.h"
#include "effects/output/vtk_output.h"
#include "effects/viscosity/artificial_viscosity.h"
#include "effects/viscosity/laminar_viscosity.h"
#include "effects/walls/wall_boundary_adami.h"
#include "effects/walls/wall_contact.h"
#include "effects/wcsph/density_diffusion.h"
#include "effects/wcsph/pressure_wcsph.h"
#include "effects/wcsph/time_integration_verlet.h"
#include "scene/scene.h"

namespace shelter {

namespace {

Need yes(const char* why) {
  return {true, why};
}

/// The build of the float passes the options name (the fastest when they name none).
FloatBuild float_build_of(const RunOptions& o) {
  if (o.float_build.empty()) return best_float_build();
  const std::optional<FloatBuild> b = float_build_named(o.float_build);
  if (!b)
    throw std::invalid_argument("float_build: '" + o.float_build +
                                "' is not a build this CPU runs (" + float_build_names() + ")");
  return *b;
}
Need no(const char* why) {
  return {false, why};
}

Need fluid_needed(const RunContext& c) {
  return has_fluid(c.scene) ? yes("scene has fluid") : no("scene has no fluid");
}

Need wcsph_needed(const RunContext& c) {
  if (!has_fluid(c.scene)) return no("scene has no fluid");
  return c.scene.fluid.scheme == "wcsph" ? yes("fluid scheme is wcsph")
                                         : no("fluid scheme is not wcsph");
}

Need isph_needed(const RunContext& c) {
  if (!has_fluid(c.scene)) return no("scene has no fluid");
  return c.scene.fluid.scheme == "isph" ? yes("fluid scheme is isph")
                                        : no("fluid scheme is not isph");
}

/// Whether the hull's load is the reaction the WCSPH pair loop keeps (fluid_body_force), not a
/// pass of its own. Not on a periodic domain: a pair across a periodic face has its fluid
/// particle a period away from the image the force acts along, so the moment taken at the fluid
/// particle would be off by the period times the force.
bool hull_load_from_fluid(const RunContext& c) {
  const auto& periodic = c.scene.domain.periodic;
  return wcsph_needed(c).needed && !c.options.body_force_pass && !periodic[0] && !periodic[1] &&
         !periodic[2];
}

Need walls_needed(const RunContext& c) {
  if (!has_fluid(c.scene)) return no("scene has no fluid");
  return c.scene.domain.walls.empty() && c.scene.obstacles.empty() && !c.scene.shelter
             ? no("no wall face, obstacle or shelter")
             : yes("walls, obstacles or a hull bound the fluid");
}

Need shelter_in_fluid(const RunContext& c) {
  if (!c.scene.shelter) return no("scene has no shelter");
  return has_fluid(c.scene) ? yes("scene has a shelter in fluid") : no("scene has no fluid");
}

}  // namespace

const std::vector<EffectEntry>& effect_registry() {
  static const std::vector<EffectEntry> table = {
      {"time_integration_verlet", wcsph_needed,
       [](const RunContext& c) -> std::unique_ptr<Effect> {
         return std::make_unique<TimeIntegrationVerlet>(c.scene);
       }},
      {"time_integration_isph", isph_needed,
       [](const RunContext& c) -> std::unique_ptr<Effect> {
         return std::make_unique<TimeIntegrationIsph>(c.scene);
       }},
      {"outflow",
       [](const RunContext& c) {
         if (!has_fluid(c.scene)) return no("scene has no fluid");
         return c.scene.domain.outflow.empty() ? no("no face is an outflow")
                                               : yes("a domain face is an outflow");
       },
       [](const RunContext& c) -> std::unique_ptr<Effect> {
         return std::make_unique<Outflow>(c.scene);
       }},
      {"shelter_hull", shelter_in_fluid,
       [](const RunContext& c) -> std::unique_ptr<Effect> {
         return std::make_unique<ShelterHull>(c.scene);
       }},
      {"rigid_body_6dof",
       [](const RunContext& c) {
         if (!c.scene.shelter) return no("scene has no shelter");
         if (c.scene.shelter->support == Support::Fixed) return no("shelter support is fixed");
         return c.scene.shelter->support == Support::Free ? yes("shelter support is free")
                                                          : yes("shelter support is moored");
       },
       [](const RunContext& c) -> std::unique_ptr<Effect> {
         return std::make_unique<RigidBody6dof>(c.scene);
       }},
      {"body_ground_contact",
       [](const RunContext& c) {
         if (!c.scene.shelter) return no("scene has no shelter");
         if (c.scene.shelter->support == Support::Fixed) return no("shelter support is fixed");
         for (const auto& f : c.scene.domain.walls)
           if (f.axis == 2 && !f.upper) return yes("a free shelter can touch the floor");
         return no("no floor (z- is not a wall)");
       },
       [](const RunContext& c) -> std::unique_ptr<Effect> {
         return std::make_unique<BodyGroundContact>(c.scene);
       }},
      {"wall_contact", walls_needed,
       [](const RunContext& c) -> std::unique_ptr<Effect> {
         return std::make_unique<WallContact>(c.scene);
       }},
      {"neighbour_grid", fluid_needed,
       [](const RunContext& c) -> std::unique_ptr<Effect> {
         return std::make_unique<NeighbourGrid>(c.scene);
       }},
      {"pressure_wcsph", wcsph_needed,
       [](const RunContext& c) -> std::unique_ptr<Effect> {
         return std::make_unique<PressureWcsph>(c.scene.resolution.precision,
                                                float_build_of(c.options), hull_load_from_fluid(c));
       }},
      {"pressure_isph", isph_needed,
       [](const RunContext& c) -> std::unique_ptr<Effect> {
         const RunOptions& o = c.options;
         return std::make_unique<PressureIsph>(c.scene, o.isph_pair_lists, o.isph_float_operator,
                                               o.on_pressure_system, o.isph_sweep,
                                               o.isph_two_level_from);
       }},
      {"wall_boundary_adami",
       [](const RunContext& c) {
         if (isph_needed(c).needed) return no("the isph Poisson solve sets the boundary pressure");
         return walls_needed(c);
       },
       [](const RunContext& c) -> std::unique_ptr<Effect> {
         return std::make_unique<WallBoundaryAdami>(c.scene.domain.no_slip,
                                                    c.scene.resolution.precision == "single",
                                                    float_build_of(c.options));
       }},
      {"body_boundary_adami",
       [](const RunContext& c) {
         if (isph_needed(c).needed) return no("the isph Poisson solve sets the boundary pressure");
         return shelter_in_fluid(c);
       },
       [](const RunContext& c) -> std::unique_ptr<Effect> {
         return std::make_unique<BodyBoundaryAdami>(
             c.scene.resolution.precision == "single",
             c.scene.resolution.hull_boundary == "first_order", float_build_of(c.options));
       }},
      {"density_diffusion",
       [](const RunContext& c) {
         if (!wcsph_needed(c).needed) return no("only the wcsph scheme diffuses density");
         return c.scene.fluid.density_diffusion > 0 ? yes("wcsph with density_diffusion > 0")
                                                    : no("density_diffusion is 0");
       },
       [](const RunContext& c) -> std::unique_ptr<Effect> {
         return std::make_unique<DensityDiffusion>(
             c.scene.fluid.density_diffusion, c.scene.fluid.diffusion_gradient == "renormalised");
       }},
      {"artificial_viscosity",
       [](const RunContext& c) {
         if (!has_fluid(c.scene)) return no("scene has no fluid");
         if (isph_needed(c).needed)
           return no("artificial viscosity is a wcsph term (it scales with the sound speed)");
         return c.scene.fluid.artificial_viscosity > 0 ? yes("artificial_viscosity > 0")
                                                       : no("artificial_viscosity is 0");
       },
       [](const RunContext& c) -> std::unique_ptr<Effect> {
         return std::make_unique<ArtificialViscosity>(c.scene.fluid.artificial_viscosity);
       }},
      {"laminar_viscosity",
       [](const RunContext& c) {
         if (!has_fluid(c.scene)) return no("scene has no fluid");
         return c.scene.fluid.viscosity > 0 ? yes("viscosity > 0") : no("viscosity is 0");
       },
       [](const RunContext& c) -> std::unique_ptr<Effect> {
         return std::make_unique<LaminarViscosity>(c.scene.fluid.viscosity);
       }},
      {"fluid_body_force", shelter_in_fluid,
       [](const RunContext& c) -> std::unique_ptr<Effect> {
         return std::make_unique<FluidBodyForce>(hull_load_from_fluid(c));
       }},
      {"keel_uplift",
       [](const RunContext& c) {
         if (!shelter_in_fluid(c).needed) return shelter_in_fluid(c);
         if (c.scene.shelter->support == Support::Fixed) return no("shelter support is fixed");
         for (const auto& f : c.scene.domain.walls)
           if (f.axis == 2 && !f.upper)
             return yes("a free or moored shelter can rest on the floor in water");
         return no("no floor (z- is not a wall)");
       },
       [](const RunContext& c) -> std::unique_ptr<Effect> {
         return std::make_unique<KeelUplift>(c.scene);
       }},
      {"particle_shifting",
       [](const RunContext& c) {
         if (!has_fluid(c.scene)) return no("scene has no fluid");
         if (!c.scene.fluid.shifting)
           return no(c.scene.fluid.scheme == "isph" ? "fluid.shifting is false"
                                                    : "fluid.shifting is off (the wcsph default)");
         return c.scene.fluid.scheme == "isph" ? yes("fluid.shifting is on (the isph default)")
                                               : yes("fluid.shifting is true");
       },
       [](const RunContext& c) -> std::unique_ptr<Effect> {
         return std::make_unique<ParticleShifting>(c.scene, c.options.shifting_pass);
       }},
      {"front_tracking", fluid_needed,
       [](const RunContext&) -> std::unique_ptr<Effect> {
         return std::make_unique<FrontTracking>();
       }},
      {"probes",
       [](const RunContext& c) {
         if (!has_fluid(c.scene)) return no("scene has no fluid");
         return c.scene.probes.empty() ? no("scene has no probes") : yes("scene lists probes");
       },
       [](const RunContext& c) -> std::unique_ptr<Effect> {
         return std::make_unique<Probes>(c.scene);
       }},
      {"body_output",
       [](const RunContext& c) {
         return c.scene.shelter ? yes("scene has a shelter") : no("scene has no shelter");
       },
       [](const RunContext& c) -> std::unique_ptr<Effect> {
         return std::make_unique<BodyOutput>(c.scene);
       }},
      {"mooring_edem",
       [](const RunContext& c) {
         if (c.scene.shelter && c.scene.shelter->support != Support::Moored)
           return no(c.scene.shelter->support == Support::Fixed ? "shelter support is fixed"
                                                                : "shelter support is free");
         return c.scene.mooring ? yes("shelter support is moored") : no("scene has no mooring");
       },
       [](const RunContext& c) -> std::unique_ptr<Effect> {
         return std::make_unique<MooringEdem>(c.scene);
       }},
      {"bond_breaking",
       [](const RunContext& c) {
         if (!c.scene.mooring) return no("scene has no mooring");
         return c.scene.mooring->breaking_strain ? yes("mooring breaking_strain is set")
                                                 : no("mooring breaking_strain is not set");
       },
       [](const RunContext& c) -> std::unique_ptr<Effect> {
         return std::make_unique<BondBreaking>(*c.scene.mooring->breaking_strain);
       }},
      {"mooring_hydrodynamics",
       [](const RunContext& c) {
         if (!c.scene.mooring) return no("scene has no mooring");
         return has_fluid(c.scene) ? yes("moored lines in fluid") : no("scene has no fluid");
       },
       [](const RunContext& c) -> std::unique_ptr<Effect> {
         return std::make_unique<MooringHydrodynamics>(c.scene);
       }},
      {"health_check", [](const RunContext&) { return yes("always"); },
       [](const RunContext& c) -> std::unique_ptr<Effect> {
         return std::make_unique<HealthCheck>(c.scene);
       }},
      {"vtk_output",
       [](const RunContext& c) {
         if (!(c.scene.output.vtk_every > 0)) return no("output.vtk_every is 0");
         if (c.options.output_dir.empty()) return no("no output directory for this run");
         return yes("output.vtk_every > 0");
       },
       [](const RunContext& c) -> std::unique_ptr<Effect> {
         return std::make_unique<VtkOutput>(c.scene.output.vtk_every, c.options.output_dir,
                                            shelter_in_fluid(c).needed, has_fluid(c.scene));
       }},
  };
  return table;
}

}  // namespace shelter
