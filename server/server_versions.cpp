#include "server_versions.h"

#include <httplib.h>

namespace shelter {

std::string server_library_version() {
  return std::string("cpp-httplib ") + CPPHTTPLIB_VERSION;
}

}  // namespace shelter
