#pragma once
/// `--set /pointer=value` overrides of a scene (or study) document, applied before it is read.
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

namespace shelter {

/// One `--set /pointer=value` override; the value is JSON when it parses as JSON, else a string.
struct Override {
  std::string pointer;   ///< JSON pointer into the scene
  nlohmann::json value;  ///< the new value
};

/// Parses "path=value" (path with or without a leading '/'); throws InputError when malformed.
Override parse_override(const std::string& text);

/// Applies overrides in order; throws InputError naming any pointer that cannot be set.
void apply_overrides(nlohmann::json& doc, const std::vector<Override>& overrides);

}  // namespace shelter
