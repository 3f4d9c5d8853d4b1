#include "fdem/solver/leapfrog.hpp"

#include <numeric>

#include "fdem/core/mpi_world.hpp"
#include "fdem/core/parallel.hpp"
#include "fdem/solver/kick_drift.hpp"

namespace fdem {

Leapfrog::Leapfrog(std::size_t nodes, double mass_damping, const std::vector<int32_t>& prescribed,
                   bool avx512)
    : nodes_(long(nodes)),
      alpha_(mass_damping),
      avx512_(avx512),
      split_((long(nodes) + kNodeBlock - 1) / kNodeBlock),
      block_kinetic_(std::size_t(split_.units()), 0.0),
      block_damping_(mass_damping > 0 ? std::size_t(split_.units()) : 0, 0.0) {
  for (int32_t d : prescribed) prescribed_blocks_.push_back(d / 2 / kNodeBlock);
  prescribed_blocks_.erase(std::unique(prescribed_blocks_.begin(), prescribed_blocks_.end()),
                           prescribed_blocks_.end());
}

void Leapfrog::kick_and_drift(NodalState& s, const CornerForces& corners, double dt,
                              bool energy_step, ThreadTeam& team) {
  std::swap(s.v, s.v_prev);  // v_prev = v^{n-1/2}
  const double a = 0.5 * alpha_ * dt;
  KickDrift k;
  k.keep = (1.0 - a) / (1.0 + a);
  k.scale = dt / (1.0 + a);
  k.dt = dt;
  k.vp = s.v_prev.data();
  k.inv_mass = s.inv_mass.data();
  k.u = s.u.data();
  k.f = s.f.data();
  k.slots = corners.slots;
  k.v = s.v.data();
  k.u_next = s.u_next.data();
  const ElementSet& set = *corners.set;
  const auto kick_blocks = [&](long first, long last) {
    if (!energy_step) {
      kick_and_drift_nodes(set, k, first * kNodeBlock, block_end(last - 1), avx512_);
      return;
    }
    // On energy steps, each block's kinetic energy right after its kick,
    // while its velocities are in cache and on the threads.
    for (long b = first; b < last; ++b) {
      kick_and_drift_nodes(set, k, b * kNodeBlock, block_end(b), avx512_);
      block_kinetic_[std::size_t(b)] = block_kinetic(s, b * kNodeBlock, block_end(b));
    }
  };
  // Under a domain split, units are this rank's blocks, in runs of consecutive blocks.
  const auto kick_units = [&](long first, long last) {
    if (!domain_) return kick_blocks(first, last);
    for (long i = first; i < last;) {
      long j = i + 1;
      while (j < last && domain_->blocks[std::size_t(j)] == domain_->blocks[std::size_t(j - 1)] + 1) ++j;
      kick_blocks(domain_->blocks[std::size_t(i)], domain_->blocks[std::size_t(j - 1)] + 1);
      i = j;
    }
  };
  if (run_parallel(team, nodes_))
    split_.run(team, kick_units);
  else
    kick_units(0, split_.units());
}

void Leapfrog::set_domain(const DomainSplit* domain) {
  domain_ = domain;
  split_ = WorkSplit(domain ? long(domain->blocks.size()) : long(block_kinetic_.size()));
}

// Sum of m |v_bar|^2 / 2 over nodes [begin, end), v_bar the synchronised
// velocity (v^{n-1/2} + v^{n+1/2})/2: the kinetic energy at t^n, x and y
// in two sums so that two chains of additions run side by side.
double Leapfrog::block_kinetic(const NodalState& s, long begin, long end) {
  double kx = 0, ky = 0;
  for (long n = begin; n < end; ++n) {
    const double vx = 0.5 * (s.v[2 * n] + s.v_prev[2 * n]);
    const double vy = 0.5 * (s.v[2 * n + 1] + s.v_prev[2 * n + 1]);
    kx += 0.5 * s.mass[n] * vx * vx;
    ky += 0.5 * s.mass[n] * vy * vy;
  }
  return kx + ky;
}

double Leapfrog::sum_blocks(std::vector<double>& per_block) const {
  if (domain_) {
    for (long b = 0; b < long(per_block.size()); ++b)
      if (!domain_->owns_block(b)) per_block[std::size_t(b)] = 0;
    sum_over_ranks(per_block);
  }
  return std::accumulate(per_block.begin(), per_block.end(), 0.0);  // in block order
}

double Leapfrog::kinetic_energy(const NodalState& s) {
  for (long b : prescribed_blocks_)
    if (!domain_ || domain_->owns_block(b))
      block_kinetic_[std::size_t(b)] = block_kinetic(s, b * kNodeBlock, block_end(b));
  return sum_blocks(block_kinetic_);
}

void Leapfrog::block_damping_losses(const NodalState& s, double dt) {
  for (long b = 0; b < long(block_damping_.size()); ++b) {
    if (domain_ && !domain_->owns_block(b)) continue;
    double loss = 0;
    for (long d = 2 * b * kNodeBlock; d < 2 * block_end(b); ++d) {
      const double vbar = 0.5 * (s.v[std::size_t(d)] + s.v_prev[std::size_t(d)]);
      loss += alpha_ * s.mass[std::size_t(d / 2)] * vbar * vbar * dt;
    }
    block_damping_[std::size_t(b)] = loss;
  }
}

void Leapfrog::add_damping_loss(double& damping) const {
  if (block_damping_.empty()) return;
  damping += std::accumulate(block_damping_.begin(), block_damping_.end(), 0.0);
}

}  // namespace fdem
