#include "fdem/io/vtu_writer.hpp"

#include <charconv>

#include "fdem/io/atomic_file.hpp"

namespace fdem {

namespace {

void append_number(std::string& out, double value) {
  char buf[32];
  const auto r = std::to_chars(buf, buf + sizeof buf, value, std::chars_format::general, 17);
  out.append(buf, r.ptr);
  out += ' ';
}

/// One <DataArray>; 2-component fields are padded to 3 so that ParaView
/// treats them as vectors.
void append_array(std::string& out, const VtuField& field, std::size_t count) {
  const int shown = field.components == 2 ? 3 : field.components;
  out += "<DataArray type=\"Float64\" Name=\"" + field.name + "\" NumberOfComponents=\"" +
         std::to_string(shown) + "\" format=\"ascii\">\n";
  const auto& v = *field.values;
  for (std::size_t i = 0; i < count; ++i) {
    for (int c = 0; c < field.components; ++c) append_number(out, v[i * field.components + c]);
    if (field.components == 2) out += "0 ";
    out += '\n';
  }
  out += "</DataArray>\n";
}

}  // namespace

void write_vtu(const std::string& path, const Mesh& mesh, const std::vector<double>* displacement,
               const std::vector<VtuField>& point_fields,
               const std::vector<VtuField>& cell_fields) {
  const std::size_t nn = mesh.node_count(), ne = mesh.element_count();
  std::string out;
  out.reserve(64 * (nn + ne));
  out += "<?xml version=\"1.0\"?>\n<VTKFile type=\"UnstructuredGrid\" version=\"1.0\" "
         "byte_order=\"LittleEndian\">\n<UnstructuredGrid>\n<Piece NumberOfPoints=\"" +
         std::to_string(nn) + "\" NumberOfCells=\"" + std::to_string(ne) + "\">\n";
  out += "<Points>\n<DataArray type=\"Float64\" NumberOfComponents=\"3\" format=\"ascii\">\n";
  for (std::size_t n = 0; n < nn; ++n) {
    const double dx = displacement ? (*displacement)[2 * n] : 0.0;
    const double dy = displacement ? (*displacement)[2 * n + 1] : 0.0;
    append_number(out, mesh.x[n] + dx);
    append_number(out, mesh.y[n] + dy);
    out += "0\n";
  }
  out += "</DataArray>\n</Points>\n<Cells>\n";
  out += "<DataArray type=\"Int64\" Name=\"connectivity\" format=\"ascii\">\n";
  for (const auto& t : mesh.triangles)
    out += std::to_string(t[0]) + ' ' + std::to_string(t[1]) + ' ' + std::to_string(t[2]) + '\n';
  out += "</DataArray>\n<DataArray type=\"Int64\" Name=\"offsets\" format=\"ascii\">\n";
  for (std::size_t e = 0; e < ne; ++e) out += std::to_string(3 * (e + 1)) + '\n';
  out += "</DataArray>\n<DataArray type=\"UInt8\" Name=\"types\" format=\"ascii\">\n";
  for (std::size_t e = 0; e < ne; ++e) out += "5\n";  // VTK_TRIANGLE
  out += "</DataArray>\n</Cells>\n<PointData>\n";
  for (const auto& f : point_fields) append_array(out, f, nn);
  out += "</PointData>\n<CellData>\n";
  for (const auto& f : cell_fields) append_array(out, f, ne);
  out += "</CellData>\n</Piece>\n</UnstructuredGrid>\n</VTKFile>\n";
  write_file_atomic(path, out);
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
