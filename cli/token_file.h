#pragma once
/// Reading a bearer token from a file (`serve --token-file`, `worker --token-file`).
#include <string>

namespace shelter::cli {

/// The file's text without surrounding white space; "" (with a message naming --token-file on
/// stderr) when it cannot be read or holds nothing.
std::string read_token(const std::string& file);

}  // namespace shelter::cli
