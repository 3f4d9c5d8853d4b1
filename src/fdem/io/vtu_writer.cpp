#include "fdem/io/vtu_writer.hpp"

#include <array>
#include <bit>
#include <charconv>
#include <type_traits>

#include "fdem/io/atomic_file.hpp"

namespace fdem {

namespace {

void append_number(std::string& out, double value) {
  char buf[32];
  const auto r = std::to_chars(buf, buf + sizeof buf, value, std::chars_format::general, 17);
  out.append(buf, r.ptr);
  out += ' ';
}

template <class T>
constexpr const char* vtk_type() {
  if constexpr (std::is_same_v<T, double>) return "Float64";
  if constexpr (std::is_same_v<T, int64_t>) return "Int64";
  if constexpr (std::is_same_v<T, int32_t>) return "Int32";
  if constexpr (std::is_same_v<T, uint8_t>) return "UInt8";
}

constexpr const char* kTensorComponents[6] = {"XX", "YY", "ZZ", "XY", "YZ", "XZ"};

/// The <DataArray> elements of a piece and their appended block: each
/// array's bytes follow a UInt64 count of them (header_type="UInt64"), at
/// the offset its element gives from the block's start.
class Appended {
 public:
  /// Adds an array of `values`, `components` to a tuple; `padded` 2-vectors
  /// get a z = 0 (written as 3 components). A field-data array (`field`)
  /// says its number of tuples, which a piece's arrays take from the piece.
  template <class T>
  void array(std::string& xml, const std::string& name, int components, std::span<const T> values,
             bool padded = false, bool field = false) {
    const int written = padded ? 3 : components;
    const std::size_t tuples = values.size() / std::size_t(components);
    xml += "<DataArray type=\"" + std::string(vtk_type<T>()) + "\"";
    if (!name.empty()) xml += " Name=\"" + name + "\"";
    xml += " NumberOfComponents=\"" + std::to_string(written) + "\"";
    if (field) xml += " NumberOfTuples=\"" + std::to_string(tuples) + "\"";
    if (components == 6)
      for (int c = 0; c < 6; ++c)
        xml += " ComponentName" + std::to_string(c) + "=\"" + kTensorComponents[c] + "\"";
    xml += " format=\"appended\" offset=\"" + std::to_string(data_.size()) + "\"/>\n";
    put(uint64_t(tuples * std::size_t(written) * sizeof(T)));
    if (!padded) {
      data_.append(reinterpret_cast<const char*>(values.data()), values.size_bytes());
      return;
    }
    for (std::size_t i = 0; i < tuples; ++i) {
      put(values[2 * i]);
      put(values[2 * i + 1]);
      put(T(0));
    }
  }
  /// A String array of `names` (field data): each name and its NUL.
  void names(std::string& xml, const std::string& name, const std::vector<std::string>& names) {
    xml += "<Array type=\"String\" Name=\"" + name + "\" NumberOfTuples=\"" +
           std::to_string(names.size()) + "\" format=\"appended\" offset=\"" +
           std::to_string(data_.size()) + "\"/>\n";
    std::size_t bytes = 0;
    for (const std::string& n : names) bytes += n.size() + 1;
    put(uint64_t(bytes));
    for (const std::string& n : names) data_.append(n.c_str(), n.size() + 1);
  }
  const std::string& data() const { return data_; }

 private:
  template <class T>
  void put(T value) {
    data_.append(reinterpret_cast<const char*>(&value), sizeof value);
  }
  std::string data_;
};

void field_arrays(std::string& xml, Appended& block, const std::vector<VtuField>& fields) {
  for (const VtuField& f : fields)
    std::visit([&](auto values) { block.array(xml, f.name, f.components, values,
                                              f.components == 2); },
               f.values);
}

std::string attribute(const char* which, const std::string& name) {
  return name.empty() ? "" : std::string(" ") + which + "=\"" + name + "\"";
}

}  // namespace

void write_vtu(const std::string& path, const Mesh& mesh, const MeshTags& tags,
               const VtuContent& content) {
  const std::size_t nn = mesh.node_count(), ne = mesh.element_count();
  static_assert(sizeof(std::array<int32_t, 3>) == 3 * sizeof(int32_t));
  Appended block;
  std::string xml = "<?xml version=\"1.0\"?>\n<VTKFile type=\"UnstructuredGrid\" version=\"1.0\" "
                    "byte_order=\"";
  xml += std::endian::native == std::endian::little ? "LittleEndian" : "BigEndian";
  xml += "\" header_type=\"UInt64\">\n<UnstructuredGrid>\n<FieldData>\n";
  if (content.time) {
    const double t = *content.time;
    block.array(xml, "TimeValue", 1, std::span<const double>(&t, 1), false, true);
  }
  block.names(xml, "region_names", tags.region_names);
  block.names(xml, "boundary_names", tags.boundary_names);
  block.names(xml, "crack_names", tags.crack_names);
  xml += "</FieldData>\n<Piece NumberOfPoints=\"" + std::to_string(nn) + "\" NumberOfCells=\"" +
         std::to_string(ne) + "\">\n<Points>\n";
  std::vector<double> points(3 * nn);
  for (std::size_t n = 0; n < nn; ++n) {
    points[3 * n] = mesh.x[n];
    points[3 * n + 1] = mesh.y[n];
  }
  block.array(xml, "", 3, std::span<const double>(points));
  xml += "</Points>\n<Cells>\n";
  block.array(xml, "connectivity", 1,
              std::span<const int32_t>(reinterpret_cast<const int32_t*>(mesh.triangles.data()), 3 * ne));
  std::vector<int64_t> offsets(ne);
  for (std::size_t e = 0; e < ne; ++e) offsets[e] = int64_t(3 * (e + 1));
  block.array(xml, "offsets", 1, std::span<const int64_t>(offsets));
  const std::vector<uint8_t> types(ne, 5);  // VTK_TRIANGLE
  block.array(xml, "types", 1, std::span<const uint8_t>(types));
  xml += "</Cells>\n<PointData" + attribute("Vectors", content.point_vectors) + ">\n";
  field_arrays(xml, block, content.point_fields);
  block.array(xml, "boundary", 1, std::span<const int32_t>(tags.boundary));
  block.array(xml, "crack", 1, std::span<const int32_t>(tags.crack));
  block.array(xml, "crack_face", 1, std::span<const int32_t>(tags.crack_face));
  xml += "</PointData>\n<CellData" + attribute("Tensors", content.cell_tensors) +
         attribute("Scalars", content.cell_scalars) + ">\n";
  field_arrays(xml, block, content.cell_fields);
  block.array(xml, "region", 1, std::span<const int32_t>(tags.region));
  xml += "</CellData>\n</Piece>\n</UnstructuredGrid>\n<AppendedData encoding=\"raw\">\n_";
  xml += block.data();
  xml += "\n</AppendedData>\n</VTKFile>\n";
  write_file_atomic(path, xml);
}

PvdSeries::PvdSeries(std::string path) : path_(std::move(path)) {}

void PvdSeries::add(double t, const std::string& vtu_file) {
  entries_.emplace_back(t, vtu_file);
  write();
}

void PvdSeries::save(BinaryWriter& out) const {
  out.put(uint64_t(entries_.size()));
  for (const auto& [time, file] : entries_) {
    out.put(time);
    out.put(file);
  }
}

void PvdSeries::load(BinaryReader& in) {
  entries_.resize(std::size_t(in.get<uint64_t>()));
  for (auto& [time, file] : entries_) {
    time = in.get<double>();
    file = in.get_string();
  }
}

std::vector<std::string> PvdSeries::files() const {
  std::vector<std::string> out;
  for (const auto& entry : entries_) out.push_back(entry.second);
  return out;
}

void PvdSeries::write() const {
  std::string out =
      "<?xml version=\"1.0\"?>\n<VTKFile type=\"Collection\" version=\"1.0\">\n<Collection>\n";
  for (const auto& [time, file] : entries_) {
    std::string ts;
    append_number(ts, time);
    ts.pop_back();
    out += "<DataSet timestep=\"" + ts + "\" part=\"0\" file=\"" + file + "\"/>\n";
  }
  out += "</Collection>\n</VTKFile>\n";
  write_file_atomic(path_, out);
}

}  // namespace fdem
