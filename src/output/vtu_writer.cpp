#include "output/vtu_writer.hpp"

#include <cstdint>
#include <cstdio>
#include <cstring>

#include "core/collective.hpp"
#include "core/error.hpp"
#include "core/mpi_utils.hpp"

namespace fempd {

namespace {

// One array of the appended block: its XML attributes and its raw bytes.
struct Array {
  std::string type, name;
  int components = 1;
  std::vector<unsigned char> bytes;
};

template <class T>
Array make_array(const std::string& type, const std::string& name, int components, const std::vector<T>& v) {
  Array a{type, name, components, std::vector<unsigned char>(v.size() * sizeof(T))};
  if (!v.empty()) std::memcpy(a.bytes.data(), v.data(), a.bytes.size());
  return a;
}

// A dim-component field as three components (VTK's vectors are 3D).
std::vector<double> as_xyz(const std::vector<double>& v, int dim, GO n) {
  std::vector<double> out(3 * n, 0.0);
  for (GO k = 0; k < n; ++k)
    for (int c = 0; c < dim; ++c) out[3 * k + c] = v[k * dim + c];
  return out;
}

void write_xml_arrays(std::FILE* out, const std::vector<Array>& arrays, std::size_t begin, std::size_t end,
                      std::uint64_t& offset) {
  for (std::size_t i = begin; i < end; ++i) {
    const Array& a = arrays[i];
    std::fprintf(out, "<DataArray type=\"%s\"%s%s%s NumberOfComponents=\"%d\" format=\"appended\" offset=\"%llu\"/>\n",
                 a.type.c_str(), a.name.empty() ? "" : " Name=\"", a.name.c_str(), a.name.empty() ? "" : "\"",
                 a.components, (unsigned long long)offset);
    offset += sizeof(std::uint64_t) + a.bytes.size();
  }
}

bool write_piece(const std::string& path, const GridDesc& grid, const NodePiece& p) {
  const GO n = p.num_nodes();
  const std::size_t n_cells = p.cells.size();
  const int per_cell = p.cell_node_count();
  std::vector<int> fem(n_cells);
  std::vector<std::int64_t> conn(n_cells * per_cell), offsets(n_cells);
  for (std::size_t c = 0; c < n_cells; ++c) {
    GO nodes[NodePiece::kMaxCellNodes];
    p.cell_nodes(grid, c, nodes);
    for (int k = 0; k < per_cell; ++k) conn[c * per_cell + k] = nodes[k];
    offsets[c] = std::int64_t((c + 1) * per_cell);
    fem[c] = p.fem_element(grid, c);
  }
  // Nodes past the owned band repeat the next piece's first nodes: marked as
  // duplicates (vtkGhostType bit 1), so that ParaView counts each node once.
  std::vector<std::uint8_t> ghost(n);
  for (GO k = 0; k < n; ++k) ghost[k] = p.duplicate(k) ? 1 : 0;
  std::vector<double> points(3 * n, 0.0);
  for (GO k = 0; k < n; ++k) points[3 * k] = p.x[k], points[3 * k + 1] = p.y[k], points[3 * k + 2] = p.z[k];

  std::vector<Array> arrays;  // point data, cell data, points, cells: in this order
  arrays.push_back(make_array("Int32", "region", 1, p.is_pd));
  arrays.push_back(make_array("UInt8", "vtkGhostType", 1, ghost));
  arrays.push_back(make_array("Float64", "damage", 1, p.damage));
  const auto fields = p.fields();
  for (int a = 0; a < NodePiece::kFields; ++a)
    arrays.push_back(make_array("Float64", NodePiece::kFieldNames[a], 3, as_xyz(*fields[a], p.dim, n)));
  arrays.push_back(make_array("Int32", "fem_element", 1, fem));
  arrays.push_back(make_array("Float64", "", 3, points));
  arrays.push_back(make_array("Int64", "connectivity", 1, conn));
  arrays.push_back(make_array("Int64", "offsets", 1, offsets));
  // VTK_LINE, VTK_QUAD, VTK_HEXAHEDRON.
  const std::uint8_t type = p.dim == 1 ? 3 : p.dim == 2 ? 9 : 12;
  arrays.push_back(make_array("UInt8", "types", 1, std::vector<std::uint8_t>(n_cells, type)));

  std::FILE* out = std::fopen(path.c_str(), "wb");
  if (!out) return false;
  std::uint64_t offset = 0;
  std::fprintf(out, "<?xml version=\"1.0\"?>\n<VTKFile type=\"UnstructuredGrid\" version=\"1.0\" "
                    "byte_order=\"LittleEndian\" header_type=\"UInt64\">\n<UnstructuredGrid>\n");
  std::fprintf(out, "<Piece NumberOfPoints=\"%lld\" NumberOfCells=\"%zu\">\n", (long long)n, n_cells);
  std::fprintf(out, "<PointData Scalars=\"region\" Vectors=\"displacement\">\n");
  const std::size_t point_data = 3 + NodePiece::kFields;  // region, ghost, damage, the fields
  write_xml_arrays(out, arrays, 0, point_data, offset);
  std::fprintf(out, "</PointData>\n<CellData>\n");
  write_xml_arrays(out, arrays, point_data, point_data + 1, offset);
  std::fprintf(out, "</CellData>\n<Points>\n");
  write_xml_arrays(out, arrays, point_data + 1, point_data + 2, offset);
  std::fprintf(out, "</Points>\n<Cells>\n");
  write_xml_arrays(out, arrays, point_data + 2, point_data + 5, offset);
  std::fprintf(out, "</Cells>\n</Piece>\n</UnstructuredGrid>\n<AppendedData encoding=\"raw\">\n_");
  for (const Array& a : arrays) {
    const std::uint64_t bytes = a.bytes.size();
    std::fwrite(&bytes, sizeof bytes, 1, out);
    if (bytes) std::fwrite(a.bytes.data(), 1, bytes, out);
  }
  std::fprintf(out, "\n</AppendedData>\n</VTKFile>\n");
  const bool ok = !std::ferror(out);
  return std::fclose(out) == 0 && ok;
}

bool write_collection(const std::string& path, const std::vector<std::string>& pieces) {
  std::FILE* out = std::fopen(path.c_str(), "w");
  if (!out) return false;
  std::fprintf(out, "<?xml version=\"1.0\"?>\n<VTKFile type=\"PUnstructuredGrid\" version=\"1.0\" "
                    "byte_order=\"LittleEndian\" header_type=\"UInt64\">\n<PUnstructuredGrid GhostLevel=\"0\">\n");
  std::fprintf(out, "<PPointData Scalars=\"region\" Vectors=\"displacement\">\n<PDataArray type=\"Int32\" Name=\"region\"/>\n");
  std::fprintf(out, "<PDataArray type=\"UInt8\" Name=\"vtkGhostType\"/>\n");
  std::fprintf(out, "<PDataArray type=\"Float64\" Name=\"damage\"/>\n");
  for (const char* name : NodePiece::kFieldNames)
    std::fprintf(out, "<PDataArray type=\"Float64\" Name=\"%s\" NumberOfComponents=\"3\"/>\n", name);
  std::fprintf(out, "</PPointData>\n<PCellData>\n<PDataArray type=\"Int32\" Name=\"fem_element\"/>\n</PCellData>\n");
  std::fprintf(out, "<PPoints>\n<PDataArray type=\"Float64\" NumberOfComponents=\"3\"/>\n</PPoints>\n");
  for (const std::string& piece : pieces) std::fprintf(out, "<Piece Source=\"%s\"/>\n", piece.c_str());
  std::fprintf(out, "</PUnstructuredGrid>\n</VTKFile>\n");
  const bool ok = !std::ferror(out);
  return std::fclose(out) == 0 && ok;
}

}  // namespace

std::vector<std::string> vtu_file_names(int ranks) {
  std::vector<std::string> names{"fempd.pvtu"};
  for (int r = 0; r < ranks; ++r) names.push_back("fempd_" + std::to_string(r) + ".vtu");
  return names;
}

void write_vtu(const GridDesc& grid, const NodePiece& piece, const std::string& dir, MPI_Comm comm) {
  const int rank = mpi_rank(comm);
  const std::vector<std::string> names = vtu_file_names(mpi_size(comm));
  collectively(comm, [&] {
    const std::string path = dir + "/" + names[1 + rank];
    if (!write_piece(path, grid, piece)) throw Error("cannot write '" + brief(path) + "'");
    if (rank == 0 && !write_collection(dir + "/" + names[0], {names.begin() + 1, names.end()}))
      throw Error("cannot write '" + brief(dir + "/" + names[0]) + "'");
  });
}

}  // namespace fempd
