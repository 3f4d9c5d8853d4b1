#include "fdem/solver/element_forces.hpp"

#include <omp.h>

#include <algorithm>
#include <cmath>

#include "fdem/material/element_laws.hpp"

namespace fdem {

LawKind law_kind(const std::string& key) {
  return key == "linear" ? LawKind::linear : LawKind::munjiza;
}

namespace {

/// Loops shorter than this run on one thread: below it a parallel region's
/// start-up and barrier cost more than the work.
constexpr long kParallelMin = 1024;

/// The element arrays as restrict-qualified pointers: in the hot loop the
/// forces never alias the displacements or the element data, and saying so
/// lets the compiler schedule the next element's loads past this one's
/// stores.
struct ElementView {
  const int32_t* __restrict n0;
  const int32_t* __restrict n1;
  const int32_t* __restrict n2;
  const double* __restrict g00;
  const double* __restrict g01;
  const double* __restrict g10;
  const double* __restrict g11;
  const double* __restrict area0;

  explicit ElementView(const ElementSet& s)
      : n0(s.n0.data()), n1(s.n1.data()), n2(s.n2.data()), g00(s.g00.data()),
        g01(s.g01.data()), g10(s.g10.data()), g11(s.g11.data()), area0(s.area0.data()) {}
};

/// H and dF/dt of element k: [w1 - w0, w2 - w0] F0^{-1} for w = u, v.
/// Without velocity, dF/dt is left zero (no damping: nothing reads it).
template <bool with_velocity>
inline Kinematics kinematics(const ElementView& s, long k, const double* __restrict u,
                             const double* __restrict v) {
  const int32_t i0 = 2 * s.n0[k], i1 = 2 * s.n1[k], i2 = 2 * s.n2[k];
  const double g00 = s.g00[k], g01 = s.g01[k], g10 = s.g10[k], g11 = s.g11[k];
  const double a1x = u[i1] - u[i0], a1y = u[i1 + 1] - u[i0 + 1];
  const double a2x = u[i2] - u[i0], a2y = u[i2 + 1] - u[i0 + 1];
  Kinematics kin{a1x * g00 + a2x * g10, a1x * g01 + a2x * g11, a1y * g00 + a2y * g10,
                 a1y * g01 + a2y * g11, 0.0, 0.0, 0.0, 0.0};
  if constexpr (with_velocity) {
    const double b1x = v[i1] - v[i0], b1y = v[i1 + 1] - v[i0 + 1];
    const double b2x = v[i2] - v[i0], b2y = v[i2 + 1] - v[i0 + 1];
    kin.d00 = b1x * g00 + b2x * g10;
    kin.d01 = b1x * g01 + b2x * g11;
    kin.d10 = b1y * g00 + b2y * g10;
    kin.d11 = b1y * g01 + b2y * g11;
  }
  return kin;
}

/// Sums that a pass over elements reports.
struct PassSums {
  double energy = 0, power = 0;
  int inverted = 0;
};

/// Forces of elements [begin, end) of one colour, added to f. A plain
/// function with restrict pointers, so that the compiler keeps the hot loop
/// tight whether it runs on one thread or inside a parallel region.
template <class Law, bool with_energy, bool with_damping>
void element_range(const ElementView& s, long begin, long end, const ElasticConstants& c,
                   const double* __restrict u, const double* __restrict v,
                   double* __restrict f, PassSums& sums) {
  double energy = 0, power = 0;
  int inverted = 0;
  for (long k = begin; k < end; ++k) {
    const Kinematics kin = kinematics<with_damping>(s, k, u, v);
    const double j = Law::jacobian(kin);
    inverted |= !(j > 0.0);
    const Stress2 t = Law::template stress<with_damping>(kin, c);
    // Length-weighted outward normals of the edges opposite nodes 1 and 2.
    // In the reference configuration N1 = -2 A0 (g00, g01) and
    // N2 = -2 A0 (g10, g11): the rows of F0^{-1} = adj(F0) / (2 A0) are
    // the rotated edges. Nanson's formula carries them to the current
    // configuration, n = cof(F) N with cof(F) = J F^{-T} = [[F11, -F10],
    // [-F01, F00]], F = I + H; no reference edges need storing.
    // f_a = (1/2) T n_a, and n0 = -(n1 + n2) so f0 = -(f1 + f2).
    double m1x = s.g00[k], m1y = s.g01[k], m2x = s.g10[k], m2y = s.g11[k];
    if constexpr (Law::current_normals) {
      const double c00 = 1.0 + kin.h11, c01 = -kin.h10, c10 = -kin.h01, c11 = 1.0 + kin.h00;
      const double r1x = c00 * m1x + c01 * m1y, r1y = c10 * m1x + c11 * m1y;
      const double r2x = c00 * m2x + c01 * m2y, r2y = c10 * m2x + c11 * m2y;
      m1x = r1x, m1y = r1y, m2x = r2x, m2y = r2y;
    }
    const double a = -s.area0[k];
    const double f1x = a * (t.xx * m1x + t.xy * m1y), f1y = a * (t.xy * m1x + t.yy * m1y);
    const double f2x = a * (t.xx * m2x + t.xy * m2y), f2y = a * (t.xy * m2x + t.yy * m2y);
    const int32_t i0 = 2 * s.n0[k], i1 = 2 * s.n1[k], i2 = 2 * s.n2[k];
    f[i0] -= f1x + f2x;
    f[i0 + 1] -= f1y + f2y;
    f[i1] += f1x;
    f[i1 + 1] += f1y;
    f[i2] += f2x;
    f[i2 + 1] += f2y;
    if constexpr (with_energy) energy += s.area0[k] * Law::energy_density(kin, c);
    if constexpr (with_damping) {
      // Viscous power of the eta D stress over the element's current area.
      const double area = Law::current_normals ? s.area0[k] * j : s.area0[k];
      power += area * c.eta * t.dd;
    }
  }
  sums.energy += energy;
  sums.power += power;
  sums.inverted |= inverted;
}

template <class Law, bool with_energy, bool with_damping>
ElementPass assemble(const ElementSet& set, const ElasticConstants& c, const double* u,
                     const double* v, double* f) {
  const ElementView s(set);
  PassSums total;
  for (std::size_t colour = 0; colour < set.colour_count(); ++colour) {
    const long begin = long(set.colour_begin[colour]), end = long(set.colour_begin[colour + 1]);
    if (end - begin < kParallelMin || omp_get_max_threads() == 1) {
      element_range<Law, with_energy, with_damping>(s, begin, end, c, u, v, f, total);
      continue;
    }
    double energy = 0, power = 0;
    int inverted = 0;
#pragma omp parallel reduction(+ : energy, power) reduction(| : inverted)
    {
      // Static split of the colour: no two elements share a node, so the
      // threads' scatters never meet.
      const long threads = omp_get_num_threads(), me = omp_get_thread_num();
      const long chunk = (end - begin + threads - 1) / threads;
      const long first = std::min(end, begin + me * chunk);
      PassSums mine;
      element_range<Law, with_energy, with_damping>(s, first, std::min(end, first + chunk), c, u,
                                                    v, f, mine);
      energy += mine.energy;
      power += mine.power;
      inverted |= mine.inverted;
    }
    total.energy += energy;
    total.power += power;
    total.inverted |= inverted;
  }
  return {total.energy, total.power, total.inverted != 0};
}

template <class Law>
ElementPass assemble_law(const ElementSet& s, const ElasticConstants& c, const double* u,
                         const double* v, double* f, bool with_energy) {
  const bool damping = c.eta > 0;
  if (with_energy)
    return damping ? assemble<Law, true, true>(s, c, u, v, f)
                   : assemble<Law, true, false>(s, c, u, v, f);
  return damping ? assemble<Law, false, true>(s, c, u, v, f)
                 : assemble<Law, false, false>(s, c, u, v, f);
}

template <class Law>
void stresses_law(const ElementSet& s, const ElasticConstants& c, const double* u, const double* v,
                  std::vector<double>& out) {
  out.assign(3 * s.size(), 0.0);
  const ElementView view(s);
  for (long k = 0; k < long(s.size()); ++k) {
    const Stress2 t = Law::template stress<true>(kinematics<true>(view, k, u, v), c);
    const std::size_t e = 3 * std::size_t(s.mesh_index[k]);
    out[e] = t.xx;
    out[e + 1] = t.yy;
    out[e + 2] = t.xy;
  }
}

}  // namespace

ElementPass add_element_forces(LawKind law, const ElementSet& elements,
                               const ElasticConstants& constants, const double* u,
                               const double* v, double* f, bool with_energy) {
  return law == LawKind::linear
             ? assemble_law<LinearLaw>(elements, constants, u, v, f, with_energy)
             : assemble_law<MunjizaLaw>(elements, constants, u, v, f, with_energy);
}

void element_stresses(LawKind law, const ElementSet& elements, const ElasticConstants& constants,
                      const double* u, const double* v, std::vector<double>& stress) {
  if (law == LawKind::linear)
    stresses_law<LinearLaw>(elements, constants, u, v, stress);
  else
    stresses_law<MunjizaLaw>(elements, constants, u, v, stress);
}

long first_inverted_element(const ElementSet& elements, const double* u) {
  const ElementView view(elements);
  for (long k = 0; k < long(elements.size()); ++k) {
    const Kinematics kin = kinematics<false>(view, k, u, u);
    if (!(MunjizaLaw::jacobian(kin) > 0.0)) return k;
  }
  return -1;
}

}  // namespace fdem
