#pragma once
/// \file What the contact term shows the probes: its nodal results.
#include <cstddef>
#include <cstdint>
#include <vector>

namespace fdem {

/// The nodal results of the last contact pass.
class ContactFields {
 public:
  virtual ~ContactFields() = default;
  /// Contact force on each node (2 per node) [N/m].
  virtual const std::vector<double>& node_force() const = 0;
  /// 1 where a node took part in an active contact (1 per node).
  virtual const std::vector<uint8_t>& node_in_contact() const = 0;
  /// Number of discrete elements.
  virtual std::size_t element_count() const = 0;
  /// Builds of the candidate list so far, the first included (resumed runs
  /// count on from their checkpoint), and the couples of the current one.
  virtual std::size_t list_builds() const = 0;
  virtual std::size_t couple_count() const = 0;
  /// Contact passes of this process in which some point was past its joint
  /// law's cap (rough_joints.hpp); 0 for penalty_coulomb, which has none.
  virtual std::size_t capped_steps() const = 0;
  /// Whether a domain decomposition divides the couples among its ranks
  /// (contact/couple_share.hpp; from some step on); false on one rank.
  virtual bool divided_among_ranks() const = 0;
};

}  // namespace fdem
