#pragma once
/// Who holds a trial's lease: "host:pid", and whether that process is still alive.
#include <string>

namespace shelter {

/// "host:pid" of this process.
std::string this_lease_owner();

/// False only when `owner` is a process on this host that no longer exists; a process on
/// another host is presumed alive (its lease expiry decides).
bool lease_owner_alive(const std::string& owner);

}  // namespace shelter
