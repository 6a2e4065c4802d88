#include "scene/json_reader.h"

#include <sstream>

namespace shelter {

namespace {
std::string type_name(const nlohmann::json& j) {
  return j.type_name();
}
std::string join(const std::string& path, const std::string& key) {
  return path + "/" + pointer_escape(key);
}
}  // namespace

std::string number_text(double v) {
  std::ostringstream s;
  s << v;
  return s.str();
}

InputError::InputError(std::vector<InputProblem> problems)
    : std::runtime_error([&] {
        std::string m;
        for (const auto& p : problems)
          m += (m.empty() ? "" : "\n") + (p.path.empty() ? "/" : p.path) + ": " + p.message;
        return m;
      }()),
      problems_(std::move(problems)) {}

std::string pointer_escape(const std::string& key) {
  std::string out;
  for (char c : key) {
    if (c == '~')
      out += "~0";
    else if (c == '/')
      out += "~1";
    else
      out += c;
  }
  return out;
}

void JsonReader::fail(const std::string& path, const std::string& message) {
  problems_.push_back({path, message});
}

bool JsonReader::object(const nlohmann::json& j, const std::string& path,
                        const std::set<std::string>& allowed) {
  if (!j.is_object()) {
    fail(path, "must be an object, not " + type_name(j));
    return false;
  }
  for (const auto& item : j.items()) {
    if (!allowed.count(item.key())) {
      std::string list;
      for (const auto& a : allowed) list += (list.empty() ? "" : ", ") + a;
      fail(join(path, item.key()), "unknown key (allowed: " + list + ")");
    }
  }
  return true;
}

bool JsonReader::number(const nlohmann::json& o, const std::string& key, const std::string& path,
                        double& out) {
  auto it = o.find(key);
  if (it == o.end()) return true;
  if (!it->is_number()) {
    fail(join(path, key), "must be a number, not " + type_name(*it));
    return false;
  }
  out = it->get<double>();
  return true;
}

bool JsonReader::nullable_number(const nlohmann::json& o, const std::string& key,
                                 const std::string& path, std::optional<double>& out) {
  auto it = o.find(key);
  if (it == o.end() || it->is_null()) return true;
  if (!it->is_number()) {
    fail(join(path, key), "must be a number or null, not " + type_name(*it));
    return false;
  }
  out = it->get<double>();
  return true;
}

bool JsonReader::string(const nlohmann::json& o, const std::string& key, const std::string& path,
                        std::string& out) {
  auto it = o.find(key);
  if (it == o.end()) return true;
  if (!it->is_string()) {
    fail(join(path, key), "must be a string, not " + type_name(*it));
    return false;
  }
  out = it->get<std::string>();
  return true;
}

bool JsonReader::vec(const nlohmann::json& j, const std::string& path, std::size_t n, Vec3d& out) {
  if (!j.is_array() || j.size() != n) {
    fail(path, "must be an array of " + std::to_string(n) + " numbers");
    return false;
  }
  for (std::size_t i = 0; i < n; ++i) {
    if (!j[i].is_number()) {
      fail(path + "/" + std::to_string(i), "must be a number, not " + type_name(j[i]));
      return false;
    }
    out[i] = j[i].get<double>();
  }
  return true;
}

const nlohmann::json* JsonReader::array(const nlohmann::json& o, const std::string& key,
                                        const std::string& path) {
  auto it = o.find(key);
  if (it == o.end()) return nullptr;
  if (!it->is_array()) {
    fail(join(path, key), "must be an array, not " + type_name(*it));
    return nullptr;
  }
  return &*it;
}

void JsonReader::positive(double value, const std::string& path) {
  if (!(value > 0)) fail(path, "must be > 0 (got " + number_text(value) + ")");
}

void JsonReader::in_range(double value, double lo, double hi, bool lo_open,
                          const std::string& path) {
  bool ok = (lo_open ? value > lo : value >= lo) && value <= hi;
  if (!ok)
    fail(path, std::string("must be in ") + (lo_open ? "(" : "[") + number_text(lo) + ", " +
                   number_text(hi) + "] (got " + number_text(value) + ")");
}

}  // namespace shelter
