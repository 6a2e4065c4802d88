#include "request_params.h"

#include <sstream>

#include "api_error.h"

namespace shelter {

namespace {

std::optional<long long> parse_int(const std::string& text) {
  try {
    std::size_t used = 0;
    const long long v = std::stoll(text, &used);
    if (used == text.size()) return v;
  } catch (const std::exception&) {  // not a number, or out of range
  }
  return std::nullopt;
}

}  // namespace

std::int64_t path_id(const httplib::Request& req, const char* what) {
  const std::string text = req.matches.size() > 1 ? req.matches[1].str() : "";
  const auto id = parse_int(text);
  if (!id || *id <= 0) throw ApiError(404, std::string("no ") + what + " " + text);
  return *id;
}

std::vector<std::string> query_list(const httplib::Request& req, const std::string& name) {
  std::vector<std::string> out;
  if (!req.has_param(name)) return out;
  std::stringstream in(req.get_param_value(name));
  for (std::string item; std::getline(in, item, ',');)
    if (!item.empty()) out.push_back(item);
  return out;
}

std::optional<long long> query_int(const httplib::Request& req, const std::string& name,
                                   long long min) {
  if (!req.has_param(name)) return std::nullopt;
  const std::string text = req.get_param_value(name);
  const auto v = parse_int(text);
  if (!v || *v < min)
    throw ApiError(
        400, "bad query parameter",
        {{"?" + name, "must be an integer >= " + std::to_string(min) + ", not \"" + text + "\""}});
  return v;
}

}  // namespace shelter
