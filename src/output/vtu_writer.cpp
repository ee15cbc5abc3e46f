#include "output/vtu_writer.hpp"

#include <cstdio>

#include "core/error.hpp"
#include "core/mpi_utils.hpp"
#include "output/node_table.hpp"

namespace fempd {

namespace {

const char* kVectors[] = {"displacement", "internal_force", "external_force", "reaction",
                          "out_of_balance"};

// One piece: the nodes [first, last) and the grid cells whose lower-left node
// lies in [first, owned_end) (the piece holds the extra row those cells need).
bool write_piece(const std::string& path, const GridDesc& grid, const NodeTable& t, GO first,
                 GO owned_end, GO last) {
  std::FILE* out = std::fopen(path.c_str(), "w");
  if (!out) return false;
  const int dim = grid.dim;
  std::vector<GO> cells;
  for (GO g = first; g < owned_end; ++g) {
    const GO i = grid.ix(g), j = grid.iy(g);
    if (i + 1 < grid.nx && (dim == 1 || j + 1 < grid.ny)) cells.push_back(g);
  }
  std::fprintf(out, "<?xml version=\"1.0\"?>\n<VTKFile type=\"UnstructuredGrid\" version=\"0.1\" byte_order=\"LittleEndian\">\n");
  std::fprintf(out, "<UnstructuredGrid>\n<Piece NumberOfPoints=\"%lld\" NumberOfCells=\"%zu\">\n",
               (long long)(last - first), cells.size());
  std::fprintf(out, "<PointData Scalars=\"region\" Vectors=\"displacement\">\n");
  std::fprintf(out, "<DataArray type=\"Int32\" Name=\"region\" format=\"ascii\">\n");
  for (GO g = first; g < last; ++g) std::fprintf(out, "%d\n", t.is_pd[g]);
  std::fprintf(out, "</DataArray>\n");
  // Nodes past the owned range repeat the next piece's first nodes (the cells of
  // the last owned row need them): marked as duplicates (vtkGhostType bit 1), so
  // that ParaView's statistics and integrals count each node once.
  std::fprintf(out, "<DataArray type=\"UInt8\" Name=\"vtkGhostType\" format=\"ascii\">\n");
  for (GO g = first; g < last; ++g) std::fprintf(out, "%d\n", g < owned_end ? 0 : 1);
  std::fprintf(out, "</DataArray>\n");
  const std::vector<double>* arrays[] = {&t.u, &t.f, &t.external, &t.reaction, &t.out_of_balance};
  for (int a = 0; a < 5; ++a) {
    std::fprintf(out, "<DataArray type=\"Float64\" Name=\"%s\" NumberOfComponents=\"3\" format=\"ascii\">\n", kVectors[a]);
    for (GO g = first; g < last; ++g) {
      const double* v = arrays[a]->data() + g * dim;
      std::fprintf(out, "%.17g %.17g 0\n", v[0], dim == 2 ? v[1] : 0.0);
    }
    std::fprintf(out, "</DataArray>\n");
  }
  std::fprintf(out, "</PointData>\n<CellData>\n<DataArray type=\"Int32\" Name=\"fem_element\" format=\"ascii\">\n");
  auto pd = [&](GO g) { return t.is_pd[g] != 0; };
  for (GO g : cells) {
    bool all_pd = pd(g) && pd(g + 1);
    if (dim == 2) all_pd = all_pd && pd(g + grid.nx) && pd(g + grid.nx + 1);
    std::fprintf(out, "%d\n", all_pd ? 0 : 1);
  }
  std::fprintf(out, "</DataArray>\n</CellData>\n<Points>\n<DataArray type=\"Float64\" NumberOfComponents=\"3\" format=\"ascii\">\n");
  for (GO g = first; g < last; ++g) std::fprintf(out, "%.17g %.17g 0\n", t.x[g], t.y[g]);
  std::fprintf(out, "</DataArray>\n</Points>\n<Cells>\n<DataArray type=\"Int64\" Name=\"connectivity\" format=\"ascii\">\n");
  for (GO g : cells) {
    const GO a = g - first;
    if (dim == 1) std::fprintf(out, "%lld %lld\n", (long long)a, (long long)(a + 1));
    else std::fprintf(out, "%lld %lld %lld %lld\n", (long long)a, (long long)(a + 1),
                      (long long)(a + 1 + grid.nx), (long long)(a + grid.nx));
  }
  std::fprintf(out, "</DataArray>\n<DataArray type=\"Int64\" Name=\"offsets\" format=\"ascii\">\n");
  for (size_t c = 0; c < cells.size(); ++c) std::fprintf(out, "%zu\n", (c + 1) * (dim == 1 ? 2 : 4));
  std::fprintf(out, "</DataArray>\n<DataArray type=\"UInt8\" Name=\"types\" format=\"ascii\">\n");
  for (size_t c = 0; c < cells.size(); ++c) std::fprintf(out, "%d\n", dim == 1 ? 3 : 9);  // VTK_LINE, VTK_QUAD
  std::fprintf(out, "</DataArray>\n</Cells>\n</Piece>\n</UnstructuredGrid>\n</VTKFile>\n");
  const bool ok = !std::ferror(out);
  return std::fclose(out) == 0 && ok;
}

}  // namespace

void write_vtu(const Model& model, const RunResult& res, const std::string& dir, MPI_Comm comm) {
  ensure_output_dir(dir, comm);
  const int size = mpi_size(comm);
  write_on_root(comm, [&] {
    bool ok = true;
    const GridDesc& grid = model.grid;
    const GO reach = grid.dim == 1 ? 1 : grid.nx + 1;
    for (int r = 0; r < size && ok; ++r) {
      const BlockRange own = block_partition(grid.num_nodes(), r, size);
      const GO last = std::min(grid.num_nodes(), own.first + own.count + reach);
      ok = write_piece(dir + "/fempd_" + std::to_string(r) + ".vtu", grid, res.nodes_table,
                       own.first, own.first + own.count, last);
    }
    std::FILE* out = ok ? std::fopen((dir + "/fempd.pvtu").c_str(), "w") : nullptr;
    if (!out) return false;
    {
      std::fprintf(out, "<?xml version=\"1.0\"?>\n<VTKFile type=\"PUnstructuredGrid\" version=\"0.1\" byte_order=\"LittleEndian\">\n<PUnstructuredGrid GhostLevel=\"0\">\n");
      std::fprintf(out, "<PPointData Scalars=\"region\" Vectors=\"displacement\">\n<PDataArray type=\"Int32\" Name=\"region\"/>\n");
      std::fprintf(out, "<PDataArray type=\"UInt8\" Name=\"vtkGhostType\"/>\n");
      for (const char* name : kVectors)
        std::fprintf(out, "<PDataArray type=\"Float64\" Name=\"%s\" NumberOfComponents=\"3\"/>\n", name);
      std::fprintf(out, "</PPointData>\n<PCellData>\n<PDataArray type=\"Int32\" Name=\"fem_element\"/>\n</PCellData>\n");
      std::fprintf(out, "<PPoints>\n<PDataArray type=\"Float64\" NumberOfComponents=\"3\"/>\n</PPoints>\n");
      for (int r = 0; r < size; ++r) std::fprintf(out, "<Piece Source=\"fempd_%d.vtu\"/>\n", r);
      std::fprintf(out, "</PUnstructuredGrid>\n</VTKFile>\n");
    }
    return std::fclose(out) == 0;
  }, "cannot write the VTU files in '" + dir + "'");
}

}  // namespace fempd
