// `shelter serve --db FILE [--host 127.0.0.1] [--port 8080] [--workers N] [--token-file F]
// [--max-queue Q] ...`: one process that owns the store, runs queued studies and answers HTTP.
#include <signal.h>

#include <cstdio>
#include <cstdlib>

#include "api_server.h"
#include "commands.h"
#include "scene_files.h"
#include "study_service.h"
#include "token_file.h"

namespace shelter::cli {

namespace {

struct ServeArgs {
  ServerConfig config;
  std::string token_file;
};

std::string web_dir_default() {
  if (const char* env = std::getenv("SHELTER_WEB_DIR"); env && *env) return env;
  return SHELTER_DEFAULT_WEB_DIR;
}

/// The first bad setting, named by its flag ("" when all are fine).
std::string bad_setting(const ServerConfig& c) {
  if (c.port < 0 || c.port > 65535) return "--port: must be 0..65535";
  if (c.workers < 1) return "--workers: must be >= 1";
  if (c.threads_per_trial < 1) return "--threads-per-trial: must be >= 1";
  if (c.http_threads < 1) return "--http-threads: must be >= 1";
  if (c.max_queue < 1) return "--max-queue: must be >= 1";
  if (c.max_body < 1) return "--max-body: must be >= 1";
  if (!(c.max_cost > 0)) return "--max-cost: must be > 0";
  if (!(c.max_particles > 0)) return "--max-particles: must be > 0";
  if (!(c.max_seconds >= 0)) return "--max-seconds: must be >= 0 (0 = no cap)";
  if (!(c.lease.grace_s >= 0)) return "--grace-s: must be >= 0";
  if (!(c.lease.lease_s > 0)) return "--lease-s: must be > 0";
  if (c.remote_slots < 0) return "--remote-slots: must be >= 0";
  return "";
}

int serve(ServeArgs& a) {
  ServerConfig& c = a.config;
  if (const std::string bad = bad_setting(c); !bad.empty()) {
    std::fprintf(stderr, "error: %s\n", bad.c_str());
    return kExitBadInput;
  }
  if (!a.token_file.empty() && (c.token = read_token(a.token_file)).empty()) return kExitBadInput;
  if (c.remote_slots > 0 && c.token.empty()) {
    std::fprintf(stderr,
                 "error: --remote-slots: needs --token-file (workers must hold the token)\n");
    return kExitBadInput;
  }
  // SIGINT and SIGTERM are blocked in every thread (the workers inherit the mask) and taken
  // by sigwait below: the stop request needs no handler and no process-wide flag.
  sigset_t stop_signals;
  sigemptyset(&stop_signals);
  sigaddset(&stop_signals, SIGINT);
  sigaddset(&stop_signals, SIGTERM);
  pthread_sigmask(SIG_BLOCK, &stop_signals, nullptr);
  try {
    StudyService service(c);
    ApiServer api(service);
    const int port = api.start();
    std::printf(
        "shelter serve: listening on http://%s:%d (db %s, %d worker(s), %d studies "
        "resumed%s)\n",
        c.host.c_str(), port, c.db.c_str(), service.queue().workers(), service.resumed(),
        c.remote_slots > 0 ? ", sweep trials go to `shelter worker`s" : "");
    std::fflush(stdout);
    int sig = 0;
    sigwait(&stop_signals, &sig);
    std::printf("shelter serve: %s: stopping (running trials may finish for %.0f s)\n",
                sig == SIGINT ? "SIGINT" : "SIGTERM", c.lease.grace_s);
    std::fflush(stdout);
    if (HttpWorkers* workers = service.http_workers()) {
      // Workers' results still arrive during the grace period; nothing new is handed out.
      workers->stop();
      service.stop(c.lease.grace_s);
      api.stop();
    } else {
      api.stop();
      service.stop(c.lease.grace_s);
    }
    std::printf("shelter serve: stopped; unfinished studies stay queued for the next start\n");
    return kExitOk;
  } catch (const std::exception& e) {
    std::fprintf(stderr, "error: %s\n", e.what());
    return kExitError;
  }
}

}  // namespace

Runner add_serve_command(CLI::App& app) {
  auto a = std::make_shared<ServeArgs>();
  a->config.scenes_dir = scenes_dir();
  a->config.web_dir = web_dir_default();
  ServerConfig& c = a->config;
  CLI::App* cmd = app.add_subcommand("serve", "Run studies and answer the HTTP API");
  cmd->add_option("--db", c.db, "SQLite store this process owns (created when absent)")->required();
  cmd->add_option("--host", c.host, "Address to bind")->capture_default_str();
  cmd->add_option("--port", c.port, "TCP port (0 = any free port)")->capture_default_str();
  cmd->add_option("--workers", c.workers, "Studies run at once")->capture_default_str();
  cmd->add_option("--token-file", a->token_file,
                  "File holding the bearer token that mutating requests must carry");
  cmd->add_option("--max-queue", c.max_queue, "Studies that may wait for a worker")
      ->capture_default_str();
  cmd->add_option("--max-body", c.max_body, "Largest request body in bytes")->capture_default_str();
  cmd->add_option("--max-cost", c.max_cost, "Largest estimated trial cost (particles x steps)")
      ->capture_default_str();
  cmd->add_option("--max-particles", c.max_particles, "Largest estimated trial particle count")
      ->capture_default_str();
  cmd->add_option("--max-seconds", c.max_seconds,
                  "Largest predicted wall time of a trial in seconds (0 = no cap; the rate is "
                  "fitted to the store's runs)")
      ->capture_default_str();
  cmd->add_option("--grace-s", c.lease.grace_s, "Seconds running trials may finish at stop")
      ->capture_default_str();
  cmd->add_option("--lease-s", c.lease.lease_s, "Lease of a running trial in seconds")
      ->capture_default_str();
  cmd->add_option("--http-threads", c.http_threads, "HTTP request threads")->capture_default_str();
  cmd->add_option("--remote-slots", c.remote_slots,
                  "Hand each sweep's trials to `shelter worker` processes, this many at once "
                  "(0 = run them on this process's threads; needs --token-file)")
      ->capture_default_str();
  cmd->add_option("--threads-per-trial", c.threads_per_trial, "OpenMP threads of each trial")
      ->capture_default_str();
  cmd->add_option("--web-dir", c.web_dir, "Static pages served at /")->capture_default_str();
  return [a, cmd]() -> int { return *cmd ? serve(*a) : -1; };
}

}  // namespace shelter::cli
