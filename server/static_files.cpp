#include "static_files.h"

#include <fstream>
#include <map>
#include <sstream>

#include "api_error.h"

namespace shelter {

namespace fs = std::filesystem;

namespace {

bool inside(const fs::path& root, const fs::path& file) {
  auto r = root.begin(), f = file.begin();
  for (; r != root.end(); ++r, ++f)
    if (f == file.end() || *r != *f) return false;
  return true;
}

}  // namespace

std::optional<fs::path> find_static_file(const fs::path& root, const std::string& path) {
  if (path.empty() || path[0] != '/' || path.find('\0') != std::string::npos ||
      path.find('\\') != std::string::npos)
    return std::nullopt;
  fs::path candidate = root;
  std::stringstream segments(path.substr(1));
  for (std::string seg; std::getline(segments, seg, '/');) {
    if (seg.empty()) continue;
    if (seg == "." || seg == "..") return std::nullopt;
    candidate /= seg;
  }
  std::error_code ec;
  if (fs::is_directory(candidate, ec)) candidate /= "index.html";
  const fs::path real = fs::canonical(candidate, ec);  // follows every symlink
  if (ec || !inside(root, real) || !fs::is_regular_file(real, ec)) return std::nullopt;
  return real;
}

std::string static_content_type(const fs::path& file) {
  static const std::map<std::string, std::string> types = {
      {".html", "text/html; charset=utf-8"},
      {".js", "text/javascript; charset=utf-8"},
      {".css", "text/css; charset=utf-8"},
      {".json", "application/json"},
      {".svg", "image/svg+xml"},
      {".png", "image/png"},
      {".ico", "image/x-icon"},
      {".txt", "text/plain; charset=utf-8"},
      {".map", "application/json"}};
  const auto it = types.find(file.extension().string());
  return it == types.end() ? "application/octet-stream" : it->second;
}

void serve_static(const fs::path& root, const httplib::Request& req, httplib::Response& res) {
  const auto file = find_static_file(root, req.path);
  std::ifstream in;
  if (file) in.open(*file, std::ios::binary);
  if (!file || !in) {
    reply_error(res, ApiError(404, "no such page"));
    return;
  }
  std::ostringstream body;
  body << in.rdbuf();
  res.status = 200;
  std::string type = static_content_type(*file);
  // cpp-httplib compresses text/* and application/javascript at brotli's highest quality when
  // the browser accepts it: 30 s for the 4.8 MB plotly bundle. A large script goes under the
  // equivalent JavaScript type application/x-javascript, which it leaves as it is.
  constexpr std::size_t kCompressedAtMost = 256 * 1024;
  if (body.tellp() > static_cast<std::streamoff>(kCompressedAtMost) &&
      type.rfind("text/javascript", 0) == 0)
    type = "application/x-javascript; charset=utf-8";
  res.set_content(body.str(), type);
}

}  // namespace shelter
