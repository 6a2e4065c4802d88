#pragma once
/// Reading a request's path captures and query parameters, with errors that name them.
#include <httplib.h>

#include <cstdint>
#include <optional>
#include <string>
#include <vector>

namespace shelter {

/// The row id captured as req.matches[1]; throws ApiError 404 ("no WHAT N") when it is not one.
std::int64_t path_id(const httplib::Request& req, const char* what);

/// The comma-separated values of query parameter `name` (empty when absent).
std::vector<std::string> query_list(const httplib::Request& req, const std::string& name);

/// Query parameter `name` as an integer >= `min`; nullopt when absent; throws ApiError 400
/// naming `?name` when it is not one.
std::optional<long long> query_int(const httplib::Request& req, const std::string& name,
                                   long long min);

}  // namespace shelter
