#pragma once
/// The HTTP side of `shelter serve`: a cpp-httplib server with an explicit thread pool,
/// read/write timeouts, a body limit, JSON error replies and the routes of api_routes.
#include <httplib.h>

#include <memory>
#include <string>
#include <thread>

#include "study_service.h"

namespace shelter {

/// cpp-httplib 0.11 listens with a backlog of 5: a burst of new connections beyond that has
/// its SYNs dropped and waits 1, 3, 7 ... s for the retransmit. This server widens it.
class WideBacklogServer : public httplib::Server {
 public:
  /// Re-listens on the bound socket with `backlog` (Linux updates a listening socket's backlog).
  bool widen_backlog(int backlog);
};

/// The HTTP server over one StudyService.
class ApiServer {
 public:
  /// Configures the server from the service's settings (nothing is bound yet).
  explicit ApiServer(StudyService& service);
  /// Stops listening and joins the listener.
  ~ApiServer();
  ApiServer(const ApiServer&) = delete;
  ApiServer& operator=(const ApiServer&) = delete;

  /// Binds host:port (port 0: any free port) and serves on a thread of its own; returns the
  /// bound port; throws std::runtime_error when the address cannot be bound.
  int start();
  /// Stops accepting and waits for requests in progress.
  void stop();

 private:
  StudyService& service_;
  WideBacklogServer server_;
  std::thread listener_;
};

}  // namespace shelter
