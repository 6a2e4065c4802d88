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
  /// Fields added to the reply beside error and details (e.g. a refused study's estimate).
  const nlohmann::json& extra() const { return extra_; }
  /// Adds fields to the reply; returns the error, for `throw ApiError(...).with(...)`.
  ApiError& with(nlohmann::json extra) {
    extra_ = std::move(extra);
    return *this;
  }

 private:
  int status_;
  std::vector<InputProblem> details_;
  nlohmann::json extra_;
};

/// The JSON body of an error reply.
nlohmann::json error_json(const std::string& error, const std::vector<InputProblem>& details = {});

/// Sets `res` to a JSON reply with `status`.
void reply_json(httplib::Response& res, int status, const nlohmann::json& body);

/// Sets `res` to an error reply.
void reply_error(httplib::Response& res, const ApiError& e);

}  // namespace shelter
