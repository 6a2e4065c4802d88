#pragma once
/// Scene files: JSON <-> Scene, strict validation with JSON-path messages, overrides and the
/// particle estimate. The fields of every section are one table (scene/scene_fields.h) that
/// gives the allowed keys, the reader and the writer.
#include <nlohmann/json.hpp>
#include <string>

#include "scene/scene.h"
#include "scene/scene_error.h"
#include "scene/scene_estimate.h"
#include "scene/scene_limits.h"
#include "scene/scene_overrides.h"

namespace shelter {

/// Parses and validates a scene document; throws InputError listing every problem.
Scene parse_scene(const nlohmann::json& doc, const SceneLimits& limits = {});

/// The fully resolved scene (every default filled in) as JSON; its dump is what is hashed.
nlohmann::json scene_to_json(const Scene& scene);

/// Reads a JSON file; throws InputError (path "") when it cannot be read or parsed.
nlohmann::json read_json_file(const std::string& file);

/// Lowercase hex SHA-256 of a byte string (FIPS 180-4).
std::string sha256_hex(const std::string& bytes);

}  // namespace shelter
