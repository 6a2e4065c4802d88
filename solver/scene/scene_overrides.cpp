#include "scene/scene_overrides.h"

#include "scene/scene_error.h"

namespace shelter {

using nlohmann::json;

Override parse_override(const std::string& text) {
  const auto eq = text.find('=');
  if (eq == std::string::npos || eq == 0)
    throw InputError({{"", "override '" + text + "' must look like /path/to/field=value"}});
  Override o;
  o.pointer = text.substr(0, eq);
  if (o.pointer[0] != '/') o.pointer = "/" + o.pointer;
  const std::string value = text.substr(eq + 1);
  try {
    o.value = json::parse(value);
  } catch (const json::parse_error&) {
    o.value = value;
  }
  return o;
}

void apply_overrides(json& doc, const std::vector<Override>& overrides) {
  std::vector<InputProblem> problems;
  for (const auto& o : overrides) {
    try {
      json::json_pointer ptr(o.pointer);
      // The parent must exist (a missing section is created as an object).
      json::json_pointer parent = ptr.parent_pointer();
      if (!parent.empty() && !doc.contains(parent)) doc[parent] = json::object();
      if (!doc[parent].is_object() && !doc[parent].is_array()) {
        problems.push_back(
            {o.pointer, "cannot set a field inside a " + std::string(doc[parent].type_name())});
        continue;
      }
      doc[ptr] = o.value;
    } catch (const json::exception& e) {
      problems.push_back({o.pointer, std::string("cannot apply override: ") + e.what()});
    }
  }
  if (!problems.empty()) throw InputError(problems);
}

}  // namespace shelter
