#include "fdem/solver/element_forces.hpp"

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <cstring>
#include <immintrin.h>

#include "fdem/core/error.hpp"
#include "fdem/core/parallel.hpp"
#include "fdem/material/element_laws.hpp"
#include "fdem/solver/corner_forces.hpp"

namespace fdem {

namespace {

/// Four or eight doubles, one element per lane (GCC vector extension:
/// compiles to AVX or AVX-512 where enabled, to pairs of SSE2 operations
/// otherwise). The laws are written once, for double and for these types
/// alike.
using Lanes = double __attribute__((vector_size(32)));
using Lanes8 = double __attribute__((vector_size(64)));
template <class T>
constexpr long lanes_of = long(sizeof(T) / sizeof(double));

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
  const uint32_t* __restrict d0;
  const uint32_t* __restrict d1;
  const uint32_t* __restrict d2;
  const double* __restrict g00;
  const double* __restrict g01;
  const double* __restrict g10;
  const double* __restrict g11;
  const double* __restrict area0;

  explicit ElementView(const ElementSet& s)
      : d0(s.d0.data()), d1(s.d1.data()), d2(s.d2.data()), g00(s.g00.data()),
        g01(s.g01.data()), g10(s.g10.data()), g11(s.g11.data()), area0(s.area0.data()) {}
};

/// Even lanes of a and b interleaved (x0, x1, x2, ...) and the odd ones
/// (__builtin_shufflevector: the lanes of a, then those of b, by index; GCC
/// and clang both take it).
template <class T>
inline void unpack(const T& a, const T& b, T& even, T& odd) {
  if constexpr (lanes_of<T> == 4) {
    even = __builtin_shufflevector(a, b, 0, 4, 2, 6);
    odd = __builtin_shufflevector(a, b, 1, 5, 3, 7);
  } else {
    even = __builtin_shufflevector(a, b, 0, 8, 2, 10, 4, 12, 6, 14);
    odd = __builtin_shufflevector(a, b, 1, 9, 3, 11, 5, 13, 7, 15);
  }
}

/// The pairs w[i[l]], w[i[l] + 1] of lanes l = first, first + 2, ... side by
/// side: (x_first, y_first, x_first+2, y_first+2, ...).
template <class T>
inline T pairs(const double* __restrict w, const uint32_t* i, int first) {
  const XY p0 = load<XY>(w + i[first]), p1 = load<XY>(w + i[first + 2]);
  const auto q = __builtin_shufflevector(p0, p1, 0, 1, 2, 3);
  if constexpr (lanes_of<T> == 4) {
    return q;
  } else {
    const XY p2 = load<XY>(w + i[first + 4]), p3 = load<XY>(w + i[first + 6]);
    const auto r = __builtin_shufflevector(p2, p3, 0, 1, 2, 3);
    return __builtin_shufflevector(q, r, 0, 1, 2, 3, 4, 5, 6, 7);
  }
}

#ifndef __clang__

/// The eight-lane pairs: one load and three masked broadcast loads, four
/// instructions. Written with __builtin_shufflevector, GCC 12
/// made nine of them (four loads, three shuffles and two register moves);
/// three inserts from memory instead of the masked broadcasts measured the
/// same within 2-3%.
template <>
__attribute__((target("avx512f,avx512dq"))) inline Lanes8 pairs<Lanes8>(
    const double* __restrict w, const uint32_t* i, int first) {
  __m512d q = _mm512_castpd128_pd512(_mm_loadu_pd(w + i[first]));  // lanes 2-7 set below
  q = _mm512_mask_broadcast_f64x2(q, 0x0c, _mm_loadu_pd(w + i[first + 2]));
  q = _mm512_mask_broadcast_f64x2(q, 0x30, _mm_loadu_pd(w + i[first + 4]));
  q = _mm512_mask_broadcast_f64x2(q, 0xc0, _mm_loadu_pd(w + i[first + 6]));
  return Lanes8(q);
}
#endif  // clang (the fuzz build) refuses this 512-bit return into a caller
        // compiled without AVX-512, before inlining; it takes the form above

/// The x and y of one corner node of each lane: w[i[l]] and w[i[l] + 1].
/// Each node's (x, y) pair is one 16-byte load; the even lanes' pairs fill
/// one vector and the odd lanes' another, and one unpack gives
/// (x0, x1, ...) and (y0, y1, ...).
template <class T>
inline void gather_xy(const double* __restrict w, const uint32_t* i, T& x, T& y) {
  if constexpr (std::is_same_v<T, double>) {
    x = w[i[0]];
    y = w[i[0] + 1];
  } else {
    unpack(pairs<T>(w, i, 0), pairs<T>(w, i, 1), x, y);
  }
}

/// Stores the lanes of x at p.
template <class T>
inline void store(double* p, const T& x) {
  std::memcpy(p, &x, sizeof x);
}

/// The edges [w1 - w0, w2 - w0] of elements k.. (one per lane) for one
/// nodal field w, x and y apart. For lanes, the differences are taken on the
/// (x, y) pairs as loaded (even lanes, odd lanes), then unpacked: four
/// unpacks for the two edges instead of six for the three corners, and the
/// same bits, a difference per lane being the same in either order.
template <class T>
struct Edges {
  T e1x, e1y, e2x, e2y;
};

template <class T>
inline Edges<T> edges(const double* __restrict w, const uint32_t* const corner[3]) {
  Edges<T> e;
  if constexpr (std::is_same_v<T, double>) {
    T x[3], y[3];
    for (int a = 0; a < 3; ++a) gather_xy(w, corner[a], x[a], y[a]);
    e = {x[1] - x[0], y[1] - y[0], x[2] - x[0], y[2] - y[0]};
  } else {
    const T even0 = pairs<T>(w, corner[0], 0), odd0 = pairs<T>(w, corner[0], 1);
    unpack(pairs<T>(w, corner[1], 0) - even0, pairs<T>(w, corner[1], 1) - odd0, e.e1x, e.e1y);
    unpack(pairs<T>(w, corner[2], 0) - even0, pairs<T>(w, corner[2], 1) - odd0, e.e2x, e.e2y);
  }
  return e;
}

/// H and dF/dt of elements k.. (one per lane): [w1 - w0, w2 - w0] F0^{-1}
/// for w = u, v. Without velocity, dF/dt is left zero (nothing reads it).
template <bool with_velocity, class T>
inline KinematicsOf<T> kinematics(const ElementView& s, long k, const double* __restrict u,
                                  const double* __restrict v) {
  const uint32_t* const corner[3] = {s.d0 + k, s.d1 + k, s.d2 + k};
  const Edges<T> a = edges<T>(u, corner);
  const T g00 = load<T>(s.g00 + k), g01 = load<T>(s.g01 + k);
  const T g10 = load<T>(s.g10 + k), g11 = load<T>(s.g11 + k);
  KinematicsOf<T> kin{a.e1x * g00 + a.e2x * g10, a.e1x * g01 + a.e2x * g11,
                      a.e1y * g00 + a.e2y * g10, a.e1y * g01 + a.e2y * g11,
                      T{}, T{}, T{}, T{}};
  if constexpr (with_velocity) {
    const Edges<T> b = edges<T>(v, corner);
    kin.d00 = b.e1x * g00 + b.e2x * g10;
    kin.d01 = b.e1x * g01 + b.e2x * g11;
    kin.d10 = b.e1y * g00 + b.e2y * g10;
    kin.d11 = b.e1y * g01 + b.e2y * g11;
  }
  return kin;
}

/// Sums that a pass over elements reports. No initialisers: the pass
/// zeroes the entries of its parts only, out of a stack array of kMaxParts.
struct PassSums {
  double power;
  double energy;  ///< sum of A0 W, on energy steps
  int inverted;
};

/// The same sums kept per lane through a range, added up once at its end.
template <class T>
struct LaneSums {
  T power{};
  T inverted{};  ///< count of elements with J <= 0 or a NaN

  void add_to(PassSums& sums) const {
    for (long l = 0; l < lanes_of<T>; ++l) {
      sums.power += get_lane(power, l);
      sums.inverted |= get_lane(inverted, l) > 0.0;
    }
  }
};

/// The forces f1, f2 on nodes 1 and 2 of elements k.. (one per lane);
/// f0 = -(f1 + f2).
template <class T>
struct EdgeForces {
  T f1x, f1y, f2x, f2y;
};

/// The nodal forces of elements k.. from their kinematics; adds their
/// damping power and inverted count to `sums`.
template <class Law, Viscosity viscosity, class T>
inline EdgeForces<T> edge_forces(const ElementView& s, long k, const KinematicsOf<T>& kin,
                                 const ElasticConstants& c, LaneSums<T>& sums) {
  const T j = Law::jacobian(kin);
  const StressOf<T> t = Law::template stress<viscosity>(kin, c);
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
  sums.inverted += j > 0.0 ? T{} : T{} + 1.0;
  if constexpr (viscosity != Viscosity::none) {
    // Viscous power sigma_v : D over the element's current area (for eta D,
    // A eta D:D, in that order).
    sums.power +=
        (Law::current_normals ? area * j : area) * viscous_power_factor<viscosity>(c) * t.dd;
  }
  return {a * (t.xx * m1x + t.xy * m1y), a * (t.xy * m1x + t.yy * m1y),
          a * (t.xx * m2x + t.xy * m2y), a * (t.xy * m2x + t.yy * m2y)};
}

/// Stores the (x, y) force of corner a of elements k.. in its slots
/// (element_set.hpp): one unpack and two stores for a group of lanes.
template <class T>
inline void store_corner(double* __restrict slots, long k, int a, const T& x, const T& y) {
  if constexpr (std::is_same_v<T, double>) {
    double* p = slots + corner_slot(std::size_t(k), std::size_t(a));
    p[0] = x;
    p[1] = y;
  } else {
    T even, odd;  // x0 y0 x2 y2 ..., x1 y1 x3 y3 ...
    unpack(x, y, even, odd);
    double* p = slots + corner_slot(std::size_t(k), std::size_t(a));  // lane 0 of the group
    store(p, even);
    store(p + 8, odd);
  }
}

/// Stores the corner forces of elements k.. in their slots.
template <class T>
inline void store_forces(double* __restrict slots, long k, const EdgeForces<T>& e) {
  store_corner(slots, k, 0, -(e.f1x + e.f2x), -(e.f1y + e.f2y));
  store_corner(slots, k, 1, e.f1x, e.f1y);
  store_corner(slots, k, 2, e.f2x, e.f2y);
}

/// Corner forces of elements k .. k + lanes - 1, into their slots.
template <class Law, Viscosity viscosity, class T>
inline void element_forces(const ElementView& s, long k, const ElasticConstants& c,
                           const double* __restrict u, const double* __restrict v,
                           double* __restrict slots, LaneSums<T>& sums) {
  const KinematicsOf<T> kin = kinematics<viscosity != Viscosity::none, T>(s, k, u, v);
  store_forces(slots, k, edge_forces<Law, viscosity>(s, k, kin, c, sums));
}

/// The elements of parts [first, last), their sums into sums[p]: in each
/// part, groups in SIMD lanes, the rest one by one. Parts start at multiples
/// of 8, so which elements share a group does not depend on the thread that
/// runs the part: the arithmetic is the same for any thread count. One call
/// for a thread's whole range, so that the constants are set up once (one
/// call per part of 256 elements cost 3% more at one thread, measured).
template <class Law, Viscosity viscosity, class T>
inline void element_range(const ElementView& s, const std::size_t* part_begin, long first,
                          long last, const ElasticConstants& c, const double* __restrict u,
                          const double* __restrict v, double* __restrict slots,
                          PassSums* sums) {
  for (long p = first; p < last; ++p) {
    LaneSums<T> lanes;
    LaneSums<double> rest;
    const long end = long(part_begin[p + 1]);
    long k = long(part_begin[p]);
    for (; k + lanes_of<T> <= end; k += lanes_of<T>)
      element_forces<Law, viscosity, T>(s, k, c, u, v, slots, lanes);
    for (; k < end; ++k) element_forces<Law, viscosity, double>(s, k, c, u, v, slots, rest);
    lanes.add_to(sums[p]);
    rest.add_to(sums[p]);
  }
}

/// element_range compiled three times, with everything it calls inlined
/// (`flatten`): for the baseline x86-64 target (four lanes as SSE2 pairs),
/// for AVX2 with FMA (four lanes in one ymm register) and for AVX-512 (eight
/// lanes in one zmm register, and 32 registers, so nothing spills); with
/// FMA, a * b + c contracts to one rounding. The variant is chosen once per
/// process (simd_variant()), so a run is bit-identical for any thread
/// count; runs with different variants differ in the last bits.
template <class Law, Viscosity viscosity>
__attribute__((flatten)) void range_generic(const ElementView& s, const std::size_t* part_begin,
                                            long first, long last, const ElasticConstants& c,
                                            const double* u, const double* v, double* f,
                                            PassSums* sums) {
  element_range<Law, viscosity, Lanes>(s, part_begin, first, last, c, u, v, f, sums);
}

template <class Law, Viscosity viscosity>
__attribute__((flatten, target("avx2,fma"))) void range_avx2(
    const ElementView& s, const std::size_t* part_begin, long first, long last,
    const ElasticConstants& c, const double* u, const double* v, double* f, PassSums* sums) {
  element_range<Law, viscosity, Lanes>(s, part_begin, first, last, c, u, v, f, sums);
}

template <class Law, Viscosity viscosity>
__attribute__((flatten, target("avx512f,avx512vl,avx512dq,fma"))) void range_avx512(
    const ElementView& s, const std::size_t* part_begin, long first, long last,
    const ElasticConstants& c, const double* u, const double* v, double* f, PassSums* sums) {
  element_range<Law, viscosity, Lanes8>(s, part_begin, first, last, c, u, v, f, sums);
}

using RangeFn = void (*)(const ElementView&, const std::size_t*, long, long,
                         const ElasticConstants&, const double*, const double*, double*,
                         PassSums*);

/// The variant that simd_variant() names.
template <class Law, Viscosity viscosity>
RangeFn range_for_cpu() {
  static const std::string variant = simd_variant();
  return variant == "avx512" ? range_avx512<Law, viscosity>
         : variant == "avx2" ? range_avx2<Law, viscosity>
                             : range_generic<Law, viscosity>;
}

/// Sum of A0 W over elements [begin, end) [J/m], evaluated on energy steps
/// only (scalar: W needs log1p beyond the Taylor range).
template <class Law>
double strain_energy(const ElementView& s, long begin, long end, const ElasticConstants& c,
                     const double* u) {
  double energy = 0;
  for (long k = begin; k < end; ++k)
    energy += s.area0[k] * Law::energy_density(kinematics<false, double>(s, k, u, u), c);
  return energy;
}

template <class Law, Viscosity viscosity>
ElementPass assemble(const ElementSet& set, const ElasticConstants& c, const double* u,
                     const double* v, double* slots, bool with_energy, ThreadTeam& team,
                     WorkSplit& split, FunctionRef<void()> alongside,
                     std::span<const long> part_index, std::span<double> part_sums_out) {
  const ElementView s(set);
  const RangeFn range = range_for_cpu<Law, viscosity>();
  const long parts = long(set.part_count());
  // Each part's sums, added in part order below: the total, too, does not
  // depend on the thread count or on which thread took which part. A
  // rank's set of a domain split has its ghost runs for parts besides, in
  // a vector where they pass kMaxParts (then the pass allocates).
  PassSums on_stack[kMaxParts];
  std::vector<PassSums> on_heap(std::size_t(parts > long(kMaxParts) ? parts : 0));
  PassSums* part_sums = parts > long(kMaxParts) ? on_heap.data() : on_stack;
  std::fill_n(part_sums, parts, PassSums{0.0, 0.0, 0});
  const std::size_t* part_begin = set.part_begin.data();
  const bool is_split = !part_index.empty();
  const auto run_parts = [&](long first, long last) {
    if (!with_energy) {
      range(s, part_begin, first, last, c, u, v, slots, part_sums);
      return;
    }
    for (long p = first; p < last; ++p) {
      range(s, part_begin, p, p + 1, c, u, v, slots, part_sums);
      // The strain energy while the part's element data is still in cache
      // (a ghost run's sums are dropped: not computed).
      if (!is_split || part_index[std::size_t(p)] >= 0)
        part_sums[p].energy =
            strain_energy<Law>(s, long(part_begin[p]), long(part_begin[p + 1]), c, u);
    }
  };
  // Elements write their own slots only: the end of the pass is the only
  // synchronisation.
  if (run_parallel(team, long(set.size()))) {
    split.run(team, [&](long first, long last) {
      if (first == 0) alongside();  // member 0: the only range that starts at 0
      run_parts(first, last);
    });
  } else {
    alongside();
    run_parts(0, parts);
  }
  if (is_split) {
    // Each of this rank's own parts' sums where the whole set has that
    // part, 0 for the other ranks' parts: summed over the ranks, each sum
    // arrives exact. Whether an own part has an inverted element needs no
    // order: one flag for them all.
    std::fill(part_sums_out.begin(), part_sums_out.end(), 0.0);
    ElementPass own;
    for (long p = 0; p < parts; ++p) {
      const long whole = part_index[std::size_t(p)];
      if (whole < 0) continue;
      part_sums_out[2 * std::size_t(whole)] = part_sums[p].power;
      part_sums_out[2 * std::size_t(whole) + 1] = part_sums[p].energy;
      own.inverted |= part_sums[p].inverted != 0;
    }
    return own;
  }
  ElementPass pass;
  for (long p = 0; p < parts; ++p) {
    pass.damping_power += part_sums[p].power;
    pass.strain_energy += part_sums[p].energy;
    pass.inverted |= part_sums[p].inverted != 0;
  }
  return pass;
}

}  // namespace

std::string simd_variant() {
  const bool avx2 = __builtin_cpu_supports("avx2") && __builtin_cpu_supports("fma");
  const bool avx512 = avx2 && __builtin_cpu_supports("avx512f") &&
                      __builtin_cpu_supports("avx512vl") && __builtin_cpu_supports("avx512dq");
  const std::string best = avx512 ? "avx512" : avx2 ? "avx2" : "generic";
  const char* asked = std::getenv("FDEM_SIMD");
  if (!asked || !*asked) return best;
  const std::string wanted = asked;
  const std::string order[] = {"generic", "avx2", "avx512"};
  const auto rank = [&](const std::string& name) {
    return std::find(std::begin(order), std::end(order), name) - std::begin(order);
  };
  if (rank(wanted) == 3)
    throw InputError("FDEM_SIMD='" + wanted + "': expected generic, avx2 or avx512");
  if (rank(wanted) > rank(best))
    throw InputError("FDEM_SIMD='" + wanted + "': this CPU offers at most " + best);
  return wanted;
}

template <class Law>
ElementPass element_corner_forces(const ElementSet& elements, const ElasticConstants& constants,
                                  const double* u, const double* v, double* slots, bool with_energy,
                                  ThreadTeam& team, WorkSplit& split, FunctionRef<void()> alongside,
                                  std::span<const long> part_index, std::span<double> part_sums) {
  const Viscosity viscosity = viscosity_of(constants);
  if (viscosity == Viscosity::split)
    return assemble<Law, Viscosity::split>(elements, constants, u, v, slots, with_energy, team,
                                           split, alongside, part_index, part_sums);
  if (viscosity == Viscosity::isotropic)
    return assemble<Law, Viscosity::isotropic>(elements, constants, u, v, slots, with_energy, team,
                                               split, alongside, part_index, part_sums);
  return assemble<Law, Viscosity::none>(elements, constants, u, v, slots, with_energy, team, split,
                                        alongside, part_index, part_sums);
}

template <class Law>
void element_stresses(const ElementSet& elements, const ElasticConstants& constants,
                      const double* u, const double* v, std::vector<double>& stress) {
  stress.assign(3 * elements.size(), 0.0);
  const ElementView view(elements);
  for (long k = 0; k < long(elements.size()); ++k) {
    const auto kin = kinematics<true, double>(view, k, u, v);
    // eta D also without viscosity, as always (it adds 0 D).
    const Stress2 t = constants.isotropic_viscosity()
                          ? Law::template stress<Viscosity::isotropic>(kin, constants)
                          : Law::template stress<Viscosity::split>(kin, constants);
    const std::size_t e = 3 * std::size_t(k);
    stress[e] = t.xx;
    stress[e + 1] = t.yy;
    stress[e + 2] = t.xy;
  }
}

template ElementPass element_corner_forces<MunjizaLaw>(const ElementSet&, const ElasticConstants&,
                                                       const double*, const double*, double*, bool,
                                                       ThreadTeam&, WorkSplit&, FunctionRef<void()>,
                                                       std::span<const long>, std::span<double>);
template ElementPass element_corner_forces<LinearLaw>(const ElementSet&, const ElasticConstants&,
                                                      const double*, const double*, double*, bool,
                                                      ThreadTeam&, WorkSplit&, FunctionRef<void()>,
                                                      std::span<const long>, std::span<double>);
template void element_stresses<MunjizaLaw>(const ElementSet&, const ElasticConstants&,
                                           const double*, const double*, std::vector<double>&);
template void element_stresses<LinearLaw>(const ElementSet&, const ElasticConstants&,
                                          const double*, const double*, std::vector<double>&);

ElementPass pass_of_part_sums(std::span<const double> part_sums) {
  ElementPass pass;
  for (std::size_t p = 0; 2 * p < part_sums.size(); ++p) {
    pass.damping_power += part_sums[2 * p];
    pass.strain_energy += part_sums[2 * p + 1];
  }
  return pass;
}

long first_inverted_element(const ElementSet& elements, const double* u) {
  const ElementView view(elements);
  for (long k = 0; k < long(elements.size()); ++k) {
    const Kinematics kin = kinematics<false, double>(view, k, u, u);
    if (!(MunjizaLaw::jacobian(kin) > 0.0)) return k;
  }
  return -1;
}

}  // namespace fdem
