#pragma once
/// The scene's value fields: boxes, water columns, faces, periodic axes, probes and explicit
/// mooring lines, each read (with its checks) and written in one place, for the section tables
/// of scene_fields.cpp.
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "scene/field_table.h"
#include "scene/scene.h"

namespace shelter {

/// A box {min, max} with max > min along every axis.
void read_box(JsonReader& r, const nlohmann::json& j, const std::string& path, Box& box);
/// The JSON of a box.
nlohmann::json write_box(const Box& b);

/// A water column: a box and an optional initial velocity.
void read_column(JsonReader& r, const nlohmann::json& j, const std::string& path, WaterColumn& c);
/// The JSON of a water column (the velocity only when it is not at rest).
nlohmann::json write_column(const WaterColumn& c);

/// An explicit mooring line: a fairlead (hull point, body frame) and an anchor (world point).
void read_line(JsonReader& r, const nlohmann::json& l, const std::string& path,
               MooringLineSpec& spec);

/// Face names ("x-" ... "z+"), each at most once.
Field<Domain> faces(const std::string& key, std::vector<Face> Domain::*m);

/// Periodic axes by name; none may also have a wall or outflow face, nor be z.
Field<Domain> periodic_axes();

/// The probes: unique names, a kind each, and where they sample inside the domain.
Field<Scene> probes();

}  // namespace shelter
