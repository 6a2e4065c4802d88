#pragma once
/// A design or grid point in words, as messages and tables show it: "/a=1, /b=\"x\"".
#include <nlohmann/json.hpp>
#include <string>
#include <string_view>

namespace shelter {

/// Each `pointer=value` of `params` (values as JSON), joined by `separator`.
inline std::string params_text(const nlohmann::json& params, std::string_view separator = ", ") {
  std::string s;
  for (const auto& [k, v] : params.items()) {
    if (!s.empty()) s += separator;
    s += k + "=" + v.dump();
  }
  return s;
}

}  // namespace shelter
