#include "fdem/contact/narrow_phase.hpp"

#include <omp.h>

#include <cmath>
#include <cstring>

#include "fdem/core/thread_team.hpp"

namespace fdem {

namespace {
/// Smallest h / H counted as contact; see the precision note below.
constexpr double kRoundoff = 1e-12;
}  // namespace

namespace {

std::vector<int32_t> target_points(const DiscreteElements& d, int points_per_edge) {
  std::vector<int32_t> points(d.size());
  for (std::size_t i = 0; i < d.size(); ++i) points[i] = d.edge_count(i) * points_per_edge;
  return points;
}

}  // namespace

NarrowPhase::NarrowPhase(const DiscreteElements& d, const double* reference,
                         const ContactSpec& spec)
    : d_(d),
      reference_(reference),
      penalty_(spec.penalty),
      friction_(spec.friction),
      points_per_edge_(spec.points_per_edge),
      points_(target_points(d, spec.points_per_edge)),
      history_(points_) {}

void NarrowPhase::remap(const std::vector<Couple>& couples) {
  history_.remap(couples);
  results_.resize(couples.size());
}

void NarrowPhase::load(BinaryReader& in, const std::vector<Couple>& couples) {
  history_.load(in);
  if (history_.couple_count() != couples.size())
    in.fail("its friction history does not fit its candidate list");
  results_.resize(couples.size());
}

// Triangle-to-point contact of the points of target t against contactor k
// (SPEC 1.5; paper eqs. 2-4), all in the current configuration.
//
// Precision: every vector between two nodes is formed as (X_b - X_a) +
// (u_b - u_a), never as a difference of current positions X + u (SPEC 1.2
// makes the same point for the strain). The vectors then carry rounding of
// the order of eps times the element size instead of eps times the
// coordinates, 50 times less in the paper's plate, and a penetration of
// 1e-12 m next to coordinates of 1e-2 m keeps most of its digits; on a
// closed crack the twin nodes of the two faces share X, so their
// difference is the displacement difference alone.
//
// Geometry of one point P in contactor C = (p0, p1, p2), CCW, edges
// E_e = p_{e+1} - p_e. w_e = E_e x (P - p_e) is twice the area of
// (p_e, p_{e+1}, P), so
//   h_e = w_e / |E_e|   (distance from P to edge e),
//   H_e = 2 A_C / |E_e| (height of C over edge e),
//   h_e / H_e = w_e / (2 A_C), the barycentric coordinate of the node
//   opposite edge e.
// P is inside C iff every w_e > kRoundoff 2 A_C, i.e. h_e / H_e > 1e-12.
// The floor is round-off, not physics: w_e carries rounding of a few eps
// times the element size squared, so a point on a closed crack's twin face
// (h = 0 exactly in exact arithmetic) would otherwise flicker in and out of
// contact with forces of 1e-8 N/m and move a plate at rest. 1e-12 H is
// 4e-16 m in the paper's plate, a thousand times below the smallest
// penetration of its cases (about 6e-13 m at a = 0, eps = 1e-8).
// The contacting edge minimises h_e / H_e,
// and
//   f_N = A E_p h / H, A = l_t / n_t                          (paper eq. 2)
// along n_N = (E_y, -E_x) / |E|, the outward normal of a CCW triangle's
// edge: it pushes P out of C through the nearest edge (relative to H).
//
// Friction along n_T = E / |E| (paper eqs. 3-4):
//   d += v_r dt, v_r = (v_P - v_C(P)) . n_T,
//   f_T = -sign(d) min(mu f_N, k_T |d|), k_T = A E_p / l_c,
// and when the cap binds the point slips: |d| is reset to mu f_N / k_T and
// the work mu f_N (|d_trial| - |d_reset|) is dissipated.
//
// Distribution: the force F = f_N n_N + f_T n_T on P goes to the target
// edge's nodes a, b as (1 - s) F, s F, where P = a + s (b - a); -F goes to
// C's nodes as -lambda_j F. Since sum lambda_j = 1 and sum lambda_j p_j = P,
// both sets have resultant +-F and moment P x (+-F): force and moment
// balance.
//
// Potential: A E_p h^2 / (2 H) = f_N h / 2, the energy of the penalty
// spring of stiffness A E_p / H compressed by h (SPEC 1.5).
void NarrowPhase::target_against(int32_t t, int32_t k, const double* u, const double* v, double dt,
                                 double* d, double ft[3][2], double fc[3][2], CoupleForces& out,
                                 int shift_t, int shift_c) const {
  const double* X = reference_;
  const auto& tn = d_.nodes[t];
  const auto& cn = d_.nodes[k];
  const int n_t = points_per_edge_;
  const int points = points_[t];
  double ex[3], ey[3];
  for (int e = 0; e < 3; ++e) {
    const int32_t a = cn[e], b = cn[(e + 1) % 3];
    ex[e] = (X[2 * b] - X[2 * a]) + (u[2 * b] - u[2 * a]);
    ey[e] = (X[2 * b + 1] - X[2 * a + 1]) + (u[2 * b + 1] - u[2 * a + 1]);
  }
  const double two_area = ey[0] * ex[2] - ex[0] * ey[2];  // E_0 x (p2 - p0), p2 - p0 = -E_2
  if (!(two_area > 0)) {                                  // an inverted contactor pushes nothing
    for (int p = 0; p < points; ++p) d[p] = 0.0;
    return;
  }
  const uint8_t mask = d_.target_edges[t];
  int slot = 0;
  for (int edge = 0; edge < 3; ++edge) {
    if (!(mask & (1u << edge))) continue;
    const int ia = edge, ib = (edge + 1) % 3;
    const int32_t a = tn[ia], b = tn[ib];
    const double tx = (X[2 * b] - X[2 * a]) + (u[2 * b] - u[2 * a]);
    const double ty = (X[2 * b + 1] - X[2 * a + 1]) + (u[2 * b + 1] - u[2 * a + 1]);
    const double area_weight = std::sqrt(tx * tx + ty * ty) / n_t;  // A = l_t / n_t
    const double stiffness = area_weight * penalty_;                // A E_p [N/m]
    // Contactor nodes relative to target node a.
    double rx[3], ry[3];
    for (int j = 0; j < 3; ++j) {
      rx[j] = (X[2 * cn[j]] - X[2 * a]) + (u[2 * cn[j]] - u[2 * a]);
      ry[j] = (X[2 * cn[j] + 1] - X[2 * a + 1]) + (u[2 * cn[j] + 1] - u[2 * a + 1]);
    }
    for (int p = 0; p < n_t; ++p, ++slot) {
      const double s = (p + 0.5) / n_t;       // midpoint of sub-segment p
      const double px = s * tx, py = s * ty;  // P - a
      double w[3];
      for (int e = 0; e < 3; ++e) w[e] = ex[e] * (py - ry[e]) - ey[e] * (px - rx[e]);
      const double floor = kRoundoff * two_area;
      if (!(w[0] > floor && w[1] > floor && w[2] > floor)) {  // outside C: history cleared
        d[slot] = 0.0;
        continue;
      }
      const int m = (w[1] < w[0]) ? (w[2] < w[1] ? 2 : 1) : (w[2] < w[0] ? 2 : 0);
      const double l_c = std::sqrt(ex[m] * ex[m] + ey[m] * ey[m]);
      const double inv_l = 1.0 / l_c;
      const double h = w[m] * inv_l;  // h = w / l_c; H = 2 A_C / l_c
      // f_N = A E_p h / H, with h / H = w / (2 A_C): the same ratio,
      // without the two divisions by l_c.
      const double f_n = stiffness * (w[m] / two_area);
      const double ntx = ex[m] * inv_l, nty = ey[m] * inv_l;  // tangent n_T
      const double nnx = nty, nny = -ntx;                     // outward normal n_N
      // Barycentric coordinates of P in C: node j is opposite edge j + 1.
      const double inv_sum = 1.0 / (w[0] + w[1] + w[2]);
      const double lambda[3] = {w[1] * inv_sum, w[2] * inv_sum, w[0] * inv_sum};
      // Relative velocity of P against C's material point under P.
      double vrx = (1 - s) * v[2 * a] + s * v[2 * b];
      double vry = (1 - s) * v[2 * a + 1] + s * v[2 * b + 1];
      for (int j = 0; j < 3; ++j) {
        vrx -= lambda[j] * v[2 * cn[j]];
        vry -= lambda[j] * v[2 * cn[j] + 1];
      }
      double dt_hist = d[slot] + (vrx * ntx + vry * nty) * dt;
      const double k_t = stiffness * inv_l;  // A E_p / l_c
      const double cap = friction_ * f_n;    // mu f_N
      double f_t;
      if (k_t * std::abs(dt_hist) > cap) {  // slip: the cap binds
        const double reset = cap / k_t;     // mu f_N l_c / (A E_p)
        out.dissipated += cap * (std::abs(dt_hist) - reset);
        dt_hist = std::copysign(reset, dt_hist);
        f_t = -std::copysign(cap, dt_hist);
      } else {
        f_t = -k_t * dt_hist;
      }
      d[slot] = dt_hist;
      const double fx = f_n * nnx + f_t * ntx, fy = f_n * nny + f_t * nty;
      ft[ia][0] += (1 - s) * fx;
      ft[ia][1] += (1 - s) * fy;
      ft[ib][0] += s * fx;
      ft[ib][1] += s * fy;
      for (int j = 0; j < 3; ++j) {
        fc[j][0] -= lambda[j] * fx;
        fc[j][1] -= lambda[j] * fy;
      }
      out.potential += 0.5 * f_n * h;  // A E_p h^2 / (2 H)
      out.touched |= uint8_t(((1u << ia) | (1u << ib)) << shift_t);
      out.touched |= uint8_t(7u << shift_c);
      ++out.active;
    }
  }
}

void NarrowPhase::couple_forces(std::size_t c, const Couple& couple, const double* u,
                                const double* v, double dt) {
  CoupleForces& out = results_[c];
  std::memset(&out, 0, sizeof out);
  uint8_t& live = history_.live(c);
  double* d = history_.entries(c);
  // A point inside a contactor lies in both elements' boxes: apart boxes
  // mean no contact in either direction.
  if (!boxes_overlap(current_[couple.first], current_[couple.second])) {
    if (live) {
      const std::size_t n = history_.entry_count(c);
      for (std::size_t p = 0; p < n; ++p) d[p] = 0.0;
      live = 0;
    }
    return;
  }
  const int first_points = points_[couple.first];
  target_against(couple.first, couple.second, u, v, dt, d, out.first, out.second, out, 0, 3);
  target_against(couple.second, couple.first, u, v, dt, d + first_points, out.second, out.first,
                 out, 3, 0);
  live = out.active > 0;
}

NarrowPass NarrowPhase::run(const std::vector<Couple>& couples, const double* u, const double* v,
                            double dt, double* node_force, uint8_t* in_contact) {
  element_boxes(d_, reference_, u, 0.0, current_);
  const long m = long(couples.size());
  if (m < kCouplesParallelMin || omp_get_max_threads() == 1) {
    for (long c = 0; c < m; ++c) couple_forces(std::size_t(c), couples[c], u, v, dt);
  } else {
    // Each couple writes only its own slot and its own history entries.
    step_team().run([&](long me, long threads) {
      for (long c = me * m / threads; c < (me + 1) * m / threads; ++c)
        couple_forces(std::size_t(c), couples[c], u, v, dt);
    });
  }
  for (int32_t n : d_.surface_nodes) {
    node_force[2 * n] = node_force[2 * n + 1] = 0.0;
    in_contact[n] = 0;
  }
  // Serial, in couple order: the deterministic sum.
  NarrowPass pass;
  for (long c = 0; c < m; ++c) {
    const CoupleForces& r = results_[c];
    if (!r.touched) continue;
    const auto& nf = d_.nodes[couples[c].first];
    const auto& ns = d_.nodes[couples[c].second];
    for (int j = 0; j < 3; ++j) {
      if (r.touched & (1u << j)) {
        node_force[2 * nf[j]] += r.first[j][0];
        node_force[2 * nf[j] + 1] += r.first[j][1];
        in_contact[nf[j]] = 1;
      }
      if (r.touched & (8u << j)) {
        node_force[2 * ns[j]] += r.second[j][0];
        node_force[2 * ns[j] + 1] += r.second[j][1];
        in_contact[ns[j]] = 1;
      }
    }
    pass.potential += r.potential;
    pass.dissipated += r.dissipated;
    pass.active_points += r.active;
  }
  return pass;
}

}  // namespace fdem
