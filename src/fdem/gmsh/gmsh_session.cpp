#include "fdem/gmsh/gmsh_session.hpp"

#include <dlfcn.h>
#include <gmsh.h>
#include <omp.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <exception>
#include <numeric>
#include <sstream>
#include <unordered_map>

#include "fdem/core/error.hpp"

namespace fdem {

namespace {

std::mutex gmsh_mutex;

/// Gmsh's own name of an element type, e.g. "Quadrilateral 4".
std::string element_name(int type) {
  std::string name;
  int dim = 0, order = 0, num_nodes = 0, num_primary = 0;
  std::vector<double> local;
  gmsh::model::mesh::getElementProperties(type, name, dim, order, num_nodes, local, num_primary);
  return name + " (type " + std::to_string(type) + ")";
}

std::string number(double v) {
  std::ostringstream s;
  s << v;
  return s.str();
}

std::string physical_name(int dim, int tag) {
  std::string name;
  gmsh::model::getPhysicalName(dim, tag, name);
  if (!name.empty()) return name;
  return (dim == 1 ? "curve" : "surface") + std::to_string(tag);
}

/// FLTK 1.3, which Gmsh loads, reads and then rewrites its preference files
/// (/etc/fltk/fltk.org/fltk.prefs and $HOME/.fltk/fltk.org/fltk.prefs) the
/// first time one of its options is set, and gmsh::initialize sets one (for
/// General.Tooltips). No option or environment variable of Gmsh or FLTK 1.3
/// turns that off, so this marks FLTK's options as already read
/// (Fl::options_read_, a static member of FLTK's class Fl): FLTK then never
/// opens those files. fdem opens no window, so FLTK's options do not matter.
/// Nothing happens in a process without FLTK 1.3 (a Gmsh built without it).
void keep_fltk_from_its_preference_files() {
  void* fltk = dlopen("libfltk.so.1.3", RTLD_LAZY | RTLD_NOLOAD);  // loaded with Gmsh, if at all
  if (!fltk) return;
  if (auto* read = static_cast<unsigned char*>(dlsym(fltk, "_ZN2Fl13options_read_E"))) *read = 1;
  dlclose(fltk);  // returns the reference that dlopen took
}

}  // namespace

GmshSession::GmshSession() : lock_(gmsh_mutex), caller_threads_(omp_get_max_threads()) {
  // No gmshrc: the mesh must not depend on the user's Gmsh preferences; and
  // no FLTK preference file written outside the output folder.
  keep_fltk_from_its_preference_files();
  gmsh::initialize(0, nullptr, false);
  try {
    gmsh::option::setNumber("General.Terminal", 0);
    gmsh::option::setNumber("General.NumThreads", 1);
    // gmsh::finalize removes $HOME/ + General.TmpFileName (".gmsh-tmp", the
    // scratch file of Gmsh's own GUI and parser). Empty, that path is the
    // home folder itself, which unlink never removes.
    gmsh::option::setString("General.TmpFileName", "");
  } catch (...) {
    gmsh::finalize();
    omp_set_num_threads(caller_threads_);
    throw;
  }
}

GmshSession::~GmshSession() {
  try {
    gmsh::finalize();
  } catch (...) {
    // A destructor must not throw; nothing useful can be done here.
  }
  // General.NumThreads calls omp_set_num_threads inside Gmsh: give the
  // caller its own thread count back, or the solver would run on one.
  omp_set_num_threads(caller_threads_);
}

void rethrow_as_input_error(const std::string& context) {
  try {
    throw;
  } catch (const InputError&) {
    throw;
  } catch (const std::string& message) {
    throw InputError(context + message);
  } catch (const std::exception& e) {
    throw InputError(context + e.what());
  } catch (...) {
    throw InputError(context + "unknown Gmsh error");
  }
}

Mesh read_gmsh_model(const std::string& source) {
  Mesh mesh;
  std::vector<int> types;
  std::vector<std::vector<std::size_t>> element_tags, element_nodes;

  gmsh::model::mesh::getElements(types, element_tags, element_nodes, 3, -1);
  for (std::size_t t = 0; t < types.size(); ++t)
    if (!element_tags[t].empty())
      throw InputError(source + ": element " + std::to_string(element_tags[t][0]) + " is a 3D " +
                       element_name(types[t]) + "; fdem is 2D and accepts only 3-node triangles");

  // Nodes, in tag order so that the indices do not depend on Gmsh's storage.
  std::vector<std::size_t> node_tags;
  std::vector<double> coord, parametric;
  gmsh::model::mesh::getNodes(node_tags, coord, parametric, -1, -1, false, false);
  std::vector<std::size_t> order(node_tags.size());
  std::iota(order.begin(), order.end(), std::size_t{0});
  std::sort(order.begin(), order.end(),
            [&](std::size_t a, std::size_t b) { return node_tags[a] < node_tags[b]; });
  std::unordered_map<std::size_t, int32_t> node_index;
  node_index.reserve(node_tags.size());
  mesh.x.reserve(order.size());
  mesh.y.reserve(order.size());
  double z_min = 0, z_max = 0;
  for (std::size_t k : order) {
    if (!node_index.emplace(node_tags[k], static_cast<int32_t>(mesh.x.size())).second)
      continue;  // a node listed twice: keep its first occurrence
    mesh.x.push_back(coord[3 * k]);
    mesh.y.push_back(coord[3 * k + 1]);
    const double z = coord[3 * k + 2];
    z_min = mesh.x.size() == 1 ? z : std::min(z_min, z);
    z_max = mesh.x.size() == 1 ? z : std::max(z_max, z);
  }
  if (!mesh.x.empty()) {
    const auto [x_lo, x_hi] = std::minmax_element(mesh.x.begin(), mesh.x.end());
    const auto [y_lo, y_hi] = std::minmax_element(mesh.y.begin(), mesh.y.end());
    const double extent = std::max(*x_hi - *x_lo, *y_hi - *y_lo);
    if (z_max - z_min > 1e-9 * extent)
      throw InputError(source + ": the mesh is not planar (z spans " + number(z_min) + " to " +
                       number(z_max) + "); fdem is 2D and needs a mesh in a plane z = const");
  }
  auto index_of = [&](std::size_t node_tag, std::size_t element_tag) {
    const auto it = node_index.find(node_tag);
    if (it == node_index.end())
      throw InputError(source + ": element " + std::to_string(element_tag) + " references node " +
                       std::to_string(node_tag) + ", which the file does not define");
    return it->second;
  };

  // Triangles, in tag order (as the nodes) whatever the entities' order.
  gmsh::model::mesh::getElements(types, element_tags, element_nodes, 2, -1);
  std::vector<std::pair<std::size_t, std::array<int32_t, 3>>> tagged;
  for (std::size_t t = 0; t < types.size(); ++t) {
    if (element_tags[t].empty()) continue;
    if (types[t] != 2)
      throw InputError(source + ": element " + std::to_string(element_tags[t][0]) + " is a " +
                       element_name(types[t]) + "; only 3-node triangles (type 2) are accepted");
    for (std::size_t e = 0; e < element_tags[t].size(); ++e) {
      const std::size_t tag = element_tags[t][e];
      tagged.push_back(
          {tag,
           {index_of(element_nodes[t][3 * e], tag), index_of(element_nodes[t][3 * e + 1], tag),
            index_of(element_nodes[t][3 * e + 2], tag)}});
    }
  }
  std::sort(tagged.begin(), tagged.end());
  std::unordered_map<std::size_t, int32_t> element_index;
  element_index.reserve(tagged.size());
  for (const auto& [tag, triangle] : tagged) {
    element_index.emplace(tag, static_cast<int32_t>(mesh.triangles.size()));
    mesh.triangle_ids.push_back(static_cast<int64_t>(tag));
    mesh.triangles.push_back(triangle);
  }

  gmsh::vectorpair groups;
  std::vector<int> entities;

  // Physical surfaces -> regions.
  gmsh::model::getPhysicalGroups(groups, 2);
  for (const auto& [dim, tag] : groups) {
    auto& region = mesh.regions[physical_name(dim, tag)];
    gmsh::model::getEntitiesForPhysicalGroup(dim, tag, entities);
    for (int entity : entities) {
      gmsh::model::mesh::getElements(types, element_tags, element_nodes, dim, entity);
      for (std::size_t t = 0; t < types.size(); ++t) {
        if (types[t] != 2) continue;  // already rejected above if non-empty
        for (std::size_t element_tag : element_tags[t])
          region.push_back(element_index.at(element_tag));
      }
    }
    std::sort(region.begin(), region.end());
    region.erase(std::unique(region.begin(), region.end()), region.end());
  }

  // Physical curves -> boundaries, from their 2-node line elements.
  gmsh::model::getPhysicalGroups(groups, 1);
  for (const auto& [dim, tag] : groups) {
    const std::string name = physical_name(dim, tag);
    Boundary& boundary = mesh.boundaries[name];
    gmsh::model::getEntitiesForPhysicalGroup(dim, tag, entities);
    for (int entity : entities) {
      gmsh::model::mesh::getElements(types, element_tags, element_nodes, dim, entity);
      for (std::size_t t = 0; t < types.size(); ++t) {
        if (element_tags[t].empty()) continue;
        if (types[t] != 1)
          throw InputError(source + ": curve '" + name + "' has element " +
                           std::to_string(element_tags[t][0]) + ", a " + element_name(types[t]) +
                           "; only 2-node lines (type 1) are accepted");
        for (std::size_t e = 0; e < element_tags[t].size(); ++e) {
          const std::size_t element_tag = element_tags[t][e];
          boundary.edges.push_back({index_of(element_nodes[t][2 * e], element_tag),
                                    index_of(element_nodes[t][2 * e + 1], element_tag)});
        }
      }
    }
    for (const auto& edge : boundary.edges)
      boundary.nodes.insert(boundary.nodes.end(), edge.begin(), edge.end());
    std::sort(boundary.nodes.begin(), boundary.nodes.end());
    boundary.nodes.erase(std::unique(boundary.nodes.begin(), boundary.nodes.end()),
                         boundary.nodes.end());
  }
  return mesh;
}

}  // namespace fdem
