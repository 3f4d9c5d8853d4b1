#pragma once
/// \file `fdem report`: PNG figures and an index.html for a run or a sweep
/// folder (SPEC 3.1), drawn by fdem_report.py with matplotlib.
#include <string>

namespace fdem {

/// The Python the report runs with: Debian's, which has python3-numpy and
/// python3-matplotlib (a python3 found on PATH may lack them).
inline constexpr const char* report_python = "/usr/bin/python3";

/// Runs `report_python -B fdem_report.py [--jobs J] output_dir` (J > 0:
/// figures drawn by J processes; 0: as many as the machine has cores). The script is looked up
/// in the source tree fdem was built from (FDEM_REPORT_SCRIPT), then beside
/// the running executable, where the build copies it.
/// It writes `output_dir/index.html` and `output_dir/figures/*.png` (see
/// the script's docstring for the figures). Returns the script's exit
/// status: 0, also when optional files were missing (the script says what
/// it left out); 2 when `output_dir` is neither a run nor a sweep folder,
/// when one of its files is not what fdem writes (the message names the
/// file and line) or numpy/matplotlib are missing (the message says what to
/// install); 4 when a figure cannot be written; 1 for an error inside the
/// script, or when Python is killed by a signal.
/// Throws InputError when `output_dir` is not a folder, Python or the
/// script cannot be found, or a run or a sweep is writing `output_dir` or
/// a run folder directly in it (the report holds their locks, FolderLock,
/// while it draws); OutputError when one of the report's outputs there is
/// a symbolic link (refuse_unsafe_report_outputs).
int write_report(const std::string& output_dir, int jobs = 0);

}  // namespace fdem
