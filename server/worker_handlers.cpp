// The worker endpoints: a `shelter worker` claims a trial by a long poll,
// heartbeats its lease and posts the outcome; the server writes the store.
#include "api_error.h"
#include "api_handlers.h"
#include "execution/trial_wire.h"
#include "request_params.h"

namespace shelter {

using nlohmann::json;

namespace {

constexpr double kMaxPollS = 20;  // below the worker's read timeout (worker_client)

/// The pool, or ApiError 409 when this server runs its trials itself.
HttpWorkers& pool(StudyService& s) {
  HttpWorkers* w = s.http_workers();
  if (!w)
    throw ApiError(409,
                   "this server runs its trials on its own threads; start it with "
                   "--remote-slots N to hand them to `shelter worker` processes");
  return *w;
}

json body_object(const httplib::Request& req) {
  json doc = json::parse(req.body, nullptr, false);
  if (doc.is_discarded() || !doc.is_object())
    throw ApiError(400, "the body must be a JSON object", {{"/", "not a JSON object"}});
  return doc;
}

std::string lease_of(const json& doc) {
  if (!doc.contains("lease") || !doc["lease"].is_string())
    throw ApiError(400, "invalid request", {{"/lease", "is required (the claim's lease key)"}});
  return doc["lease"].get<std::string>();
}

void not_held(std::int64_t id) {
  throw ApiError(409, "this worker does not hold trial " + std::to_string(id) +
                          " (never handed to it, taken back after its lease ran out, or "
                          "cancelled); nothing was stored");
}

}  // namespace

void post_worker_claim(StudyService& s, const httplib::Request& req, httplib::Response& res) {
  HttpWorkers& workers = pool(s);
  const json doc = body_object(req);
  if (!doc.contains("worker") || !doc["worker"].is_string() ||
      doc["worker"].get<std::string>().empty())
    throw ApiError(400, "invalid request", {{"/worker", "is required (a non-empty name)"}});
  double wait_s = 10;
  if (doc.contains("wait_s")) {
    if (!doc["wait_s"].is_number() || !(doc["wait_s"].get<double>() >= 0))
      throw ApiError(400, "invalid request", {{"/wait_s", "must be a number >= 0"}});
    wait_s = std::min(kMaxPollS, doc["wait_s"].get<double>());
  }
  const auto given = workers.claim(doc["worker"].get<std::string>(), wait_s);
  if (!given) {
    res.status = 204;
    return;
  }
  json out = given->trial;
  out["lease"] = given->lease;
  out["lease_s"] = given->terms.lease_s;
  out["heartbeat_s"] = given->terms.heartbeat_s();
  out["threads"] = s.config().threads_per_trial;
  reply_json(res, 200, out);
}

void post_worker_heartbeat(StudyService& s, const httplib::Request& req, httplib::Response& res) {
  HttpWorkers& workers = pool(s);
  const std::int64_t id = path_id(req, "trial");
  if (workers.heartbeat(id, lease_of(body_object(req))) != WorkerReply::Accepted) not_held(id);
  reply_json(res, 200, {{"trial", id}, {"held", true}});
}

void post_worker_release(StudyService& s, const httplib::Request& req, httplib::Response& res) {
  HttpWorkers& workers = pool(s);
  const std::int64_t id = path_id(req, "trial");
  if (workers.release(id, lease_of(body_object(req))) != WorkerReply::Accepted) not_held(id);
  reply_json(res, 200, {{"trial", id}, {"released", true}});
}

void post_worker_result(StudyService& s, const httplib::Request& req, httplib::Response& res) {
  HttpWorkers& workers = pool(s);
  const std::int64_t id = path_id(req, "trial");
  const json doc = body_object(req);
  const std::string lease = lease_of(doc);
  if (!doc.contains("outcome"))
    throw ApiError(400, "invalid result", {{"/outcome", "is required"}});
  TrialOutcome outcome;
  try {
    outcome = outcome_from_wire(doc["outcome"]);
  } catch (const InputError& e) {
    std::vector<InputProblem> problems = e.problems();
    for (auto& p : problems) p.path = "/outcome" + (p.path == "/" ? "" : p.path);
    throw ApiError(400, "invalid result", problems);
  }
  if (workers.finish(id, lease, std::move(outcome)) != WorkerReply::Accepted) not_held(id);
  reply_json(res, 200, {{"trial", id}, {"accepted", true}});
}

}  // namespace shelter
