#include "io/vtk_series.hpp"

#include <stdexcept>

#include "util/atomic_file.hpp"
#include "util/number_format.hpp"

namespace myofem::io {

namespace {

constexpr int vtk_line = 3;
constexpr int vtk_quadratic_hexahedron = 25;

/// vtkQuadraticHexahedron's parametric coordinates (in [0, 1]) times 2 minus 1.
constexpr int vtk_natural[20][3] = {
    {-1, -1, -1}, {1, -1, -1}, {1, 1, -1}, {-1, 1, -1}, {-1, -1, 1}, {1, -1, 1}, {1, 1, 1},
    {-1, 1, 1},   {0, -1, -1}, {1, 0, -1}, {0, 1, -1},  {-1, 0, -1}, {0, -1, 1}, {1, 0, 1},
    {0, 1, 1},    {-1, 0, 1},  {-1, -1, 0}, {1, -1, 0}, {1, 1, 0},   {-1, 1, 0}};

std::array<int, 20> derive_order() {
  std::array<int, 20> order{};
  for (int j = 0; j < 20; ++j) {
    order[j] = -1;
    for (int i = 0; i < fem::hex20::num_nodes; ++i) {
      const auto& ours = fem::hex20::natural_coords[i];
      if (ours[0] == vtk_natural[j][0] && ours[1] == vtk_natural[j][1] && ours[2] == vtk_natural[j][2]) order[j] = i;
    }
    if (order[j] < 0) throw std::logic_error("vtk_hex20_order: no node at VTK's natural point");
  }
  return order;
}

// doubles that read back as the same bits
std::string real(double value) { return format_number(value, round_trip_digits); }

void write_vectors(std::ostream& out, const std::string& name, const Eigen::VectorXd& values) {
  out << "        <DataArray type=\"Float64\" Name=\"" << name << "\" NumberOfComponents=\"3\" format=\"ascii\">\n";
  for (Eigen::Index i = 0; i < values.size(); i += 3)
    out << "          " << real(values[i]) << ' ' << real(values[i + 1]) << ' ' << real(values[i + 2]) << '\n';
  out << "        </DataArray>\n";
}

void write_cells(std::ostream& out, const VtuFrame& frame) {
  const auto& order = vtk_hex20_order();
  const auto& hexes = *frame.hexes;
  out << "      <Cells>\n        <DataArray type=\"Int64\" Name=\"connectivity\" format=\"ascii\">\n";
  for (Eigen::Index e = 0; e < hexes.rows(); ++e) {
    out << "         ";
    for (int j = 0; j < 20; ++j) out << ' ' << hexes(e, order[j]);
    out << '\n';
  }
  for (const auto& [a, b] : frame.lines) out << "          " << a << ' ' << b << '\n';
  out << "        </DataArray>\n        <DataArray type=\"Int64\" Name=\"offsets\" format=\"ascii\">\n";
  long offset = 0;
  for (Eigen::Index e = 0; e < hexes.rows(); ++e) out << "          " << (offset += 20) << '\n';
  for (std::size_t l = 0; l < frame.lines.size(); ++l) out << "          " << (offset += 2) << '\n';
  out << "        </DataArray>\n        <DataArray type=\"UInt8\" Name=\"types\" format=\"ascii\">\n";
  for (Eigen::Index e = 0; e < hexes.rows(); ++e) out << "          " << vtk_quadratic_hexahedron << '\n';
  for (std::size_t l = 0; l < frame.lines.size(); ++l) out << "          " << vtk_line << '\n';
  out << "        </DataArray>\n      </Cells>\n";
}

void write_cell_data(std::ostream& out, const VtuFrame& frame) {
  out << "      <CellData>\n";
  for (const auto& array : frame.cell_data) {
    out << "        <DataArray type=\"Float64\" Name=\"" << array.name << "\" format=\"ascii\">\n";
    for (double v : array.hex_values) out << "          " << real(v) << '\n';
    for (double v : array.line_values) out << "          " << real(v) << '\n';
    out << "        </DataArray>\n";
  }
  out << "      </CellData>\n";
}

}  // namespace

const std::array<int, 20>& vtk_hex20_order() {
  static const std::array<int, 20> order = derive_order();
  return order;
}

void write_vtu(const std::string& path, const VtuFrame& frame) {
  const Eigen::Index num_points = frame.points->size() / 3;
  const std::size_t num_cells = static_cast<std::size_t>(frame.hexes->rows()) + frame.lines.size();
  for (const auto& array : frame.cell_data)
    if (array.hex_values.size() != static_cast<std::size_t>(frame.hexes->rows()) || array.line_values.size() != frame.lines.size())
      throw std::invalid_argument("write_vtu: cell array " + array.name + " has the wrong length");
  write_file_atomically(path, [&](std::ostream& out) {
    out << "<?xml version=\"1.0\"?>\n"
        << "<VTKFile type=\"UnstructuredGrid\" version=\"1.0\" byte_order=\"LittleEndian\" header_type=\"UInt64\">\n"
        << "  <UnstructuredGrid>\n"
        << "    <FieldData>\n"
        << "      <DataArray type=\"Float64\" Name=\"TimeValue\" NumberOfTuples=\"1\" format=\"ascii\">" << real(frame.time)
        << "</DataArray>\n"
        << "    </FieldData>\n"
        << "    <Piece NumberOfPoints=\"" << num_points << "\" NumberOfCells=\"" << num_cells << "\">\n"
        << "      <PointData Vectors=\"displacement\">\n";
    for (const auto& array : frame.point_data) write_vectors(out, array.name, *array.values);
    out << "      </PointData>\n";
    write_cell_data(out, frame);
    out << "      <Points>\n";
    write_vectors(out, "Points", *frame.points);
    out << "      </Points>\n";
    write_cells(out, frame);
    out << "    </Piece>\n  </UnstructuredGrid>\n</VTKFile>\n";
  });
}

void write_pvd(const std::string& path, const std::vector<std::pair<double, std::string>>& datasets) {
  write_file_atomically(path, [&](std::ostream& out) {
    out << "<?xml version=\"1.0\"?>\n<VTKFile type=\"Collection\" version=\"0.1\" byte_order=\"LittleEndian\">\n"
        << "  <Collection>\n";
    for (const auto& [time, file] : datasets)
      out << "    <DataSet timestep=\"" << real(time) << "\" group=\"\" part=\"0\" file=\"" << file << "\"/>\n";
    out << "  </Collection>\n</VTKFile>\n";
  });
}

}  // namespace myofem::io
