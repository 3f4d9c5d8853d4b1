#pragma once
/// \file VTK UnstructuredGrid (.vtu) files and the .pvd series ParaView
/// opens (docs/vtu-fields.md).
#include <cstdint>
#include <optional>
#include <span>
#include <string>
#include <variant>
#include <vector>

#include "fdem/io/binary_stream.hpp"
#include "fdem/mesh/mesh.hpp"
#include "fdem/mesh/mesh_tags.hpp"

namespace fdem {

/// A field to write: `components` values per point (or per cell), flat.
/// Two components are written as a 3-vector (z = 0), so that ParaView
/// treats them as vectors; six as a symmetric tensor (XX, YY, ZZ, XY, YZ,
/// XZ, VTK's order).
struct VtuField {
  std::string name;
  int components = 1;
  std::variant<std::span<const double>, std::span<const int32_t>, std::span<const uint8_t>>
      values;
};

/// What a .vtu file holds besides the mesh and its tags.
struct VtuContent {
  std::optional<double> time;        ///< t [s], as field data TimeValue
  std::vector<VtuField> point_fields;
  std::vector<VtuField> cell_fields;
  std::string point_vectors;  ///< the point field ParaView takes as the vectors ("" none)
  std::string cell_tensors;   ///< the cell field taken as the tensors ("" none)
  std::string cell_scalars;   ///< the cell field taken as the scalars ("" none)
};

/// Writes `mesh` as a .vtu file: the points at the reference positions,
/// the triangles, the tags (cell data region, point data boundary, crack
/// and crack_face, their names as field data) and `content`, every array in
/// one raw appended block (UInt64 headers, the host's byte order). Throws
/// OutputError naming `path`.
void write_vtu(const std::string& path, const Mesh& mesh, const MeshTags& tags,
               const VtuContent& content);

/// A .pvd collection: a time series of .vtu files.
class PvdSeries {
 public:
  /// `path` is the .pvd file; it is rewritten whole after each `add`, so
  /// it is always a valid file.
  explicit PvdSeries(std::string path);
  /// Records `vtu_file` (relative to the .pvd's folder) at time `t` [s].
  void add(double t, const std::string& vtu_file);
  /// Writes the entries so far (checkpoints).
  void save(BinaryWriter& out) const;
  /// Reads what save() wrote.
  void load(BinaryReader& in);
  /// Rewrites the .pvd file with the entries so far.
  void write() const;
  /// The .vtu files of the entries, in order.
  std::vector<std::string> files() const;

 private:
  std::string path_;
  std::vector<std::pair<double, std::string>> entries_;
};

}  // namespace fdem
