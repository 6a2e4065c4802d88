#include "store/lease_owner.h"

#include <signal.h>
#include <unistd.h>

#include <cerrno>
#include <string>

namespace shelter {

namespace {

std::string host_name() {
  char buf[256] = {};
  if (gethostname(buf, sizeof(buf) - 1) != 0) return "localhost";
  return buf;
}

}  // namespace

std::string this_lease_owner() {
  return host_name() + ":" + std::to_string(getpid());
}

bool lease_owner_alive(const std::string& owner) {
  const auto colon = owner.rfind(':');
  if (colon == std::string::npos || owner.substr(0, colon) != host_name()) return true;
  long pid = 0;
  try {
    pid = std::stol(owner.substr(colon + 1));
  } catch (const std::exception&) {
    return true;
  }
  if (pid <= 0) return true;
  return !(kill(static_cast<pid_t>(pid), 0) != 0 && errno == ESRCH);
}

}  // namespace shelter
