#pragma once
/// The web pages under `/`: files of one directory and nothing outside it. A request path
/// with a `..` or `.` segment (also when sent encoded, `%2e%2e`), a backslash or a NUL is
/// refused, and a file reached through a symlink must still lie inside the directory.
#include <httplib.h>

#include <filesystem>
#include <optional>
#include <string>

namespace shelter {

/// The file a decoded request path names inside `root` (a canonical directory): a regular
/// file, or a directory's index.html; nullopt when there is none or it lies outside `root`.
std::optional<std::filesystem::path> find_static_file(const std::filesystem::path& root,
                                                      const std::string& path);

/// Content type of a served file, by extension.
std::string static_content_type(const std::filesystem::path& file);

/// Answers a GET for a static file: the file, or a JSON 404.
void serve_static(const std::filesystem::path& root, const httplib::Request& req,
                  httplib::Response& res);

}  // namespace shelter
