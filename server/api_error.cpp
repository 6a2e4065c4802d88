#include "api_error.h"

namespace shelter {

using nlohmann::json;

ApiError::ApiError(int status, const std::string& error, std::vector<InputProblem> details)
    : std::runtime_error(error), status_(status), details_(std::move(details)) {}

json error_json(const std::string& error, const std::vector<InputProblem>& details) {
  json d = json::array();
  for (const auto& p : details) d.push_back({{"path", p.path}, {"message", p.message}});
  return {{"error", error}, {"details", d}};
}

void reply_json(httplib::Response& res, int status, const json& body) {
  res.status = status;
  res.set_content(body.dump(), "application/json");
}

void reply_error(httplib::Response& res, const ApiError& e) {
  json body = error_json(e.what(), e.details());
  if (e.extra().is_object()) body.update(e.extra());
  reply_json(res, e.status(), body);
  if (e.status() == 401) res.set_header("WWW-Authenticate", "Bearer");
}

}  // namespace shelter
