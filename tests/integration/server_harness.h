#pragma once
/// Runs the real `shelter serve` on a free 127.0.0.1 port for the server tests, and the
/// helpers they share: HTTP calls, raw requests, SQL on the store file.
#include <httplib.h>
#include <sys/types.h>

#include <filesystem>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "support/cli_store_support.h"

namespace shelter::test {

/// A fresh, empty temporary directory for one test.
std::filesystem::path server_work_dir(const std::string& name);

/// A `shelter serve` process; SIGKILLed by the destructor when still running.
class ServerProcess {
 public:
  /// Starts `PROGRAM serve --db DB --port 0 ARGS...` (PROGRAM: `shelter`, or a test build of
  /// the server) and waits until it listens.
  ServerProcess(const std::filesystem::path& db, const std::vector<std::string>& args,
                const std::filesystem::path& log, const std::string& program = SHELTER_BINARY);
  ~ServerProcess();
  ServerProcess(const ServerProcess&) = delete;
  ServerProcess& operator=(const ServerProcess&) = delete;

  /// Its process id (-1 when not running).
  pid_t pid() const { return pid_; }
  /// The port it listens on (0 when it did not start).
  int port() const { return port_; }
  /// A client for it.
  httplib::Client client() const;
  /// Sends `signal` and waits for the exit; returns the wait status.
  int stop(int signal);
  /// Everything it printed so far.
  std::string log() const;

 private:
  pid_t pid_ = -1;
  int port_ = 0;
  std::filesystem::path log_;
};

/// POSTs a study document; its id when the server answers 201, else 0.
long long submit_study(httplib::Client& c, const nlohmann::json& spec);

/// How many trials of the store match the SQL condition `where`, as text.
std::string count_trials(const std::filesystem::path& db, const std::string& where);

/// The body of a reply as JSON (null when it is not JSON).
nlohmann::json body_json(const httplib::Result& r);

/// Sends `GET target` verbatim over a socket (no client normalisation); returns the status
/// code and fills `body`.
int raw_get(int port, const std::string& target, std::string& body);

/// Polls GET /api/studies/ID until its status is `status` or `timeout_s` passes; returns the
/// last study document.
nlohmann::json wait_for_status(httplib::Client& c, long long id, const std::string& status,
                               double timeout_s);

/// How many file descriptors of process `pid` are open on `file` (its SQLite connections).
int open_descriptors(pid_t pid, const std::filesystem::path& file);

/// Everything the store holds, as text, to show that a request changed nothing.
std::string store_fingerprint(const std::filesystem::path& db);

}  // namespace shelter::test
