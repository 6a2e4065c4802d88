#include "api_routes.h"

#include <functional>
#include <vector>

#include "api_error.h"
#include "api_handlers.h"
#include "static_files.h"

namespace shelter {

namespace {

using Handler = void (*)(StudyService&, const httplib::Request&, httplib::Response&);

/// One path and what answers its GET and POST (nullptr: that method gets 405).
struct Route {
  const char* pattern;
  Handler get;
  Handler post;
  bool worker = false;  ///< a worker endpoint: needs the token, may carry a large body
};

const std::vector<Route>& routes() {
  static const std::vector<Route> table = {
      {R"(/api/health)", get_health, nullptr},
      {R"(/api/presets)", get_presets, nullptr},
      {R"(/api/studies)", get_studies, post_study},
      {R"(/api/studies/estimate)", nullptr, post_study_estimate},
      {R"(/api/studies/([^/]+))", get_study, nullptr},
      {R"(/api/studies/([^/]+)/cancel)", nullptr, post_cancel},
      {R"(/api/studies/([^/]+)/retry)", nullptr, post_retry},
      {R"(/api/studies/([^/]+)/trials)", get_study_trials, nullptr},
      {R"(/api/trials/([^/]+))", get_trial, nullptr},
      {R"(/api/trials/([^/]+)/series)", get_trial_series, nullptr},
      {R"(/api/trials/([^/]+)/series\.csv)", get_trial_series_csv, nullptr},
      {R"(/api/workers/claim)", nullptr, post_worker_claim, true},
      {R"(/api/workers/trials/([^/]+)/heartbeat)", nullptr, post_worker_heartbeat, true},
      {R"(/api/workers/trials/([^/]+)/result)", nullptr, post_worker_result, true},
      {R"(/api/workers/trials/([^/]+)/release)", nullptr, post_worker_release, true},
  };
  return table;
}

/// Runs a handler and turns what it throws into a JSON error reply.
void guarded(const std::function<void()>& body, httplib::Response& res) {
  try {
    body();
  } catch (const ApiError& e) {
    reply_error(res, e);
  } catch (const InputError& e) {
    reply_error(res, ApiError(400, "invalid study", e.problems()));
  } catch (const std::exception& e) {
    reply_error(res, ApiError(500, std::string("internal error: ") + e.what()));
  }
}

httplib::Server::Handler not_allowed(const std::string& allow) {
  return [allow](const httplib::Request& req, httplib::Response& res) {
    res.set_header("Allow", allow);
    reply_error(res, ApiError(405, req.method + " is not allowed here; allowed: " + allow));
  };
}

void add_other_methods(httplib::Server& server, const std::string& pattern,
                       const std::string& allow, bool get, bool post) {
  const auto refuse = not_allowed(allow);
  if (!get) server.Get(pattern, refuse);
  if (!post) server.Post(pattern, refuse);
  server.Put(pattern, refuse);
  server.Patch(pattern, refuse);
  server.Delete(pattern, refuse);
  server.Options(pattern, refuse);
}

}  // namespace

bool has_token(const httplib::Request& req, const std::string& token) {
  const std::string header = req.get_header_value("Authorization");
  const std::string prefix = "Bearer ";
  if (header.size() != prefix.size() + token.size() || header.compare(0, prefix.size(), prefix))
    return false;
  unsigned char diff = 0;
  for (std::size_t i = 0; i < token.size(); ++i)
    diff |= static_cast<unsigned char>(header[prefix.size() + i] ^ token[i]);
  return diff == 0;
}

void add_routes(httplib::Server& server, StudyService& service, const std::filesystem::path& web) {
  for (const Route& r : routes()) {
    std::string allow = r.get ? "GET" : "";
    if (r.post) allow += allow.empty() ? "POST" : ", POST";
    if (r.get)
      server.Get(r.pattern,
                 [&service, h = r.get](const httplib::Request& req, httplib::Response& res) {
                   guarded([&] { h(service, req, res); }, res);
                 });
    if (r.post)
      server.Post(r.pattern, [&service, h = r.post, worker = r.worker](const httplib::Request& req,
                                                                       httplib::Response& res) {
        guarded(
            [&] {
              const ServerConfig& c = service.config();
              if ((worker || !c.token.empty()) && (c.token.empty() || !has_token(req, c.token)))
                throw ApiError(401, "this request needs the header Authorization: Bearer TOKEN");
              // The library's limit admits a worker's result; every other body keeps max_body.
              if (!worker && req.body.size() > c.max_body)
                throw ApiError(
                    413, "request body over the limit of " + std::to_string(c.max_body) + " bytes");
              h(service, req, res);
            },
            res);
      });
    add_other_methods(server, r.pattern, allow, r.get != nullptr, r.post != nullptr);
  }
  const auto unknown = [](const httplib::Request& req, httplib::Response& res) {
    reply_error(res, ApiError(404, "no API endpoint " + req.path));
  };
  server.Get(R"(/api(/.*)?)", unknown);
  server.Post(R"(/api(/.*)?)", unknown);
  server.Get(R"(/.*)", [web](const httplib::Request& req, httplib::Response& res) {
    guarded([&] { serve_static(web, req, res); }, res);
  });
  add_other_methods(server, R"(/.*)", "GET", true, false);
}

}  // namespace shelter
