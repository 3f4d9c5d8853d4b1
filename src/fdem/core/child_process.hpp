#pragma once
/// \file Work that may crash, done in a child process: Gmsh 4.8's MSH
/// readers crash on some malformed files (tests/fuzz/gmsh_crashes), and the
/// child takes the crash so that fdem can refuse the file with exit 2.
#include <string>

#include "fdem/core/function_ref.hpp"

namespace fdem {

/// Calls `work` in a child process and returns how the child ended: "" when
/// `work` returned (or threw: the child exits 0 either way), or when no
/// child could be forked; else what ended it, a signal's name ("Segmentation
/// fault") or, under a sanitizer, which catches the signal and exits, "exit
/// status N". The child takes the default action of SIGINT and SIGTERM, dies
/// with fdem (PR_SET_PDEATHSIG, also when fdem is killed) and leaves by
/// _exit, flushing none of fdem's buffers. While fdem waits, a SIGINT or
/// SIGTERM kills the child and ends fdem with exit 130 (set_interrupt_child,
/// interrupt.hpp). `work` must not use OpenMP, whose threads the child lacks.
std::string crash_in_child(FunctionRef<void()> work);

}  // namespace fdem
