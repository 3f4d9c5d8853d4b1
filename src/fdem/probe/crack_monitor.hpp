#pragma once
/// \file crack_<name>.csv: aperture and slip at monitor pairs along a crack,
/// and the contact force between its faces (SPEC 1.6, 3.3).
#include <array>
#include <string>
#include <vector>

#include "fdem/io/csv_writer.hpp"
#include "fdem/probe/window_record.hpp"
#include "fdem/probe/step_observer.hpp"

namespace fdem {

/// A material point on one face: two face nodes and their weights.
struct FacePoint {
  std::array<int32_t, 2> nodes{};
  std::array<double, 2> weights{};
};

/// `pairs` monitor pairs for `crack`, once checked before anything is sized
/// by them (CrackMonitor calls it first; a run may call it before it writes
/// anything). Throws InputError when the crack has no uniform part to
/// monitor, or when `pairs` exceeds 16 per face edge that reaches into the
/// uniform part (naming monitors.crack_pairs): between two nodes the
/// aperture and slip are linear, so more pairs only interpolate.
int checked_crack_pairs(const CrackFaces& crack, int pairs);

/// One crack's monitor. N pairs sit at the centres of N equal intervals of
/// the uniform-aperture part [uniform_begin, uniform_end]; each pair has a
/// point on each face at the same reference position along the crack.
/// Rows: t, a01..aNN, s01..sNN, FN, FT every `monitors.every` steps, with
///   a_i = (p_up - p_low) . n_i,
///   s_i = [(p_up - p_low) - (P_up - P_low)] . t_i,
///   FN = |F . n|, FT = |F . t|, F the contact force the upper face receives;
/// t_i, n_i the pair's frame (the crack's t, n on a straight crack). On a
/// shaped crack the pairs are spaced by arc length, and FN = |sum_k f_k .
/// n_k|, FT = |sum_k f_k . t_k| over the upper face's nodes k, each in its
/// own frame (pair_normal, t_k = (n_y, -n_x)).
/// The a_i, s_i, FN and FT samples inside `analysis.window` are also kept
/// in memory for the spectra and the window measures.
class CrackMonitor : public StepObserver {
 public:
  /// Places the pairs; throws InputError for pairs that
  /// checked_crack_pairs refuses. Writes `path` once csv() is opened.
  /// The samples inside `window` [t0, t1] [s] of a run with time step dt
  /// [s] are kept for the spectra.
  CrackMonitor(const Mesh& mesh, const CrackFaces& crack, int pairs, int every,
               const std::array<double, 2>& window, double dt, const std::string& path);
  void observe(const StateView& sim) override;
  /// The nodes of the pairs' face edges (the forces are the contact's,
  /// which every rank computes).
  void watched_nodes(std::vector<int32_t>& nodes, bool&) const override {
    for (const auto* face : {&lower_, &upper_})
      for (const FacePoint& p : *face) nodes.insert(nodes.end(), p.nodes.begin(), p.nodes.end());
  }
  /// Its CSV file: run_case opens it (CsvWriter::open) before the first
  /// step, once the case is known to run, and flushes it.
  CsvWriter& csv() { return csv_; }

  const std::string& name() const { return name_; }
  double fn_max() const { return fn_max_; }
  double ft_max() const { return ft_max_; }
  /// Largest FT / FN over the rows with FN > 0.
  double ft_over_fn_max() const { return ratio_max_; }
  /// Per pair: fraction of the analysis window's samples with a_i < 0 (the
  /// faces overlap: in contact), SPEC 3.3.
  std::vector<double> contact_fraction() const;
  /// How much of the crack closes during the window, the paper's Fig. 10
  /// classes: "none" (no pair in contact at any window sample), "full"
  /// (every pair in contact at some sample), "partial" (the rest).
  std::string contact_extent() const;
  /// Monitor pairs N.
  std::size_t pair_count() const { return lower_.size(); }
  /// Per pair, its reference position {s, x, y} [m]: s the signed distance
  /// from the crack's centre along its tangent, (x, y) = centre + s t on the
  /// crack's centre line; on a shaped crack, s the arc length from the
  /// curve's midpoint and (x, y) the point of the reference curve there.
  const std::vector<std::array<double, 3>>& pair_positions() const { return positions_; }
  /// The crack's unit tangent t (the sense of s and of the slip) and unit
  /// normal n, from the lower to the upper face; of a shaped crack, its
  /// chord's.
  const std::array<double, 2>& tangent() const { return tangent_; }
  const std::array<double, 2>& normal() const { return normal_; }
  /// Whether the crack is straight: one frame for every pair.
  bool straight() const { return straight_; }
  /// Per pair, the local frame its aperture and slip are measured in: the
  /// tangent and normal of the face edge that holds it (crack_frame.hpp);
  /// the crack's on a straight crack.
  const std::vector<std::array<double, 2>>& pair_tangents() const { return pair_tangents_; }
  const std::vector<std::array<double, 2>>& pair_normals() const { return pair_normals_; }
  /// The crack's length along its curve, tip to tip (or to the outline) [m].
  double length() const { return length_; }
  /// The samples inside the window: channels 0..N-1 are a_1..a_N, channels
  /// N..2N-1 are s_1..s_N [m], channels 2N and 2N+1 are FN and FT [N/m].
  const WindowRecord& window() const { return window_; }

  /// What the crack does over the analysis window (its samples only).
  struct WindowMeasures {
    /// Mean of a_i over the samples and the pairs, the crack's mean
    /// dilatation [m]; per pair, the mean of a_i [m].
    double mean_aperture = 0;
    std::vector<double> pair_mean_aperture;
    /// Fraction of the samples with FN > 0: the faces carry a contact force
    /// (the contact duty cycle over the window).
    double contact_duty_cycle = 0;
    /// Largest FT / FN over the samples with FN > 0, and the ratio of the
    /// window integrals sum FT / sum FN (uniform samples: the integrals'
    /// ratio); NaN when FN is 0 throughout.
    double ft_over_fn_max = 0, ft_over_fn_integral = 0;
    /// The largest FN and FT over the samples [N/m] (the paper's Fig. 10
    /// compares F_T with F_N by their peaks).
    double fn_max = 0, ft_max = 0;
  };
  WindowMeasures window_measures() const;
  /// Writes the maxima, the window samples and the length of the CSV file
  /// (checkpoints).
  void save(BinaryWriter& out);
  /// Reads what save() wrote (open(CsvOpen::resume) then cuts
  /// the CSV file back to its length).
  void load(BinaryReader& in);

 private:
  std::string name_;
  std::array<double, 2> normal_, tangent_;
  std::vector<FacePoint> lower_, upper_;
  bool straight_;
  std::vector<std::array<double, 2>> pair_tangents_, pair_normals_;  ///< per pair
  std::vector<std::array<double, 2>> face_normals_;  ///< per face node (shaped only)
  double length_ = 0;
  std::vector<double> gap0_;         ///< (P_up - P_low) . n_i per pair [m]
  std::vector<std::array<double, 3>> positions_;  ///< {s, x, y} per pair [m]
  std::vector<int32_t> face_nodes_;  ///< upper-face nodes that are not shared tips
  int every_;
  CsvWriter csv_;
  std::vector<double> row_;
  WindowRecord window_;
  double fn_max_ = 0, ft_max_ = 0, ratio_max_ = 0;
};

}  // namespace fdem
