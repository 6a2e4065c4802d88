#include "token_file.h"

#include <cstdio>
#include <fstream>
#include <sstream>

namespace shelter::cli {

std::string read_token(const std::string& file) {
  std::ifstream in(file);
  std::stringstream ss;
  ss << in.rdbuf();
  std::string t = ss.str();
  const auto b = t.find_first_not_of(" \t\r\n"), e = t.find_last_not_of(" \t\r\n");
  t = b == std::string::npos ? "" : t.substr(b, e - b + 1);
  if (!in || t.empty())
    std::fprintf(stderr, "error: --token-file %s: cannot read a token from it\n", file.c_str());
  return t;
}

}  // namespace shelter::cli
