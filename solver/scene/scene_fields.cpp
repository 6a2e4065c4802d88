#include "scene/scene_fields.h"

#include <cmath>

#include "scene/scene_value_fields.h"

namespace shelter {

using nlohmann::json;

namespace {

Section<Domain> domain_fields() {
  return {
      named<Domain, bool>("wall_slip", &Domain::no_slip, {{"free", false}, {"no_slip", true}},
                          "must be \"free\" or \"no_slip\""),
      {"min",
       [](JsonReader& r, const json& j, const std::string& path, Domain& d) {
         if (j.contains("min")) r.vec(j["min"], path + "/min", 3, d.box.min);
       },
       [](const Domain& d, json& out) { out["min"] = d.box.min; }},
      {"max",
       [](JsonReader& r, const json& j, const std::string& path, Domain& d) {
         if (j.contains("max")) r.vec(j["max"], path + "/max", 3, d.box.max);
       },
       [](const Domain& d, json& out) { out["max"] = d.box.max; }},
      rule<Domain>([](JsonReader& r, const std::string& path, Domain& d) {
        for (int a = 0; a < 3; ++a)
          if (!(d.box.max[a] > d.box.min[a]))
            r.fail(path + "/max/" + std::to_string(a),
                   "must be > /domain/min/" + std::to_string(a) + " (domain size along " +
                       kAxisNames[a] + " must be > 0)");
      }),
      faces("walls", &Domain::walls),
      faces("outflow", &Domain::outflow),
      rule<Domain>([](JsonReader& r, const std::string& path, Domain& d) {
        for (std::size_t i = 0; i < d.outflow.size(); ++i)
          for (const auto& w : d.walls)
            if (w.axis == d.outflow[i].axis && w.upper == d.outflow[i].upper)
              r.fail(path + "/outflow/" + std::to_string(i),
                     "face is also listed in /domain/walls");
      }),
      periodic_axes(),
  };
}

Section<Fluid> fluid_fields() {
  return {
      number("density", &Fluid::density, positive()),
      number("viscosity", &Fluid::viscosity, non_negative()),
      one_of("scheme", &Fluid::scheme, {"wcsph", "isph"}, "must be \"wcsph\" or \"isph\"", true),
      {"shifting",
       [](JsonReader& r, const json& j, const std::string& path, Fluid& f) {
         f.shifting = f.scheme == "isph";  // the scheme's default, unless the file says
         if (!j.contains("shifting")) return;
         if (j["shifting"].is_boolean())
           f.shifting = j["shifting"].get<bool>();
         else
           r.fail(path + "/shifting", "must be true or false");
       },
       [](const Fluid& f, json& out) {
         // Written when it is on or the scheme is isph: a wcsph scene without shifting hashes
         // as a file without the key.
         if (f.shifting || f.scheme != "wcsph") out["shifting"] = f.shifting;
       }},
      number("artificial_viscosity", &Fluid::artificial_viscosity, in_range(0.0, 1.0)),
      number("density_diffusion", &Fluid::density_diffusion, in_range(0.0, 1.0)),
      {"diffusion_gradient",
       [](JsonReader& r, const json& j, const std::string& path, Fluid& f) {
         if (r.string(j, "diffusion_gradient", path, f.diffusion_gradient) &&
             f.diffusion_gradient != "hydrostatic" && f.diffusion_gradient != "renormalised")
           r.fail(path + "/diffusion_gradient", "must be \"hydrostatic\" or \"renormalised\" (got \"" +
                                                    f.diffusion_gradient + "\")");
       },
       // Written only when not the default, so scenes without it keep their hashes.
       [](const Fluid& f, json& out) {
         if (f.diffusion_gradient != "hydrostatic") out["diffusion_gradient"] = f.diffusion_gradient;
       }},
      nullable("sound_speed", &Fluid::sound_speed, positive()),
      nullable("still_water_depth", &Fluid::still_water_depth, positive()),
      number("gravity", &Fluid::gravity, non_negative()),
      items("columns", &Fluid::columns, read_column, write_column),
  };
}

Section<Resolution> resolution_fields() {
  return {
      number("dp", &Resolution::dp, positive()),
      nullable("dp_body", &Resolution::dp_body, positive()),
      number("h_over_dp", &Resolution::h_over_dp, in_range(1.0, 3.0)),
      number("cfl", &Resolution::cfl, in_range(0.0, 0.5, true)),
      nullable("fixed_dt", &Resolution::fixed_dt, positive(), Unset::kOmit),
      nullable("ppe_tolerance", &Resolution::ppe_tolerance, in_range(1e-10, 1e-3), Unset::kOmit),
      {"precision",
       [](JsonReader& r, const json& j, const std::string& path, Resolution& res) {
         res.precision_given = j.contains("precision");
         if (r.string(j, "precision", path, res.precision) && res.precision != "single" &&
             res.precision != "double")
           r.fail(path + "/precision",
                  "must be \"single\" or \"double\" (got \"" + res.precision + "\")");
       },
       [](const Resolution& res, json& out) { out["precision"] = res.precision; }},
      {"hull_boundary",
       [](JsonReader& r, const json& j, const std::string& path, Resolution& res) {
         if (r.string(j, "hull_boundary", path, res.hull_boundary) &&
             res.hull_boundary != "adami" && res.hull_boundary != "first_order")
           r.fail(path + "/hull_boundary",
                  "must be \"adami\" or \"first_order\" (got \"" + res.hull_boundary + "\")");
       },
       // Written only when not the default, so scenes without it keep their hashes.
       [](const Resolution& res, json& out) {
         if (res.hull_boundary != "adami") out["hull_boundary"] = res.hull_boundary;
       }},
  };
}

Section<TimeControl> time_fields() {
  return {
      number("end", &TimeControl::end, positive()),
      number("output_every", &TimeControl::output_every, positive()),
      number("max_wall_s", &TimeControl::max_wall_s, positive()),
  };
}

Section<Output> output_fields() {
  return {number("vtk_every", &Output::vtk_every, non_negative("(0 = no snapshots)"))};
}

Section<HullEnd> hull_end_fields() {
  return {
      number("length", &HullEnd::length, in_range(0.0, 1.0)),
      number("exponent", &HullEnd::exponent, in_range(0.5, 20.0)),
  };
}

Section<Hull> hull_fields() {
  return {
      number("length", &Hull::length, positive()),
      number("breadth", &Hull::breadth, positive()),
      number("height", &Hull::height, positive()),
      nested("bow", &Hull::bow, hull_end_fields()),
      nested("stern", &Hull::stern, hull_end_fields()),
      rule<Hull>([](JsonReader& r, const std::string& path, Hull& h) {
        if (h.bow.length + h.stern.length > 1.0 + 1e-12)
          r.fail(path + "/stern/length",
                 "bow and stern lengths together must not exceed 1 (the hull length)");
      }),
      number("plan_rounding", &Hull::plan_rounding,
             unless([](double v) { return v == 0.0; },
                    "plan-view rounding is not available yet; use 0")),
  };
}

Section<GroundContact> ground_contact_fields() {
  return {
      number("modulus", &GroundContact::modulus, positive()),
      number("thickness", &GroundContact::thickness, positive()),
      number("damping_ratio", &GroundContact::damping_ratio,
             unless([](double v) { return !(v < 0 || v >= 1); },
                    "must be in [0, 1) (a fraction of critical damping)")),
  };
}

Section<Shelter> shelter_fields() {
  return {
      nested("hull", &Shelter::hull, hull_fields()),
      {"position",
       [](JsonReader& r, const json& j, const std::string& path, Shelter& sh) {
         if (!j.contains("position")) return;
         const json& p = j["position"];
         if (p.is_array() && p.size() == 2 && p[0].is_number() && p[1].is_number()) {
           sh.position = {p[0].get<double>(), p[1].get<double>()};
         } else {
           Vec3d ignored{0, 0, 0};
           r.vec(p, path + "/position", 2, ignored);
         }
       },
       [](const Shelter& sh, json& out) {
         out["position"] = {sh.position[0], sh.position[1]};
       }},
      number("elevation", &Shelter::elevation,
             non_negative("(height of the keel above the floor)")),
      number("heading_deg", &Shelter::heading_deg),
      number("mass", &Shelter::mass, positive()),
      named<Shelter, Support>(
          "support", &Shelter::support,
          {{"fixed", Support::Fixed}, {"free", Support::Free}, {"moored", Support::Moored}},
          "must be \"fixed\", \"free\" or \"moored\""),
      number("friction", &Shelter::friction, non_negative()),
      nested("ground_contact", &Shelter::ground_contact, ground_contact_fields()),
      nullable("toe_distance", &Shelter::toe_distance,
               non_negative("(the toe gauge lies upstream of the hull's centre)")),
      vec3("applied_force", &Shelter::applied_force),
  };
}

Section<LineMaterial> line_material_fields() {
  return {
      number("young_modulus", &LineMaterial::young_modulus, positive()),
      number("poisson_ratio", &LineMaterial::poisson_ratio,
             unless([](double v) { return v >= 0 && v < 0.5; }, "must be in [0, 0.5)")),
      number("density", &LineMaterial::density, positive()),
  };
}

Section<Mooring> mooring_fields() {
  return {
      one_of("layout", &Mooring::layout, {"corners4", "corners4+sides2", "explicit"},
             "must be \"corners4\", \"corners4+sides2\" or \"explicit\" (with /mooring/lines)",
             false),
      {"lines",
       [](JsonReader& r, const json& j, const std::string& path, Mooring& m) {
         if (r.array(j, "lines", path)) {
           if (m.layout != "explicit")
             r.fail(path + "/lines", "is given only with \"layout\": \"explicit\"");
           read_items(r, j, "lines", path, [&](const json& l, const std::string& lp) {
             if (!r.object(l, lp, {"fairlead", "anchor"})) return;
             MooringLineSpec spec;
             read_line(r, l, lp, spec);
             m.lines.push_back(spec);
           });
         }
         if (m.layout == "explicit" && m.lines.empty())
           r.fail(path + "/lines", "an explicit layout needs at least one line");
       },
       [](const Mooring& m, json& out) {
         if (m.layout != "explicit") return;
         json lines = json::array();
         for (const auto& l : m.lines)
           lines.push_back({{"fairlead", l.fairlead}, {"anchor", l.anchor}});
         out["lines"] = lines;
       }},
      number("line_length", &Mooring::line_length, positive()),
      number("stiffness", &Mooring::stiffness, positive()),
      number("diameter", &Mooring::diameter, positive()),
      nested("material", &Mooring::material, line_material_fields()),
      {"elements_per_line",
       [](JsonReader& r, const json& j, const std::string& path, Mooring& m) {
         double elements = m.elements_per_line;
         if (!r.number(j, "elements_per_line", path, elements)) return;
         if (elements != std::floor(elements) || elements < 3 || elements > 1000)
           r.fail(path + "/elements_per_line",
                  "must be a whole number from 3 to 1000 (anchor and fairlead included)");
         else
           m.elements_per_line = static_cast<int>(elements);
       },
       [](const Mooring& m, json& out) { out["elements_per_line"] = m.elements_per_line; }},
      number("damping_ratio", &Mooring::damping_ratio, in_range(0.0, 1.0)),
      nullable(
          "breaking_strain", &Mooring::breaking_strain,
          unless([](double v) { return v > 0; }, "must be > 0 (or null: the line never breaks)")),
      nullable("breaking_load", &Mooring::breaking_load, positive(), Unset::kOmit),
      number("slack", &Mooring::slack, in_range(-0.5, 0.9)),
      number("friction", &Mooring::friction, non_negative()),
      number("drag_coefficient", &Mooring::drag_coefficient, non_negative()),
      rule<Mooring>([](JsonReader& r, const std::string& path, Mooring& m) {
        if (m.line_length > 0 && m.diameter > 0 && m.elements_per_line >= 3 &&
            m.line_length / (m.elements_per_line - 1) < m.diameter)
          r.fail(path + "/elements_per_line",
                 "too many for the line: neighbouring elements would overlap (spacing " +
                     number_text(m.line_length / (m.elements_per_line - 1)) + " m < diameter " +
                     number_text(m.diameter) + " m)");
      }),
  };
}

Section<ModelScale> scale_fields() {
  return {
      {"lambda",
       [](JsonReader& r, const json& j, const std::string& path, ModelScale& m) {
         if (!j.contains("lambda")) {
           r.fail(path + "/lambda", "required: the prototype's length over the model's (>= 1)");
           return;
         }
         if (r.number(j, "lambda", path, m.lambda) && !(m.lambda >= 1 && m.lambda <= 1000))
           r.fail(path + "/lambda",
                  "must be from 1 to 1000 (the prototype's length over the model's; got " +
                      number_text(m.lambda) + ")");
       },
       [](const ModelScale& m, json& out) { out["lambda"] = m.lambda; }},
      number("prototype_density", &ModelScale::prototype_density, in_range(500.0, 2000.0)),
  };
}

/// A required positive number of the tsunami section.
Field<DesignTsunami> tsunami_number(const char* key, double DesignTsunami::*m, const char* what) {
  return {key,
          [=](JsonReader& r, const json& j, const std::string& path, DesignTsunami& t) {
            const std::string at = path + "/" + key;
            if (!j.contains(key)) {
              r.fail(at, std::string("required: ") + what);
              return;
            }
            if (r.number(j, key, path, t.*m) && !(t.*m > 0)) r.fail(at, "must be > 0");
          },
          [=](const DesignTsunami& t, json& out) { out[key] = t.*m; }};
}

Section<DesignTsunami> tsunami_fields() {
  return {
      tsunami_number("depth_m", &DesignTsunami::depth_m, "the inundation depth at full scale (m)"),
      tsunami_number("speed_mps", &DesignTsunami::speed_mps, "the flow speed at full scale (m/s)"),
      {"column",
       [](JsonReader& r, const json& j, const std::string& path, DesignTsunami& t) {
         if (!j.contains("column")) return;
         const json& c = j["column"];
         const std::string at = path + "/column";
         if (!c.is_object()) {
           r.fail(at, "must be an object {\"height_m\", \"gate_x_m\"}");
           return;
         }
         std::array<double, 2> v{};
         const char* keys[] = {"height_m", "gate_x_m"};
         for (int k = 0; k < 2; ++k) {
           if (!c.contains(keys[k])) {
             r.fail(at + "/" + keys[k], "required: the calibrated column's " +
                                            std::string(k == 0 ? "height" : "downstream face x") +
                                            " (m, model scale)");
             return;
           }
           if (!r.number(c, keys[k], at, v[k])) return;
         }
         if (!(v[0] > 0)) {
           r.fail(at + "/height_m", "must be > 0");
           return;
         }
         t.column = v;
       },
       [](const DesignTsunami& t, json& out) {
         if (t.column) out["column"] = {{"height_m", (*t.column)[0]}, {"gate_x_m", (*t.column)[1]}};
       }},
  };
}

Section<Scene> make_scene_fields() {
  return {
      text("name", &Scene::name),
      text("description", &Scene::description),
      nested("domain", &Scene::domain, domain_fields()),
      nested("resolution", &Scene::resolution, resolution_fields()),
      {"fluid",
       [fluid = fluid_fields()](JsonReader& r, const json& j, const std::string&, Scene& s) {
         // A scene with a shelter runs the incompressible scheme unless it names one: it is
         // the one the measured bore force supports (docs/solver.md, "Which scheme a shelter
         // runs").
         const bool shelter_default = j.contains("shelter") && !j["shelter"].is_null() &&
                                      !(j.contains("fluid") && j["fluid"].contains("scheme"));
         if (shelter_default) s.fluid.scheme = "isph";
         if (j.contains("fluid")) read_section(r, fluid, j["fluid"], "/fluid", s.fluid);
         // The renormalised gradient pass is built in the single-precision loop only.
         if (s.fluid.scheme == "wcsph" && s.fluid.diffusion_gradient == "renormalised" &&
             s.resolution.precision == "double")
           r.fail("/fluid/diffusion_gradient",
                  "\"renormalised\" runs in the single-precision pair loop; set "
                  "resolution.precision to \"single\" or use \"hydrostatic\"");
         if (s.fluid.scheme != "isph") {
           if (s.resolution.ppe_tolerance)
             r.fail("/resolution/ppe_tolerance",
                    "only the isph scheme solves a pressure Poisson equation; leave it out or set "
                    "fluid.scheme to \"isph\"");
           return;
         }
         // The Poisson solve runs in double; single precision is the wcsph pair loop's option.
         if (s.resolution.precision_given && s.resolution.precision == "single")
           r.fail("/resolution/precision",
                  std::string("the isph scheme runs in double (its Poisson solve needs it); set "
                              "\"double\" or leave it out") +
                      (shelter_default ? " (a scene with a shelter runs isph unless "
                                         "fluid.scheme is \"wcsph\")"
                                       : ""));
         s.resolution.precision = "double";
       },
       [fluid = fluid_fields()](const Scene& s, json& out) {
         out["fluid"] = write_section(fluid, s.fluid);
       }},
      items("obstacles", &Scene::obstacles, read_box, write_box),
      probes(),
      nested("time", &Scene::time, time_fields()),
      nested("output", &Scene::output, output_fields()),
      optional_nested("shelter", &Scene::shelter, shelter_fields()),
      optional_nested("mooring", &Scene::mooring, mooring_fields()),
      optional_nested("scale", &Scene::scale, scale_fields()),
      optional_nested("tsunami", &Scene::tsunami, tsunami_fields()),
  };
}

}  // namespace

const Section<Scene>& scene_fields() {
  static const Section<Scene> fields = make_scene_fields();
  return fields;
}

}  // namespace shelter
