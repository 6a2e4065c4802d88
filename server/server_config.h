#pragma once
/// Settings of one `shelter serve` process.
#include <cstddef>
#include <functional>
#include <memory>
#include <string>

#include "search/design_evaluator.h"
#include "store/lease_terms.h"

namespace shelter {

/// Everything the server is told at start; defaults are those of `shelter serve`.
struct ServerConfig {
  std::string db;                  ///< the SQLite store this process owns
  std::string host = "127.0.0.1";  ///< address to bind (loopback unless told otherwise)
  int port = 8080;                 ///< TCP port; 0 = any free port
  int workers = 1;                 ///< studies run at once (one worker thread each)
  int threads_per_trial = 1;       ///< OpenMP threads of each trial
  int http_threads = 8;            ///< HTTP request threads (the httplib task queue)
  std::string token;               ///< bearer token for mutating requests ("" = none)
  std::size_t max_queue = 16;      ///< studies that may wait for a worker
  std::size_t max_body = 1 << 20;  ///< largest request body (bytes)
  double max_cost = 2.0e10;        ///< largest estimated trial cost (particles x steps)
  double max_particles = 5.0e6;    ///< largest estimated particle count of a trial
  double max_seconds = 0;          ///< largest predicted wall time of a trial (s; 0 = no cap)
  LeaseTerms lease;                ///< a running trial's lease, and the grace at stop
  int io_timeout_s = 10;           ///< socket read and write timeouts
  int remote_slots = 0;  ///< trials of each sweep out with `shelter worker`s at once (0 = none:
                         ///< trials run on this process's threads)
  std::size_t max_result_body = std::size_t{256} << 20;  ///< largest worker result (bytes)
  std::string scenes_dir;                                ///< where preset scenes are
  std::string web_dir;                                   ///< the static pages served at /
  /// Optional: wraps each optimisation's simulation evaluator (a test double's seam; the
  /// `shelter serve` program leaves it empty).
  std::function<std::unique_ptr<DesignEvaluator>(DesignEvaluator&)> wrap_evaluator;
};

}  // namespace shelter
