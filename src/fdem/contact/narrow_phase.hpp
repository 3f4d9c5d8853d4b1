#pragma once
/// \file Contact interaction (SPEC 1.5, paper section 2.4): triangle-to-point
/// contact of every candidate couple in both directions, the force of each
/// active point given by a joint law (joint_law.hpp).
#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <memory>
#include <vector>

#include "fdem/contact/broad_phase.hpp"
#include "fdem/contact/contact_params.hpp"
#include "fdem/contact/couple_share.hpp"
#include "fdem/contact/discrete_elements.hpp"
#include "fdem/contact/friction_history.hpp"
#include "fdem/contact/joint_law.hpp"
#include "fdem/core/thread_team.hpp"

namespace fdem {

/// What one narrow-phase pass sums over the active points.
struct NarrowPass {
  double potential = 0;           ///< energy stored in the joints [J/m]
  double dissipated = 0;          ///< work the joints lost this pass [J/m], >= 0
  std::size_t active_points = 0;  ///< (target point, contactor) pairs in contact
  std::size_t capped_points = 0;  ///< of those, past their law's cap (rough_joints.hpp)
};

/// Couple lists shorter than this run on one thread: below it handing the
/// work to the other threads costs more than it saves.
constexpr long kCouplesParallelMin = 512;

/// Smallest h / H counted as contact; see the precision note of
/// NarrowPhase::target_against.
constexpr double kRoundoff = 1e-12;

/// The narrow phase of one joint law, seen by the contact model.
class NarrowBase {
 public:
  virtual ~NarrowBase() = default;
  /// Carries the joint history over to a new candidate list (call after
  /// every rebuild, before the next run()).
  virtual void remap(const std::vector<Couple>& couples) = 0;
  /// Contact forces for displacements u and velocities v (2 per node
  /// [m], [m/s]); advances the joint history by dt [s]. Sets node_force
  /// (2 per node [N/m]) and in_contact (1 per node) on the surface nodes,
  /// which are the only entries it touches. Long lists run on `team`.
  /// Without `sum` (a rank of a domain split whose nodes and outputs read
  /// none of it: Contact::divide_among_ranks) it computes its couples and
  /// sends their records, and leaves node_force, in_contact and the totals
  /// (returned as zeros) alone.
  virtual NarrowPass run(const std::vector<Couple>& couples, const double* u, const double* v,
                         double dt, double* node_force, uint8_t* in_contact, bool sum,
                         ThreadTeam& team) = 0;
  /// The joint history, laid out for the last remap().
  virtual const FrictionHistory& history() const = 0;
  /// Under a domain decomposition, this process is rank `rank` of `ranks`:
  /// from the first candidate list of kCouplesDividedMin couples on, each
  /// run() computes this rank's couples only and exchanges the rest
  /// (CoupleShare), with the same results. Call before the next run(); a
  /// second call for the same rank and ranks (a new split of the nodes,
  /// solver/rank_balance.hpp) keeps the couples where they are, with
  /// their joint history.
  virtual void divide_among_ranks(int rank, int ranks) = 0;
  /// Brings every couple's joint history to every rank (laid out for
  /// `couples`, the current list): before a checkpoint. Collective; a no-op
  /// unless the couples are divided.
  virtual void gather_history(const std::vector<Couple>& couples) = 0;
  /// Whether the couples are divided among the ranks (from some run() on).
  virtual bool divided() const = 0;
  /// How many of `couples` the next run() computes on this rank.
  virtual std::size_t own_count(const std::vector<Couple>& couples) const = 0;
  /// The largest stiffness of a point [N/m^2], for the contact limit of
  /// the time step (the joint law's max_point_stiffness).
  virtual double max_point_stiffness() const = 0;
  /// Writes the joint history (checkpoints).
  virtual void save(BinaryWriter& out) const = 0;
  /// Reads what save() wrote, laid out for `couples` (the loaded broad
  /// phase's list); throws InputError when it does not fit.
  virtual void load(BinaryReader& in, const std::vector<Couple>& couples) = 0;
};

/// The contact forces of the candidate couples under `JointLaw`. Each
/// couple's two directions are computed into that couple's own slot (in
/// parallel when there are many couples), then the slots are added to the
/// nodes serially in couple order: every node receives the same additions
/// in the same order whatever the thread count, and a couple without an
/// active point adds nothing, so the result does not depend on which
/// inactive couples the list holds either. Under a domain decomposition a
/// long list is divided among the ranks (divide_among_ranks): each rank
/// fills the slots of its own couples, and the active slots of the others
/// arrive before that sum (CoupleShare::exchange), which then runs on every
/// rank over every couple, as on one. Allocates nothing once its buffers
/// have grown (but for the few small vectors of a division's exchanges).
template <class JointLaw>
class NarrowPhase final : public NarrowBase {
 public:
  /// `d` and `reference` (X, 2 per node [m]) must outlive the object.
  /// Uses params.penalty (E_p [Pa]) and params.points_per_edge (n_t >= 1).
  NarrowPhase(const DiscreteElements& d, const double* reference, const ContactParams& params,
              const JointLaw& law)
      : d_(d),
        reference_(reference),
        penalty_(params.penalty),
        points_per_edge_(params.points_per_edge),
        law_(law),
        points_(target_points(d, params.points_per_edge)),
        history_(state_counts(points_)) {}

  void remap(const std::vector<Couple>& couples) override {
    history_.remap(couples);
    results_.resize(couples.size());
    boxed_.clear();
  }
  NarrowPass run(const std::vector<Couple>& couples, const double* u, const double* v, double dt,
                 double* node_force, uint8_t* in_contact, bool sum, ThreadTeam& team) override;
  const FrictionHistory& history() const override { return history_; }
  void divide_among_ranks(int rank, int ranks) override {
    if (!share_.of_rank(rank, ranks)) share_ = CoupleShare(rank, ranks, d_.size());
  }
  void gather_history(const std::vector<Couple>& couples) override {
    share_.gather_history(couples, history_);
  }
  bool divided() const override { return share_.divided(); }
  std::size_t own_count(const std::vector<Couple>& couples) const override {
    return share_.own_count(couples);
  }
  double max_point_stiffness() const override {
    return law_.max_point_stiffness(d_, penalty_, points_per_edge_);
  }
  void save(BinaryWriter& out) const override { history_.save(out); }
  void load(BinaryReader& in, const std::vector<Couple>& couples) override {
    history_.load(in);
    if (history_.couple_count() != couples.size())
      in.fail("its joint history does not fit its candidate list");
    results_.resize(couples.size());
    boxed_.clear();
  }

 private:
  static std::vector<int32_t> target_points(const DiscreteElements& d, int points_per_edge) {
    std::vector<int32_t> points(d.size());
    for (std::size_t i = 0; i < d.size(); ++i) points[i] = d.edge_count(i) * points_per_edge;
    return points;
  }
  static std::vector<int32_t> state_counts(std::vector<int32_t> points) {
    for (int32_t& p : points) p *= JointLaw::kStateSize;
    return points;
  }
  /// current_ at u (no margin) of the elements that couple_forces() reads:
  /// every discrete element, or under a division the elements of this
  /// rank's couples [first, last) (listed once per candidate list).
  void current_boxes(const std::vector<Couple>& couples, std::size_t first, std::size_t last,
                     const double* u) {
    if (!share_.divided()) return element_boxes(d_, reference_, u, 0.0, current_);
    current_.resize(d_.size());
    if (boxed_.empty()) {
      for (std::size_t c = first; c < last; ++c)
        boxed_.insert(boxed_.end(), {couples[c].first, couples[c].second});
      std::sort(boxed_.begin(), boxed_.end());
      boxed_.erase(std::unique(boxed_.begin(), boxed_.end()), boxed_.end());
    }
    for (const int32_t e : boxed_)
      current_[std::size_t(e)] = element_box(d_, std::size_t(e), reference_, u, 0.0);
  }
  /// Both directions of couple c.
  void couple_forces(std::size_t c, const Couple& couple, const double* u, const double* v,
                     double dt);
  /// Target t against contactor k: forces into ft (t's nodes) and fc (k's
  /// nodes), history in d (t's points).
  void target_against(int32_t t, int32_t k, const double* u, const double* v, double dt, double* d,
                      double ft[3][2], double fc[3][2], CoupleForces& out, int shift_t,
                      int shift_c) const;

  const DiscreteElements& d_;
  const double* reference_;
  double penalty_;
  int points_per_edge_;
  JointLaw law_;
  std::vector<int32_t> points_;  ///< target points of each discrete element
  FrictionHistory history_;
  std::vector<Box> current_;           ///< boxes at the current positions, no margin
  /// Under a division, the elements whose current_ box this rank's couples
  /// read, ascending; empty until the first pass of a candidate list.
  std::vector<int32_t> boxed_;
  std::vector<CoupleForces> results_;  ///< one slot per couple
  CoupleShare share_;                  ///< the couples of this rank; all of them on one
};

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
// The contacting edge minimises h_e / H_e. The joint law (joint_law.hpp)
// gets the point's stiffness A E_p (A = l_t / n_t, paper eq. 2), h, h / H,
// 1 / l_c and the tangential increment v_r dt, v_r = (v_P - v_C(P)) . n_T,
// and returns f_N along n_N = (E_y, -E_x) / |E|, the outward normal of a
// CCW triangle's edge (it pushes P out of C through the nearest edge,
// relative to H), and f_T along n_T = E / |E| (paper eqs. 3-4).
//
// Distribution: the force F = f_N n_N + f_T n_T on P goes to the target
// edge's nodes a, b as (1 - s) F, s F, where P = a + s (b - a); -F goes to
// C's nodes as -lambda_j F. Since sum lambda_j = 1 and sum lambda_j p_j = P,
// both sets have resultant +-F and moment P x (+-F): force and moment
// balance.
template <class JointLaw>
void NarrowPhase<JointLaw>::target_against(int32_t t, int32_t k, const double* u,
                                           const double* v, double dt, double* d,
                                           double ft[3][2], double fc[3][2], CoupleForces& out,
                                           int shift_t, int shift_c) const {
  constexpr int kState = JointLaw::kStateSize;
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
    for (int p = 0; p < points * kState; ++p) d[p] = 0.0;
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
    const int group = d_.edge_group[t][edge];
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
        for (int i = 0; i < kState; ++i) d[kState * slot + i] = 0.0;
        continue;
      }
      const int m = (w[1] < w[0]) ? (w[2] < w[1] ? 2 : 1) : (w[2] < w[0] ? 2 : 0);
      const double l_c = std::sqrt(ex[m] * ex[m] + ey[m] * ey[m]);
      const double inv_l = 1.0 / l_c;
      const double h = w[m] * inv_l;  // h = w / l_c; H = 2 A_C / l_c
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
      // h / H = w / (2 A_C): the same ratio, without the two divisions by l_c.
      const JointInput in{stiffness, h, w[m] / two_area, inv_l, (vrx * ntx + vry * nty) * dt,
                          area_weight, group};
      const JointResponse r = law_.respond(in, d + kState * slot);
      out.dissipated += r.dissipated;
      const double fx = r.normal * nnx + r.tangential * ntx;
      const double fy = r.normal * nny + r.tangential * nty;
      ft[ia][0] += (1 - s) * fx;
      ft[ia][1] += (1 - s) * fy;
      ft[ib][0] += s * fx;
      ft[ib][1] += s * fy;
      for (int j = 0; j < 3; ++j) {
        fc[j][0] -= lambda[j] * fx;
        fc[j][1] -= lambda[j] * fy;
      }
      out.potential += r.potential;
      out.capped += r.capped;
      out.touched |= uint8_t(((1u << ia) | (1u << ib)) << shift_t);
      out.touched |= uint8_t(7u << shift_c);
      ++out.active;
    }
  }
}

template <class JointLaw>
void NarrowPhase<JointLaw>::couple_forces(std::size_t c, const Couple& couple, const double* u,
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
  target_against(couple.second, couple.first, u, v, dt,
                 d + JointLaw::kStateSize * first_points, out.second, out.first, out, 3, 0);
  live = out.active > 0;
}

template <class JointLaw>
NarrowPass NarrowPhase<JointLaw>::run(const std::vector<Couple>& couples, const double* u,
                                      const double* v, double dt, double* node_force,
                                      uint8_t* in_contact, bool sum, ThreadTeam& team) {
  const long m = long(couples.size());
  const auto [first, last] = share_.own_couples(couples);
  current_boxes(couples, first, last, u);
  const long own = long(last - first);
  if (own < kCouplesParallelMin || team.size() == 1) {
    for (std::size_t c = first; c < last; ++c) couple_forces(c, couples[c], u, v, dt);
  } else {
    // Each couple writes only its own slot and its own history entries.
    team.run([&](long me, long threads) {
      for (long c = long(first) + me * own / threads; c < long(first) + (me + 1) * own / threads;
           ++c)
        couple_forces(std::size_t(c), couples[c], u, v, dt);
    });
  }
  share_.exchange(first, last, results_);  // the other ranks' couples, when divided
  if (!sum) return {};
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
    pass.capped_points += r.capped;
  }
  return pass;
}

/// The narrow phase of `JointLaw` for `d`, its law made from `params`
/// and `d` (JointLaw::from): what the model builder's table of joint laws
/// makes.
template <class JointLaw>
std::unique_ptr<NarrowBase> make_narrow_phase(const DiscreteElements& d, const double* reference,
                                              const ContactParams& params) {
  return std::make_unique<NarrowPhase<JointLaw>>(d, reference, params,
                                                 JointLaw::from(params, d));
}

}  // namespace fdem
