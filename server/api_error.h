#pragma once
/// Error replies of the API: `{"error": ..., "details": [{"path": ..., "message": ...}]}`.
#include <httplib.h>

#include <nlohmann/json.hpp>
#include <stdexcept>
#include <string>
#include <vector>

#include "scene/scene_error.h"

namespace shelter {

/// A refused request: HTTP status, a one-line error and the problems by path.
class ApiError : public std::runtime_error {
 public:
  /// Builds the error; `details` may be empty.
  ApiError(int status, const std::string& error, std::vector<InputProblem> details = {});
  /// HTTP status code.
  int status() const { return status_; }
  /// The problems, each with its JSON path (or query parameter).
  const std::vector<InputProblem>& details() const { return details_; }

 private:
  int status_;
  std::vector<InputProblem> details_;
};

/// The JSON body of an error reply.
nlohmann::json error_json(const std::string& error, const std::vector<InputProblem>& details = {});

/// Sets `res` to a JSON reply with `status`.
void reply_json(httplib::Response& res, int status, const nlohmann::json& body);

/// Sets `res` to an error reply.
void reply_error(httplib::Response& res, const ApiError& e);

}  // namespace shelter
