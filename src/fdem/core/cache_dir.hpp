#pragma once
/// \file fdem's cache folder, the one place outside an output folder that
/// fdem writes to (docs/output-folders.md).
#include <string>

namespace fdem {

/// $XDG_CACHE_HOME/fdem, else $HOME/.cache/fdem; "" when neither is set.
/// It holds meshes/ (the mesh cache) and matplotlib/ (fdem report's
/// matplotlib configuration and font cache).
std::string fdem_cache_dir();

}  // namespace fdem
