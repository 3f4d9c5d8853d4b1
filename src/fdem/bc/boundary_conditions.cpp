#include "fdem/bc/boundary_conditions.hpp"

#include <algorithm>
#include <cmath>
#include <map>

#include "fdem/core/error.hpp"
#include "fdem/io/key_suggestion.hpp"

namespace fdem {

const Boundary& find_boundary(const Mesh& mesh, const std::string& name, const std::string& key) {
  const auto it = mesh.boundaries.find(name);
  if (it != mesh.boundaries.end()) return it->second;
  std::string known;
  std::vector<std::string> names;
  for (const auto& [n, b] : mesh.boundaries) {
    known += (known.empty() ? "" : ", ") + n;
    names.push_back(n);
  }
  const auto guess = nearest_key(name, names);
  throw InputError(key + ": unknown boundary '" + name + "'" +
                   (guess ? " (did you mean '" + *guess + "'?)" : "") +
                   " (the mesh has: " + (known.empty() ? "none" : known) + ")");
}

namespace {

int component_index(const std::string& component) { return component == "x" ? 0 : 1; }

/// Size of the mesh along component `comp` [m].
double extent(const Mesh& mesh, int comp) {
  const auto& coord = comp == 0 ? mesh.x : mesh.y;
  const auto [lo, hi] = std::minmax_element(coord.begin(), coord.end());
  return *hi - *lo;
}

}  // namespace

BoundaryConditions::BoundaryConditions(const Case& c, const Mesh& mesh) {
  std::map<int32_t, int32_t> prescribed;  // dof -> waveform index (-1 = support)
  // (dof, ramp time) -> force: tractions with different ramps stay apart.
  std::map<std::pair<int32_t, double>, double> loads;
  for (std::size_t i = 0; i < c.boundary_conditions.size(); ++i) {
    const auto& bc = c.boundary_conditions[i];
    const std::string key = "boundary_conditions." + std::to_string(i);
    const Boundary& b = find_boundary(mesh, bc.boundary, key + ".boundary");
    if (bc.type == "fixed") {
      for (int32_t n : b.nodes) prescribed[2 * n] = prescribed[2 * n + 1] = -1;
    } else if (bc.type == "roller") {
      for (int32_t n : b.nodes) prescribed[2 * n + component_index(bc.component)] = -1;
    } else {
      // A uniform traction t on an edge of reference length l is the nodal
      // force t l / 2 on each end node (consistent load of a linear edge).
      for (const auto& e : b.edges) {
        const double l = std::hypot(mesh.x[e[1]] - mesh.x[e[0]], mesh.y[e[1]] - mesh.y[e[0]]);
        for (int32_t n : e)
          for (int comp = 0; comp < 2; ++comp) {
            loads[{2 * n + comp, bc.ramp_time}] += 0.5 * l * bc.traction[comp];
          }
      }
    }
  }
  for (std::size_t i = 0; i < c.excitation.size(); ++i) {
    const auto& ex = c.excitation[i];
    const std::string key = "excitation." + std::to_string(i);
    const Boundary& b = find_boundary(mesh, ex.boundary, key + ".boundary");
    const int comp = component_index(ex.component);
    waveforms_.push_back(make_waveform(ex, extent(mesh, comp)));
    for (int32_t n : b.nodes) prescribed[2 * n + comp] = int32_t(i);
  }
  waveform_values_.resize(waveforms_.size());
  for (const auto& [dof, w] : prescribed) {
    dofs_.push_back(dof);
    dof_waveform_.push_back(w);
  }
  for (const auto& [key, force] : loads) {
    const auto [dof, ramp] = key;
    if (force == 0.0 || prescribed.count(dof)) continue;
    loaded_dofs_.push_back(dof);
    load_.push_back(force);
    load_ramp_.push_back(ramp);
  }
}

void BoundaryConditions::apply_velocities(double t, double* v) {
  // Each waveform is evaluated once per call, not once per node.
  for (std::size_t w = 0; w < waveforms_.size(); ++w) waveform_values_[w] = waveforms_[w](t);
  for (std::size_t k = 0; k < dofs_.size(); ++k) {
    const int32_t w = dof_waveform_[k];
    v[dofs_[k]] = w < 0 ? 0.0 : waveform_values_[w];
  }
}

double BoundaryConditions::ramp(std::size_t k, double t) const {
  return load_ramp_[k] > 0 ? std::min(t / load_ramp_[k], 1.0) : 1.0;
}

void BoundaryConditions::add_tractions(double t, double* f) const {
  for (std::size_t k = 0; k < loaded_dofs_.size(); ++k) f[loaded_dofs_[k]] += ramp(k, t) * load_[k];
}

double BoundaryConditions::traction_power(double t, const double* v, const double* v_prev) const {
  double p = 0;
  for (std::size_t k = 0; k < loaded_dofs_.size(); ++k) {
    const int32_t d = loaded_dofs_[k];
    p += ramp(k, t) * load_[k] * 0.5 * (v[d] + v_prev[d]);
  }
  return p;
}

}  // namespace fdem
