#pragma once
/// \file Writing a whole buffer to a file descriptor.
#include <string>
#include <string_view>

namespace fdem {

/// Writes all of `data` to `fd`, retrying short writes and EINTR. Returns
/// an empty string on success, else the system's reason (ENOSPC: "No space
/// left on device").
std::string write_all(int fd, std::string_view data);

}  // namespace fdem
