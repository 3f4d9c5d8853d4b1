#include "fdem/solver/element_forces.hpp"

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

/// H and dF/dt of element k: [w1 - w0, w2 - w0] F0^{-1} for w = u, v.
/// Without velocity, dF/dt is left zero (no damping: nothing reads it).
template <bool with_velocity>
inline Kinematics kinematics(const ElementSet& s, std::size_t k, const double* u, const double* v) {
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

template <class Law, bool with_energy, bool with_damping>
ElementPass assemble(const ElementSet& s, const ElasticConstants& c, const double* u,
                     const double* v, double* f) {
  double energy = 0, power = 0;
  int inverted = 0;
  for (std::size_t colour = 0; colour < s.colour_count(); ++colour) {
    const long begin = long(s.colour_begin[colour]), end = long(s.colour_begin[colour + 1]);
#pragma omp parallel for simd schedule(static) if (end - begin >= kParallelMin) \
    reduction(+ : energy, power) reduction(| : inverted)
    for (long k = begin; k < end; ++k) {
      const Kinematics kin = kinematics<with_damping>(s, k, u, v);
      const double j = Law::jacobian(kin);
      inverted |= !(j > 0.0);
      double dd = 0;
      const Stress2 t = Law::template stress<with_damping>(kin, c, &dd);
      // Edge vectors d1 = x1 - x0, d2 = x2 - x0: current or reference.
      double d1x = s.e1x[k], d1y = s.e1y[k], d2x = s.e2x[k], d2y = s.e2y[k];
      if constexpr (Law::current_normals) {
        const int32_t i0 = 2 * s.n0[k], i1 = 2 * s.n1[k], i2 = 2 * s.n2[k];
        d1x += u[i1] - u[i0];
        d1y += u[i1 + 1] - u[i0 + 1];
        d2x += u[i2] - u[i0];
        d2y += u[i2 + 1] - u[i0 + 1];
      }
      // Length-weighted outward normals of the edges opposite nodes 1 and 2
      // of a CCW triangle: n1 = perp(x0 - x2) = (-d2y, d2x),
      // n2 = perp(x1 - x0) = (d1y, -d1x); n0 = -(n1 + n2).
      const double f1x = 0.5 * (t.xx * -d2y + t.xy * d2x);
      const double f1y = 0.5 * (t.xy * -d2y + t.yy * d2x);
      const double f2x = 0.5 * (t.xx * d1y - t.xy * d1x);
      const double f2y = 0.5 * (t.xy * d1y - t.yy * d1x);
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
        power += area * c.eta * dd;
      }
    }
  }
  return {energy, power, inverted != 0};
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
  for (std::size_t k = 0; k < s.size(); ++k) {
    double dd;
    const Stress2 t = Law::template stress<true>(kinematics<true>(s, k, u, v), c, &dd);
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
  for (std::size_t k = 0; k < elements.size(); ++k) {
    const Kinematics kin = kinematics<false>(elements, k, u, u);
    if (!(MunjizaLaw::jacobian(kin) > 0.0)) return long(k);
  }
  return -1;
}

}  // namespace fdem
