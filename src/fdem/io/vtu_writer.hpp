#pragma once
/// \file VTK UnstructuredGrid (.vtu) files and the .pvd series ParaView
/// opens.
#include <string>
#include <vector>

#include "fdem/io/binary_stream.hpp"
#include "fdem/mesh/mesh.hpp"

namespace fdem {

/// A field to write: `components` values per point (or per cell), flat.
struct VtuField {
  std::string name;
  int components = 1;
  const std::vector<double>* values = nullptr;
};

/// Writes `mesh` as a .vtu file, with the points at the reference positions
/// plus `displacement` when given (2 values per node), and the given point
/// and cell fields. Throws OutputError naming `path`.
void write_vtu(const std::string& path, const Mesh& mesh,
               const std::vector<double>* displacement,
               const std::vector<VtuField>& point_fields,
               const std::vector<VtuField>& cell_fields);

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
