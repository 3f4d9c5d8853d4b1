#include "fdem/core/cache_dir.hpp"

#include <cstdlib>

namespace fdem {

std::string fdem_cache_dir() {
  if (const char* xdg = std::getenv("XDG_CACHE_HOME"); xdg && *xdg)
    return std::string(xdg) + "/fdem";
  if (const char* home = std::getenv("HOME"); home && *home)
    return std::string(home) + "/.cache/fdem";
  return "";
}

}  // namespace fdem
