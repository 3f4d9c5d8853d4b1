#pragma once
/// \file Standard streams that are really there.

namespace fdem {

/// Opens /dev/null onto each of file descriptors 0, 1 and 2 that is closed
/// (`fdem run ... 2>&-`). Call it first in main(), before anything opens a
/// file: otherwise the first file opened would take the closed number, and
/// progress lines meant for stderr would land in sensors.csv.
void reopen_closed_standard_streams();

}  // namespace fdem
