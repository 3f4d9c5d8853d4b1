#include "fdem/solver/element_forces.hpp"

#include <omp.h>

#include <algorithm>
#include <cmath>
#include <cstring>

#include "fdem/material/element_laws.hpp"

namespace fdem {

LawKind law_kind(const std::string& key) {
  return key == "linear" ? LawKind::linear : LawKind::munjiza;
}

namespace {

/// Meshes smaller than this run on one thread: below it the parallel
/// region's start-up and barriers cost more than the work.
constexpr long kParallelMin = 4096;

/// Four doubles, one element per lane (GCC vector extension: compiles to
/// AVX where enabled, to pairs of SSE2 operations otherwise). The laws are
/// written once, for double and for this type alike.
using Lanes = double __attribute__((vector_size(32)));
constexpr long kLanes = 4;

template <class T>
constexpr long lanes_of = std::is_same_v<T, double> ? 1 : kLanes;

template <class T>
inline void set_lane(T& x, long l, double value) {
  if constexpr (std::is_same_v<T, double>)
    x = value;
  else
    x[l] = value;
}

template <class T>
inline double get_lane(const T& x, long l) {
  if constexpr (std::is_same_v<T, double>)
    return x;
  else
    return x[l];
}

/// `lanes_of<T>` consecutive doubles from p.
template <class T>
inline T load(const double* p) {
  T x;
  std::memcpy(&x, p, sizeof(T));
  return x;
}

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

/// Node dof indices of elements k .. k + lanes - 1.
template <class T>
struct Corners {
  int32_t i0[lanes_of<T>], i1[lanes_of<T>], i2[lanes_of<T>];
};

/// H and dF/dt of elements k.. (one per lane): [w1 - w0, w2 - w0] F0^{-1}
/// for w = u, v. Without velocity, dF/dt is left zero (nothing reads it).
template <bool with_velocity, class T>
inline KinematicsOf<T> kinematics(const ElementView& s, long k, const Corners<T>& c,
                                  const double* __restrict u, const double* __restrict v) {
  T a1x, a1y, a2x, a2y, b1x{}, b1y{}, b2x{}, b2y{};
  for (long l = 0; l < lanes_of<T>; ++l) {
    const int32_t i0 = c.i0[l], i1 = c.i1[l], i2 = c.i2[l];
    set_lane(a1x, l, u[i1] - u[i0]);
    set_lane(a1y, l, u[i1 + 1] - u[i0 + 1]);
    set_lane(a2x, l, u[i2] - u[i0]);
    set_lane(a2y, l, u[i2 + 1] - u[i0 + 1]);
    if constexpr (with_velocity) {
      set_lane(b1x, l, v[i1] - v[i0]);
      set_lane(b1y, l, v[i1 + 1] - v[i0 + 1]);
      set_lane(b2x, l, v[i2] - v[i0]);
      set_lane(b2y, l, v[i2 + 1] - v[i0 + 1]);
    }
  }
  const T g00 = load<T>(s.g00 + k), g01 = load<T>(s.g01 + k);
  const T g10 = load<T>(s.g10 + k), g11 = load<T>(s.g11 + k);
  KinematicsOf<T> kin{a1x * g00 + a2x * g10, a1x * g01 + a2x * g11, a1y * g00 + a2y * g10,
                      a1y * g01 + a2y * g11, T{}, T{}, T{}, T{}};
  if constexpr (with_velocity) {
    kin.d00 = b1x * g00 + b2x * g10;
    kin.d01 = b1x * g01 + b2x * g11;
    kin.d10 = b1y * g00 + b2y * g10;
    kin.d11 = b1y * g01 + b2y * g11;
  }
  return kin;
}

template <class T>
inline Corners<T> corners(const ElementView& s, long k) {
  Corners<T> c;
  for (long l = 0; l < lanes_of<T>; ++l) {
    c.i0[l] = 2 * s.n0[k + l];
    c.i1[l] = 2 * s.n1[k + l];
    c.i2[l] = 2 * s.n2[k + l];
  }
  return c;
}

/// Sums that a pass over elements reports.
struct PassSums {
  double power = 0;
  int inverted = 0;
};

/// Forces of elements k .. k + lanes - 1, added to f.
template <class Law, bool with_damping, class T>
inline void element_forces(const ElementView& s, long k, const ElasticConstants& c,
                           const double* __restrict u, const double* __restrict v,
                           double* __restrict f, PassSums& sums) {
  const Corners<T> at = corners<T>(s, k);
  const KinematicsOf<T> kin = kinematics<with_damping>(s, k, at, u, v);
  const T j = Law::jacobian(kin);
  const StressOf<T> t = Law::template stress<with_damping>(kin, c);
  const T g00 = load<T>(s.g00 + k), g01 = load<T>(s.g01 + k);
  const T g10 = load<T>(s.g10 + k), g11 = load<T>(s.g11 + k);
  const T area = load<T>(s.area0 + k);
  // Length-weighted outward normals of the edges opposite nodes 1 and 2.
  // In the reference configuration N1 = -2 A0 (g00, g01) and
  // N2 = -2 A0 (g10, g11): the rows of F0^{-1} = adj(F0) / (2 A0) are the
  // rotated edges. Nanson's formula carries them to the current
  // configuration, n = cof(F) N with cof(F) = J F^{-T} = [[F11, -F10],
  // [-F01, F00]], F = I + H; no reference edges need storing.
  // f_a = (1/2) T n_a, and n0 = -(n1 + n2) so f0 = -(f1 + f2).
  T m1x = g00, m1y = g01, m2x = g10, m2y = g11;
  if constexpr (Law::current_normals) {
    const T c00 = 1.0 + kin.h11, c01 = -kin.h10, c10 = -kin.h01, c11 = 1.0 + kin.h00;
    m1x = c00 * g00 + c01 * g01;
    m1y = c10 * g00 + c11 * g01;
    m2x = c00 * g10 + c01 * g11;
    m2y = c10 * g10 + c11 * g11;
  }
  const T a = -area;
  const T f1x = a * (t.xx * m1x + t.xy * m1y), f1y = a * (t.xy * m1x + t.yy * m1y);
  const T f2x = a * (t.xx * m2x + t.xy * m2y), f2y = a * (t.xy * m2x + t.yy * m2y);
  T power{};
  if constexpr (with_damping) {
    // Viscous power of the eta D stress over the element's current area.
    power = (Law::current_normals ? area * j : area) * c.eta * t.dd;
  }
  for (long l = 0; l < lanes_of<T>; ++l) {
    const int32_t i0 = at.i0[l], i1 = at.i1[l], i2 = at.i2[l];
    f[i0] -= get_lane(f1x, l) + get_lane(f2x, l);
    f[i0 + 1] -= get_lane(f1y, l) + get_lane(f2y, l);
    f[i1] += get_lane(f1x, l);
    f[i1 + 1] += get_lane(f1y, l);
    f[i2] += get_lane(f2x, l);
    f[i2 + 1] += get_lane(f2y, l);
    sums.inverted |= !(get_lane(j, l) > 0.0);
    if constexpr (with_damping) sums.power += get_lane(power, l);
  }
}

/// Elements [begin, end) of one colour: groups of four in SIMD lanes, the
/// rest one by one. Which elements share a group depends only on `begin`,
/// which the caller keeps a multiple of four from the colour's start, so
/// the arithmetic is the same for any thread count.
template <class Law, bool with_damping>
void element_range(const ElementView& s, long begin, long end, const ElasticConstants& c,
                   const double* __restrict u, const double* __restrict v,
                   double* __restrict f, PassSums& sums) {
  long k = begin;
  for (; k + kLanes <= end; k += kLanes)
    element_forces<Law, with_damping, Lanes>(s, k, c, u, v, f, sums);
  for (; k < end; ++k) element_forces<Law, with_damping, double>(s, k, c, u, v, f, sums);
}

template <class Law, bool with_damping>
ElementPass assemble(const ElementSet& set, const ElasticConstants& c, const double* u,
                     const double* v, double* f) {
  const ElementView s(set);
  const bool parallel = omp_get_max_threads() > 1 && long(set.size()) >= kParallelMin;
  double power = 0;
  int inverted = 0;
  // One parallel region for the whole pass and a barrier between colours:
  // cheaper than a region per colour.
#pragma omp parallel if (parallel) reduction(+ : power) reduction(| : inverted)
  {
    const long threads = omp_get_num_threads(), me = omp_get_thread_num();
    PassSums mine;
    for (std::size_t colour = 0; colour < set.colour_count(); ++colour) {
      const long begin = long(set.colour_begin[colour]);
      const long end = long(set.colour_begin[colour + 1]);
      // Static split of the colour in multiples of four elements: no two
      // elements of a colour share a node, so the threads never meet, and
      // the groups of four start at the same elements for any thread count.
      const long groups = (end - begin + kLanes - 1) / kLanes;
      const long chunk = kLanes * ((groups + threads - 1) / threads);
      const long first = std::min(end, begin + me * chunk);
      element_range<Law, with_damping>(s, first, std::min(end, first + chunk), c, u, v, f, mine);
#pragma omp barrier
    }
    power += mine.power;
    inverted |= mine.inverted;
  }
  return {0.0, power, inverted != 0};
}

/// Sum of A0 W over the elements [J/m], evaluated on energy steps only.
template <class Law>
double strain_energy(const ElementSet& set, const ElasticConstants& c, const double* u) {
  const ElementView s(set);
  double energy = 0;
  for (long k = 0; k < long(set.size()); ++k)
    energy += s.area0[k] *
              Law::energy_density(kinematics<false>(s, k, corners<double>(s, k), u, u), c);
  return energy;
}

template <class Law>
ElementPass assemble_law(const ElementSet& s, const ElasticConstants& c, const double* u,
                         const double* v, double* f, bool with_energy) {
  ElementPass pass = c.eta > 0 ? assemble<Law, true>(s, c, u, v, f)
                               : assemble<Law, false>(s, c, u, v, f);
  if (with_energy) pass.strain_energy = strain_energy<Law>(s, c, u);
  return pass;
}

template <class Law>
void stresses_law(const ElementSet& s, const ElasticConstants& c, const double* u, const double* v,
                  std::vector<double>& out) {
  out.assign(3 * s.size(), 0.0);
  const ElementView view(s);
  for (long k = 0; k < long(s.size()); ++k) {
    const auto kin = kinematics<true>(view, k, corners<double>(view, k), u, v);
    const Stress2 t = Law::template stress<true>(kin, c);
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
    const Kinematics kin = kinematics<false>(view, k, corners<double>(view, k), u, u);
    if (!(MunjizaLaw::jacobian(kin) > 0.0)) return k;
  }
  return -1;
}

}  // namespace fdem
