// `shelter worker --server URL --token-file F [--threads N] [--idle-exit S] [--max-trials K]`:
// runs trials that a `shelter serve --remote-slots N` hands out, through the one worker loop
// (execution/trial_worker.h). It claims one by a long poll, heartbeats its lease while it runs
// it, and posts the outcome; the server alone writes the store. Any scheduler scales a study with it: a Slurm array, a Kubernetes
// Job, ssh.
// The solver's headers (Eigen) come before httplib's: <resolv.h> defines a macro `_res` that
// Eigen uses as a parameter name.
#include "execution/trial_worker.h"
// then httplib and the system headers
#include <httplib.h>
#include <unistd.h>

#include <atomic>
#include <chrono>
#include <csignal>
#include <cstdio>
#include <mutex>
#include <thread>

#include "commands.h"
#include "execution/trial_wire.h"
#include "store/lease_owner.h"
#include "store/lease_terms.h"
#include "token_file.h"

namespace shelter::cli {

namespace {

std::atomic<bool> g_worker_stop{false};  // set by SIGINT/SIGTERM; the only process-wide state
extern "C" void on_worker_signal(int) {
  g_worker_stop.store(true);
}

constexpr double kPollS = 10;  // the server caps its long poll at 20 s, below the read timeout

struct WorkerArgs {
  std::string server;
  std::string token_file;
  std::string name;
  int threads = 0;
  double idle_exit_s = 0;
  int max_trials = 0;
};

using Clock = std::chrono::steady_clock;

double seconds_since(Clock::time_point t) {
  return std::chrono::duration<double>(Clock::now() - t).count();
}

/// One connection to the server with the token on every request.
class ServerLink {
 public:
  ServerLink(const std::string& url, const std::string& token) : client_(url) {
    client_.set_bearer_token_auth(token);
    client_.set_connection_timeout(5, 0);
    client_.set_read_timeout(30, 0);
    client_.set_write_timeout(60, 0);
  }
  bool valid() const { return client_.is_valid(); }
  /// POSTs a JSON body; the status (0 when the server could not be reached) and the reply.
  int post(const std::string& path, const nlohmann::json& body, nlohmann::json& reply) {
    std::lock_guard lock(mutex_);
    const auto res = client_.Post(path, body.dump(), "application/json");
    if (!res) return 0;
    reply = nlohmann::json::parse(res->body, nullptr, false);
    return res->status;
  }

 private:
  std::mutex mutex_;
  httplib::Client client_;
};

std::string error_of(const nlohmann::json& reply) {
  return reply.is_object() && reply.contains("error") && reply["error"].is_string()
             ? reply["error"].get<std::string>()
             : std::string("(no message)");
}

/// A `shelter serve --remote-slots N` as the worker's coordinator: a trial by long poll, its
/// lease kept by heartbeat, the outcome posted; a trial stopped by a signal is released.
class HttpTrialLink : public TrialLink {
 public:
  HttpTrialLink(ServerLink& link, const WorkerArgs& a, std::string name)
      : link_(link), args_(a), name_(std::move(name)) {}

  std::optional<HandedTrial> next() override {
    if (args_.idle_exit_s > 0 && seconds_since(idle_since_) > args_.idle_exit_s) {
      std::printf("shelter worker %s: idle for %.0f s; %d trial(s) run; exiting\n", name_.c_str(),
                  args_.idle_exit_s, ran_);
      end(kExitOk);
      return std::nullopt;
    }
    nlohmann::json reply;
    const double wait = args_.idle_exit_s > 0 ? std::min(kPollS, args_.idle_exit_s) : kPollS;
    const int status =
        link_.post("/api/workers/claim", {{"worker", name_}, {"wait_s", wait}}, reply);
    if (status == 0) {
      if (!unreachable_)
        std::fprintf(stderr, "shelter worker: %s unreachable; retrying\n", args_.server.c_str());
      unreachable_ = true;
      std::this_thread::sleep_for(std::chrono::seconds(1));
      return std::nullopt;
    }
    unreachable_ = false;
    if (status == 204) return std::nullopt;
    if (status != 200) {
      std::fprintf(stderr, "error: --server %s: HTTP %d: %s\n", args_.server.c_str(), status,
                   error_of(reply).c_str());
      end(status == 401 ? kExitBadInput : kExitError);
      return std::nullopt;
    }
    try {
      HandedTrial h{trial_from_wire(reply),
                    args_.threads > 0 ? args_.threads : reply.value("threads", 1)};
      lease_ = reply.at("lease").get<std::string>();
      heartbeat_s_ = reply.value("heartbeat_s", LeaseTerms{}.heartbeat_s());
      last_beat_ = Clock::now();
      std::printf("trial %lld (number %d): running on %d thread(s)\n",
                  static_cast<long long>(h.trial.id), h.trial.number, h.threads);
      std::fflush(stdout);
      return h;
    } catch (const std::exception& e) {  // a malformed hand-out: the lease runs out on it
      std::fprintf(stderr, "shelter worker: cannot run the trial handed out: %s\n", e.what());
      idle_since_ = Clock::now();
      return std::nullopt;
    }
  }

  bool keep(const HandedTrial& h) override {
    if (seconds_since(last_beat_) < heartbeat_s_) return true;
    last_beat_ = Clock::now();
    nlohmann::json reply;
    if (link_.post(path(h, "heartbeat"), {{"lease", lease_}}, reply) != 409) return true;
    std::printf("trial %lld: taken back by the server (%s); stopping it\n",
                static_cast<long long>(h.trial.id), error_of(reply).c_str());
    idle_since_ = Clock::now();
    return false;
  }

  void report(const HandedTrial& h, const TrialOutcome& outcome) override {
    idle_since_ = Clock::now();
    nlohmann::json reply;
    const int status =
        link_.post(path(h, "result"), {{"lease", lease_}, {"outcome", outcome_to_wire(outcome)}},
                   reply);
    if (status != 200) {
      std::printf("trial %lld: result not stored (HTTP %d: %s)\n",
                  static_cast<long long>(h.trial.id), status, error_of(reply).c_str());
    } else {
      std::printf("trial %lld (number %d): %s in %.2f s\n", static_cast<long long>(h.trial.id),
                  h.trial.number, state_name(outcome.status), outcome.wall_s);
      ++ran_;
    }
    std::fflush(stdout);
    if (args_.max_trials > 0 && ran_ >= args_.max_trials) end(kExitOk);
  }

  void hand_back(const HandedTrial& h) override {
    nlohmann::json reply;
    const int status = link_.post(path(h, "release"), {{"lease", lease_}}, reply);
    std::printf("trial %lld: stopped; %s\n", static_cast<long long>(h.trial.id),
                status == 200 ? "handed back to the server's queue"
                              : "the server takes it back when its lease runs out");
    std::fflush(stdout);
  }

  bool stopping() const override { return exit_code_ >= 0 || g_worker_stop.load(); }

  /// The exit code the loop ended with: its own, or cancelled by a signal.
  int exit_code() const { return exit_code_ >= 0 ? exit_code_ : kExitCancelled; }
  /// Trials whose results the server stored.
  int ran() const { return ran_; }

 private:
  static std::string path(const HandedTrial& h, const char* what) {
    return "/api/workers/trials/" + std::to_string(h.trial.id) + "/" + what;
  }
  void end(int code) {
    if (exit_code_ < 0) exit_code_ = code;
  }

  ServerLink& link_;
  const WorkerArgs& args_;
  std::string name_;
  std::string lease_;
  double heartbeat_s_ = LeaseTerms{}.heartbeat_s();
  Clock::time_point last_beat_ = Clock::now(), idle_since_ = Clock::now();
  bool unreachable_ = false;
  int ran_ = 0;
  int exit_code_ = -1;
};

int run_worker(const WorkerArgs& a) {
  if (a.threads < 0 || a.idle_exit_s < 0 || a.max_trials < 0) {
    std::fprintf(stderr,
                 "error: --threads, --idle-exit, --max-trials: must be >= 0 (0 = default)\n");
    return kExitBadInput;
  }
  const std::string token = read_token(a.token_file);
  if (token.empty()) return kExitBadInput;
  ServerLink link(a.server, token);
  if (!link.valid()) {
    std::fprintf(stderr, "error: --server %s: not a URL like http://127.0.0.1:8080\n",
                 a.server.c_str());
    return kExitBadInput;
  }
  std::signal(SIGINT, on_worker_signal);
  std::signal(SIGTERM, on_worker_signal);
  const std::string name = a.name.empty() ? this_lease_owner() : a.name;
  std::printf("shelter worker %s: taking trials from %s\n", name.c_str(), a.server.c_str());
  std::fflush(stdout);
  HttpTrialLink trials(link, a, name);
  run_handed_trials(trials);
  if (trials.exit_code() == kExitCancelled)
    std::printf("shelter worker %s: stopped by a signal; %d trial(s) run\n", name.c_str(),
                trials.ran());
  return trials.exit_code();
}

}  // namespace

Runner add_worker_command(CLI::App& app) {
  auto a = std::make_shared<WorkerArgs>();
  CLI::App* cmd = app.add_subcommand(
      "worker", "Run trials handed out by a `shelter serve --remote-slots N` over HTTP");
  cmd->add_option("--server", a->server, "The server's URL, e.g. http://127.0.0.1:8080")
      ->required();
  cmd->add_option("--token-file", a->token_file, "File holding the server's bearer token")
      ->required();
  cmd->add_option("--threads", a->threads,
                  "OpenMP threads of each trial (0 = what the server says)");
  cmd->add_option("--idle-exit", a->idle_exit_s,
                  "Exit after this many seconds without a trial (0 = never)");
  cmd->add_option("--max-trials", a->max_trials, "Exit after this many trials (0 = no limit)");
  cmd->add_option("--name", a->name, "Name shown by the server (default host:pid)");
  return [a, cmd]() -> int { return *cmd ? run_worker(*a) : -1; };
}

}  // namespace shelter::cli
