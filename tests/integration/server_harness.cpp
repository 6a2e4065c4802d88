#include "server_harness.h"

#include <arpa/inet.h>
#include <fcntl.h>
#include <netinet/in.h>
#include <signal.h>
#include <spawn.h>
#include <sqlite3.h>
#include <sys/socket.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <fstream>
#include <regex>
#include <sstream>
#include <thread>

extern char** environ;

namespace shelter::test {

namespace fs = std::filesystem;
using nlohmann::json;

fs::path server_work_dir(const std::string& name) {
  const fs::path d =
      fs::temp_directory_path() / ("shelter_server_" + name + "_" + std::to_string(getpid()));
  fs::remove_all(d);
  fs::create_directories(d);
  return d;
}

ServerProcess::ServerProcess(const fs::path& db, const std::vector<std::string>& args,
                             const fs::path& log, const std::string& program)
    : log_(log) {
  std::vector<std::string> words = {program, "serve", "--db", db.string(), "--port", "0"};
  words.insert(words.end(), args.begin(), args.end());
  std::vector<char*> argv;
  for (auto& w : words) argv.push_back(w.data());
  argv.push_back(nullptr);
  const std::string log_file = log.string();
  posix_spawn_file_actions_t io;
  posix_spawn_file_actions_init(&io);
  posix_spawn_file_actions_addopen(&io, 1, log_file.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
  posix_spawn_file_actions_adddup2(&io, 1, 2);
  const int rc = posix_spawn(&pid_, words[0].c_str(), &io, nullptr, argv.data(), environ);
  posix_spawn_file_actions_destroy(&io);
  if (rc != 0) {
    pid_ = -1;
    return;
  }
  const std::regex listening(R"(listening on http://127\.0\.0\.1:(\d+))");
  const auto deadline = std::chrono::steady_clock::now() + std::chrono::seconds(30);
  while (std::chrono::steady_clock::now() < deadline) {
    std::smatch m;
    const std::string text = this->log();
    if (std::regex_search(text, m, listening)) {
      port_ = std::stoi(m[1].str());
      return;
    }
    int status = 0;
    if (waitpid(pid_, &status, WNOHANG) == pid_) {
      pid_ = -1;
      return;
    }
    std::this_thread::sleep_for(std::chrono::milliseconds(20));
  }
}

ServerProcess::~ServerProcess() {
  if (pid_ > 0) stop(SIGKILL);
}

httplib::Client ServerProcess::client() const {
  httplib::Client c("127.0.0.1", port_);
  c.set_connection_timeout(10, 0);
  c.set_read_timeout(30, 0);
  return c;
}

int ServerProcess::stop(int signal) {
  int status = 0;
  if (pid_ <= 0) return status;
  kill(pid_, signal);
  waitpid(pid_, &status, 0);
  pid_ = -1;
  return status;
}

std::string ServerProcess::log() const {
  std::ifstream in(log_);
  std::stringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

long long submit_study(httplib::Client& c, const json& spec) {
  const auto r = c.Post("/api/studies", spec.dump(), "application/json");
  if (!r || r->status != 201) return 0;
  return body_json(r).value("id", 0LL);
}

std::string count_trials(const fs::path& db, const std::string& where) {
  return query_scalar(db, "SELECT count(*) FROM trials WHERE " + where);
}

json body_json(const httplib::Result& r) {
  if (!r) return nullptr;
  return json::parse(r->body, nullptr, false);
}

int raw_get(int port, const std::string& target, std::string& body) {
  const int fd = socket(AF_INET, SOCK_STREAM, 0);
  sockaddr_in addr{};
  addr.sin_family = AF_INET;
  addr.sin_port = htons(static_cast<std::uint16_t>(port));
  addr.sin_addr.s_addr = htonl(INADDR_LOOPBACK);
  if (connect(fd, reinterpret_cast<sockaddr*>(&addr), sizeof(addr)) != 0) {
    close(fd);
    return -1;
  }
  const std::string request =
      "GET " + target + " HTTP/1.1\r\nHost: 127.0.0.1\r\nConnection: close\r\n\r\n";
  if (write(fd, request.data(), request.size()) != static_cast<ssize_t>(request.size())) {
    close(fd);
    return -1;
  }
  std::string reply;
  char buf[4096];
  for (ssize_t n; (n = read(fd, buf, sizeof(buf))) > 0;) reply.append(buf, static_cast<size_t>(n));
  close(fd);
  const auto split = reply.find("\r\n\r\n");
  body = split == std::string::npos ? "" : reply.substr(split + 4);
  if (reply.compare(0, 9, "HTTP/1.1 ") != 0 || reply.size() < 12) return -1;
  return std::stoi(reply.substr(9, 3));
}

json wait_for_status(httplib::Client& c, long long id, const std::string& status,
                     double timeout_s) {
  const auto deadline = std::chrono::steady_clock::now() + std::chrono::duration<double>(timeout_s);
  json doc;
  do {
    doc = body_json(c.Get("/api/studies/" + std::to_string(id)));
    if (doc.is_object() && doc.value("status", "") == status) return doc;
    std::this_thread::sleep_for(std::chrono::milliseconds(50));
  } while (std::chrono::steady_clock::now() < deadline);
  return doc;
}

int open_descriptors(pid_t pid, const fs::path& file) {
  std::error_code ec;
  const fs::path target = fs::canonical(file, ec);
  int n = 0;
  for (const auto& fd : fs::directory_iterator("/proc/" + std::to_string(pid) + "/fd", ec))
    if (fs::read_symlink(fd.path(), ec) == target) ++n;
  return n;
}

std::string store_fingerprint(const fs::path& db) {
  std::string out;
  for (const char* sql :
       {"SELECT id, spec_hash FROM studies ORDER BY id",
        "SELECT id, study_id, number, status, attempts, reason FROM trials ORDER BY id",
        "SELECT trial_id, name, value FROM metrics ORDER BY trial_id, name",
        "SELECT trial_id, row_count FROM series ORDER BY trial_id"})
    for (const auto& row : query_rows(db, sql)) {
      for (const auto& cell : row) out += cell + "|";
      out += "\n";
    }
  return out;
}

}  // namespace shelter::test
