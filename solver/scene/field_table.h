#pragma once
/// A section of a scene file as one table of fields. Each field holds its key, how it is read
/// (with its checks, problems reported by JSON pointer) and how it is written, so the keys a
/// section allows, its reader and its writer come from one list and cannot disagree. A field
/// with no key is a rule over the fields read before it (it allows no key and writes nothing).
#include <functional>
#include <nlohmann/json.hpp>
#include <optional>
#include <set>
#include <string>
#include <utility>
#include <vector>

#include "scene/json_reader.h"

namespace shelter {

/// One key of a section of type S: its reader (checks included) and its writer.
template <class S>
struct Field {
  std::string key;  ///< the JSON key ("" for a rule)
  /// Reads the field from the section object `j` at `path` into `s`; an absent key leaves the
  /// default (and a number's check still sees it).
  std::function<void(JsonReader& r, const nlohmann::json& j, const std::string& path, S& s)> read;
  /// Writes the field of `s` into the section object `out` (may write nothing).
  std::function<void(const S& s, nlohmann::json& out)> write;
};

/// The fields of one section, in the order they are read (and their problems reported).
template <class S>
using Section = std::vector<Field<S>>;

/// The keys a section allows.
template <class S>
std::set<std::string> allowed_keys(const Section<S>& section) {
  std::set<std::string> keys;
  for (const auto& f : section)
    if (!f.key.empty()) keys.insert(f.key);
  return keys;
}

/// Reads the section object `j` at `path` into `s`: its unknown keys, then every field in
/// order. False (and a problem) when `j` is not an object.
template <class S>
bool read_section(JsonReader& r, const Section<S>& section, const nlohmann::json& j,
                  const std::string& path, S& s) {
  if (!r.object(j, path, allowed_keys(section))) return false;
  for (const auto& f : section) f.read(r, j, path, s);
  return true;
}

/// The section object of `s`: every field's writer in turn.
template <class S>
nlohmann::json write_section(const Section<S>& section, const S& s) {
  nlohmann::json out = nlohmann::json::object();
  for (const auto& f : section)
    if (f.write) f.write(s, out);
  return out;
}

/// A check of a number read at `path` (reports its own problem).
using NumberCheck = std::function<void(JsonReader& r, double value, const std::string& path)>;

/// "must be > 0 (got v)".
inline NumberCheck positive() {
  return [](JsonReader& r, double v, const std::string& path) { r.positive(v, path); };
}

/// "must be in [lo, hi] (got v)", or (lo, hi] when lo_open.
inline NumberCheck in_range(double lo, double hi, bool lo_open = false) {
  return [=](JsonReader& r, double v, const std::string& path) {
    r.in_range(v, lo, hi, lo_open, path);
  };
}

/// `message` unless ok(v).
inline NumberCheck unless(std::function<bool(double)> ok, std::string message) {
  return [=](JsonReader& r, double v, const std::string& path) {
    if (!ok(v)) r.fail(path, message);
  };
}

/// "must be >= 0", followed by ` note` when given.
inline NumberCheck non_negative(const std::string& note = "") {
  return unless([](double v) { return !(v < 0); },
                "must be >= 0" + (note.empty() ? "" : " " + note));
}

/// A number, checked when read (or left at its default).
template <class S>
Field<S> number(const std::string& key, double S::*m, NumberCheck check = nullptr) {
  return {key,
          [=](JsonReader& r, const nlohmann::json& j, const std::string& path, S& s) {
            if (r.number(j, key, path, s.*m) && check) check(r, s.*m, path + "/" + key);
          },
          [=](const S& s, nlohmann::json& out) { out[key] = s.*m; }};
}

/// What an unset optional number writes.
enum class Unset {
  kNull,  ///< null
  kOmit,  ///< nothing: scenes that leave it out hash as before the field existed
};

/// A number that may be null or absent (unset), checked when set.
template <class S>
Field<S> nullable(const std::string& key, std::optional<double> S::*m, NumberCheck check = nullptr,
                  Unset unset = Unset::kNull) {
  return {key,
          [=](JsonReader& r, const nlohmann::json& j, const std::string& path, S& s) {
            if (r.nullable_number(j, key, path, s.*m) && s.*m && check)
              check(r, *(s.*m), path + "/" + key);
          },
          [=](const S& s, nlohmann::json& out) {
            if (s.*m)
              out[key] = *(s.*m);
            else if (unset == Unset::kNull)
              out[key] = nullptr;
          }};
}

/// Free text.
template <class S>
Field<S> text(const std::string& key, std::string S::*m) {
  return {key,
          [=](JsonReader& r, const nlohmann::json& j, const std::string& path, S& s) {
            r.string(j, key, path, s.*m);
          },
          [=](const S& s, nlohmann::json& out) { out[key] = s.*m; }};
}

/// One of the strings `names`, kept as read; else `message`, followed by (got "...") when
/// `tell_got`.
template <class S>
Field<S> one_of(const std::string& key, std::string S::*m, std::vector<std::string> names,
                const std::string& message, bool tell_got) {
  return {key,
          [=](JsonReader& r, const nlohmann::json& j, const std::string& path, S& s) {
            if (!r.string(j, key, path, s.*m)) return;
            for (const auto& n : names)
              if (s.*m == n) return;
            r.fail(path + "/" + key, message + (tell_got ? " (got \"" + s.*m + "\")" : ""));
          },
          [=](const S& s, nlohmann::json& out) { out[key] = s.*m; }};
}

/// A value of type E written by name: each pair is (name, value); a name not listed is
/// `message` and leaves the default.
template <class S, class E>
Field<S> named(const std::string& key, E S::*m, std::vector<std::pair<std::string, E>> names,
               const std::string& message) {
  return {key,
          [=](JsonReader& r, const nlohmann::json& j, const std::string& path, S& s) {
            if (!j.contains(key)) return;
            std::string name;
            if (!r.string(j, key, path, name)) return;
            for (const auto& [n, v] : names)
              if (n == name) {
                s.*m = v;
                return;
              }
            r.fail(path + "/" + key, message);
          },
          [=](const S& s, nlohmann::json& out) {
            for (const auto& [n, v] : names)
              if (s.*m == v) out[key] = n;
          }};
}

/// Three numbers.
template <class S>
Field<S> vec3(const std::string& key, Vec3d S::*m) {
  return {key,
          [=](JsonReader& r, const nlohmann::json& j, const std::string& path, S& s) {
            if (j.contains(key)) r.vec(j.at(key), path + "/" + key, 3, s.*m);
          },
          [=](const S& s, nlohmann::json& out) { out[key] = s.*m; }};
}

/// A nested section, read when present.
template <class S, class Sub>
Field<S> nested(const std::string& key, Sub S::*m, Section<Sub> sub) {
  return {key,
          [=](JsonReader& r, const nlohmann::json& j, const std::string& path, S& s) {
            if (j.contains(key)) read_section(r, sub, j.at(key), path + "/" + key, s.*m);
          },
          [=](const S& s, nlohmann::json& out) { out[key] = write_section(sub, s.*m); }};
}

/// A nested section that exists only when the file gives it (as an object), written then.
template <class S, class Sub>
Field<S> optional_nested(const std::string& key, std::optional<Sub> S::*m, Section<Sub> sub) {
  return {key,
          [=](JsonReader& r, const nlohmann::json& j, const std::string& path, S& s) {
            if (!j.contains(key)) return;
            Sub value;
            if (read_section(r, sub, j.at(key), path + "/" + key, value)) s.*m = value;
          },
          [=](const S& s, nlohmann::json& out) {
            if (s.*m) out[key] = write_section(sub, *(s.*m));
          }};
}

/// An array of JSON values, each read by `read_one(value, path_of_item)`.
template <class Read>
void read_items(JsonReader& r, const nlohmann::json& j, const std::string& key,
                const std::string& path, Read read_one) {
  if (const nlohmann::json* arr = r.array(j, key, path))
    for (std::size_t i = 0; i < arr->size(); ++i)
      read_one((*arr)[i], path + "/" + key + "/" + std::to_string(i));
}

/// An array field of value items: `read_one(r, value, path, item)`, `write_one(item)`.
template <class S, class T, class Read, class Write>
Field<S> items(const std::string& key, std::vector<T> S::*m, Read read_one, Write write_one) {
  return {key,
          [=](JsonReader& r, const nlohmann::json& j, const std::string& path, S& s) {
            if (!r.array(j, key, path)) return;
            (s.*m).clear();
            read_items(r, j, key, path, [&](const nlohmann::json& v, const std::string& p) {
              T item;
              read_one(r, v, p, item);
              (s.*m).push_back(item);
            });
          },
          [=](const S& s, nlohmann::json& out) {
            nlohmann::json a = nlohmann::json::array();
            for (const auto& item : s.*m) a.push_back(write_one(item));
            out[key] = a;
          }};
}

/// A rule over the fields read before it, at the section's path.
template <class S>
Field<S> rule(std::function<void(JsonReader& r, const std::string& path, S& s)> check) {
  return {"",
          [=](JsonReader& r, const nlohmann::json&, const std::string& path, S& s) {
            check(r, path, s);
          },
          nullptr};
}

}  // namespace shelter
