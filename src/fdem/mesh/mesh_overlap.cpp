#include "fdem/mesh/mesh_overlap.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <numbers>
#include <vector>

#include "fdem/core/error.hpp"
#include "fdem/core/short_number.hpp"

namespace fdem {

namespace {

/// A triangle at node v, counter-clockwise from v: (v, a, b). It turns about
/// v from a to b, and runs along its edge {v, a} from v to a, along {v, b}
/// from b to v.
struct Turn {
  int32_t a, b;
  int32_t element;  ///< its index in the mesh
};

/// Checks the triangles around each node in turn: every triangle that
/// shares an edge or a node with another appears around that node.
class FanCheck {
 public:
  FanCheck(const Mesh& mesh, const std::string& source) : mesh_(mesh), source_(source) {
    const std::size_t n = mesh.node_count();
    first_.assign(n + 1, 0);
    for (const auto& t : mesh.triangles)
      for (int32_t v : t) ++first_[v + 1];
    for (std::size_t v = 0; v < n; ++v) first_[v + 1] += first_[v];
    around_.resize(first_[n]);
    std::vector<std::size_t> next(first_.begin(), first_.end() - 1);
    for (std::size_t e = 0; e < mesh.triangles.size(); ++e)
      for (int32_t v : mesh.triangles[e]) around_[next[v]++] = int32_t(e);
  }

  void check_node(int32_t v) {
    turns_.clear();
    for (std::size_t i = first_[v]; i < first_[v + 1]; ++i) {
      const auto& t = mesh_.triangles[around_[i]];
      const int k = t[0] == v ? 0 : t[1] == v ? 1 : 2;
      turns_.push_back({t[(k + 1) % 3], t[(k + 2) % 3], around_[i]});
    }
    if (turns_.empty()) return;
    // Two triangles with the same turn have the same nodes.
    std::sort(turns_.begin(), turns_.end(),
              [](const Turn& x, const Turn& y) { return x.a != y.a ? x.a < y.a : x.b < y.b; });
    for (std::size_t i = 1; i < turns_.size(); ++i)
      if (turns_[i].a == turns_[i - 1].a && turns_[i].b == turns_[i - 1].b)
        fail("elements " + ids({turns_[i - 1].element, turns_[i].element}) +
             " have the same three nodes: a duplicated triangle");
    // Two triangles that run along an edge the same way lie on the same
    // side of it, and a third triangle on an edge runs along it as one of
    // the other two does.
    for (std::size_t i = 1; i < turns_.size(); ++i)
      if (turns_[i].a == turns_[i - 1].a) overlap_at_edge(v, turns_[i].a);
    ends_.clear();
    for (const Turn& t : turns_) ends_.push_back(t.b);
    std::sort(ends_.begin(), ends_.end());
    for (std::size_t i = 1; i < ends_.size(); ++i)
      if (ends_[i] == ends_[i - 1]) overlap_at_edge(v, ends_[i]);
    check_fan(v);
  }

 private:
  [[noreturn]] void fail(const std::string& what) const { throw InputError(source_ + ": " + what); }

  /// "(x, y)": where node `n` is (an imported mesh's node indices are not
  /// its file's tags).
  std::string at(int32_t n) const {
    std::string where(1, '(');  // (appended, not "(" + ...: GCC 12 warns on that falsely)
    where += short_number(mesh_.x[n]);
    where += ", ";
    where += short_number(mesh_.y[n]);
    where += ')';
    return where;
  }

  /// "A, B and C": the ids of `elements`, the first ten of them.
  std::string ids(const std::vector<int32_t>& elements) const {
    std::string list;
    const std::size_t shown = std::min<std::size_t>(elements.size(), 10);
    for (std::size_t i = 0; i < shown; ++i)
      list += (i == 0                     ? ""
               : i + 1 == elements.size() ? " and "
                                          : ", ") +
              std::to_string(mesh_.triangle_ids[elements[i]]);
    return shown < elements.size() ? list + ", ..." : list;
  }

  /// Throws for the edge {v, u}, which two triangles run along the same way.
  [[noreturn]] void overlap_at_edge(int32_t v, int32_t u) const {
    std::vector<int32_t> users;
    for (const Turn& t : turns_)
      if (t.a == u || t.b == u) users.push_back(t.element);
    std::sort(users.begin(), users.end());
    const std::string edge = "edge from " + at(std::min(v, u)) + " to " + at(std::max(v, u));
    if (users.size() > 2)
      fail("elements " + ids(users) + " all share the " + edge +
           ", which two triangles at most can share: they overlap");
    fail("elements " + ids(users) + " lie on the same side of their common " + edge +
         ": they overlap");
  }

  // Each turn now begins and ends at its own node, so the turns link into
  // chains and rings; one fan is a single chain or ring. The triangle
  // (v, a, b) turns by atan2((a - v) x (b - v), (a - v) . (b - v)) in (0, pi).
  void check_fan(int32_t v) const {
    std::size_t heads = 0, head = 0;
    double angle = 0;
    for (std::size_t i = 0; i < turns_.size(); ++i) {
      if (!std::binary_search(ends_.begin(), ends_.end(), turns_[i].a)) ++heads, head = i;
      const int32_t a = turns_[i].a, b = turns_[i].b;
      const double ax = mesh_.x[a] - mesh_.x[v], ay = mesh_.y[a] - mesh_.y[v];
      const double bx = mesh_.x[b] - mesh_.x[v], by = mesh_.y[b] - mesh_.y[v];
      angle += std::atan2(ax * by - ay * bx, ax * bx + ay * by);
    }
    const auto turn_from = [&](int32_t a) -> std::ptrdiff_t {
      const auto it = std::lower_bound(turns_.begin(), turns_.end(), a,
                                       [](const Turn& t, int32_t x) { return t.a < x; });
      return it != turns_.end() && it->a == a ? it - turns_.begin() : -1;
    };
    std::size_t walked = 1;
    for (auto i = turn_from(turns_[head].b); i >= 0 && std::size_t(i) != head;
         i = turn_from(turns_[i].b))
      if (++walked > turns_.size()) break;
    std::vector<int32_t> elements;
    if (heads > 1 || walked != turns_.size() || angle > 2 * std::numbers::pi * (1 + 1e-9)) {
      for (const Turn& t : turns_) elements.push_back(t.element);
      std::sort(elements.begin(), elements.end());
    }
    if (heads > 1 || walked != turns_.size())
      fail("the triangles at the node " + at(v) + ", elements " + ids(elements) +
           ", do not form one fan: some meet the others only at that node, as a triangle laid "
           "across others does (or two pieces joined at one node)");
    if (!elements.empty())
      fail("the triangles at the node " + at(v) + ", elements " + ids(elements) + ", turn " +
           short_number(angle * 180 / std::numbers::pi) +
           " degrees about it, more than a full turn: "
           "they overlap");
  }

  const Mesh& mesh_;
  const std::string& source_;
  std::vector<std::size_t> first_;  ///< around_[first_[v], first_[v + 1]): the triangles at v
  std::vector<int32_t> around_;
  std::vector<Turn> turns_;    ///< at the node being checked, by a
  std::vector<int32_t> ends_;  ///< their b, sorted
};

}  // namespace

void check_no_overlap(const Mesh& mesh, const std::string& source) {
  FanCheck check(mesh, source);
  for (std::size_t v = 0; v < mesh.node_count(); ++v) check.check_node(int32_t(v));
}

}  // namespace fdem
