#include "api_server.h"

#include <sys/socket.h>

#include <filesystem>
#include <stdexcept>

#include "api_error.h"
#include "api_routes.h"

namespace shelter {

namespace {

const char* status_text(int status) {
  switch (status) {
    case 400:
      return "bad request";
    case 404:
      return "not found";
    case 405:
      return "method not allowed";
    case 413:
      return "request body over the limit";
    case 414:
      return "request URI too long";
    default:
      return "request refused";
  }
}

std::filesystem::path web_root(const std::string& dir) {
  std::error_code ec;
  const auto root = std::filesystem::canonical(dir, ec);
  return ec ? std::filesystem::path() : root;
}

}  // namespace

bool WideBacklogServer::widen_backlog(int backlog) {
  return ::listen(svr_sock_, backlog) == 0;
}

ApiServer::ApiServer(StudyService& service) : service_(service) {
  const ServerConfig& c = service.config();
  const std::size_t threads = static_cast<std::size_t>(std::max(1, c.http_threads));
  server_.new_task_queue = [threads] { return new httplib::ThreadPool(threads); };
  server_.set_read_timeout(c.io_timeout_s, 0);
  server_.set_write_timeout(c.io_timeout_s, 0);
  server_.set_keep_alive_timeout(2);
  // A worker's posted result carries the whole series: the larger limit is the library's, and
  // api_routes holds every other body to max_body.
  server_.set_payload_max_length(c.remote_slots > 0 ? std::max(c.max_body, c.max_result_body)
                                                    : c.max_body);
  const std::size_t max_body = c.max_body;
  // Replies the library makes itself (413, unmatched paths) get the same JSON shape.
  server_.set_error_handler(httplib::Server::HandlerWithResponse(
      [max_body](const httplib::Request&, httplib::Response& res) {
        if (!res.body.empty()) return httplib::Server::HandlerResponse::Unhandled;
        std::string error = status_text(res.status);
        if (res.status == 413) error += " of " + std::to_string(max_body) + " bytes";
        res.set_content(error_json(error).dump(), "application/json");
        return httplib::Server::HandlerResponse::Handled;
      }));
  add_routes(server_, service_, web_root(c.web_dir));
}

ApiServer::~ApiServer() {
  stop();
}

int ApiServer::start() {
  const ServerConfig& c = service_.config();
  const int port = c.port == 0 ? server_.bind_to_any_port(c.host)
                               : (server_.bind_to_port(c.host, c.port) ? c.port : -1);
  if (port <= 0) throw std::runtime_error("cannot bind " + c.host + ":" + std::to_string(c.port));
  if (!server_.widen_backlog(SOMAXCONN))
    throw std::runtime_error("cannot listen on " + c.host + ":" + std::to_string(port));
  listener_ = std::thread([this] { server_.listen_after_bind(); });
  return port;
}

void ApiServer::stop() {
  server_.stop();
  if (listener_.joinable()) listener_.join();
}

}  // namespace shelter
