#pragma once
/// Strict reading of JSON objects with problems reported by JSON pointer.
#include <nlohmann/json.hpp>
#include <optional>
#include <set>
#include <string>
#include <vector>

#include "scene/scene.h"
#include "scene/scene_error.h"

namespace shelter {

/// Reads fields from nested JSON objects, collecting every problem with its path.
class JsonReader {
 public:
  /// Problems are appended to `problems`.
  explicit JsonReader(std::vector<InputProblem>& problems) : problems_(problems) {}

  /// Records a problem at `path`.
  void fail(const std::string& path, const std::string& message);
  /// True while no problem has been recorded.
  bool ok() const { return problems_.empty(); }
  /// True when `j` is an object whose keys are all in `allowed`; reports the rest.
  bool object(const nlohmann::json& j, const std::string& path,
              const std::set<std::string>& allowed);
  /// Reads an optional number; false (and a problem) when present with another type.
  bool number(const nlohmann::json& o, const std::string& key, const std::string& path,
              double& out);
  /// Reads an optional number that may be null (null leaves `out` empty).
  bool nullable_number(const nlohmann::json& o, const std::string& key, const std::string& path,
                       std::optional<double>& out);
  /// Reads an optional string.
  bool string(const nlohmann::json& o, const std::string& key, const std::string& path,
              std::string& out);
  /// Reads a vector of `n` numbers.
  bool vec(const nlohmann::json& j, const std::string& path, std::size_t n, Vec3d& out);
  /// Reads an optional array; false when present and not an array.
  const nlohmann::json* array(const nlohmann::json& o, const std::string& key,
                              const std::string& path);
  /// Requires `value > 0` (reports "must be > 0").
  void positive(double value, const std::string& path);
  /// Requires lo <= value <= hi (or lo < value when lo_open).
  void in_range(double value, double lo, double hi, bool lo_open, const std::string& path);

 private:
  std::vector<InputProblem>& problems_;
};

/// A number as the messages print it (iostream's default form, e.g. 0.1, 1e+06).
std::string number_text(double v);

/// Escapes a key for use in a JSON pointer (RFC 6901).
std::string pointer_escape(const std::string& key);

}  // namespace shelter
