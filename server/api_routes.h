#pragma once
/// The route table: which handler answers which path and method, the token rule for
/// mutating requests, 405 for a known path with another method, and error replies.
#include <httplib.h>

#include <filesystem>

#include "study_service.h"

namespace shelter {

/// Registers every API route and the static pages of `web_root` (canonical) on `server`.
void add_routes(httplib::Server& server, StudyService& service,
                const std::filesystem::path& web_root);

/// True when `req` carries `Authorization: Bearer TOKEN` (compared in constant time).
bool has_token(const httplib::Request& req, const std::string& token);

}  // namespace shelter
