#pragma once
/// \file SIGINT and SIGTERM: a first signal asks the run to stop cleanly, a
/// second one ends the process at once.

namespace fdem {

/// Installs the handlers of SIGINT and SIGTERM. The first signal only sets
/// a flag that the run loop polls after each step (it then writes a
/// checkpoint and its outputs and exits 130); a second signal calls
/// _exit(130) in the handler. Unblocks both, so that one sent while a
/// parent kept them blocked is not lost. Files stay valid either way: CSV rows reach
/// the kernel whole and every other file is replaced atomically.
void install_interrupt_handlers();

/// Gives SIGINT and SIGTERM their default action again (the process ends),
/// for commands that have no run loop to poll the flag: fdem mesh and
/// fdem report.
void restore_default_interrupt_handlers();

/// The signal that asked to stop (SIGINT or SIGTERM), 0 when none arrived.
int interrupt_signal();

}  // namespace fdem
