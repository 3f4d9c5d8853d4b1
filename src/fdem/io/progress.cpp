#include "fdem/io/progress.hpp"

#include <cstdio>

namespace fdem {

Progress::Progress(std::size_t total_steps, double dt, bool enabled, std::size_t first_step)
    : total_(total_steps),
      first_(first_step),
      dt_(dt),
      enabled_(enabled),
      start_(Clock::now()),
      last_(start_) {}

void Progress::update(std::size_t done) {
  if (!enabled_ || (done & 255) != 0) return;
  const auto now = Clock::now();
  if (now - last_ < std::chrono::milliseconds(500)) return;
  last_ = now;
  const double elapsed = std::chrono::duration<double>(now - start_).count();
  const double fraction = total_ ? double(done) / double(total_) : 1.0;
  // The rate of this process's steps: a resumed run did the first ones earlier.
  const double eta =
      done > first_ ? elapsed * double(total_ - done) / double(done - first_) : 0.0;
  std::fprintf(stderr, "\rt = %.4e s of %.4e s (%5.1f%%)  ETA %.0f s   ", double(done) * dt_,
               double(total_) * dt_, 100.0 * fraction, eta);
  std::fflush(stderr);
  drawn_ = true;
}

void Progress::finish() {
  if (drawn_) std::fputc('\n', stderr);
  drawn_ = false;
}

}  // namespace fdem
