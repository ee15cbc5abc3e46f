// The state-based rows without a stored matrix (lps_rows.hpp): f = K u from the LPS
// force itself. First the dilatation theta and weighted volume m of every column node
// whose partners are all columns (those of every partner of a row, by the layout's
// construction), then each row's force from them. Broken bonds (in.bond_window)
// drop out of both. Per row that is one pass over the
// partners, where the assembly does one over the partners' partners.
#include <cmath>
#include <limits>

#include "lps_rows_detail.hpp"
#include "model_rows.hpp"

namespace fempd {

using namespace detail;

namespace {

// Local column of node gid, or -1 where the layout has none.
KOKKOS_INLINE_FUNCTION LO column_of(const ColumnLayout& cols, GO gid) {
  if (gid >= cols.n0 && gid < cols.n0 + cols.n_owned) return LO(gid - cols.n0);
  if (gid < cols.lo || gid >= cols.hi) return -1;
  return cols.window_local(gid - cols.lo);
}

template <int Dim>
void lps_apply(const CoupledRowsInput& in, const ColumnLayout& cols, const DeviceView<const double*>& u,
           const DeviceView<double*>& f) {
  // Only the offsets: this computes its own weighted volumes, and has no bulk rows.
  const auto offsets = to_device("fempd::lps::offsets", lps_offset_table<Dim>(in, 0));
  const RowRules rules(in);
  const GridDesc grid = in.grid;
  const GO n0 = in.n0, n_owned = in.n_owned;
  const LO n_cols = cols.num_columns();
  DeviceView<double*> theta("fempd::lps::theta", n_cols), m_col("fempd::lps::m", n_cols);
  // Material zones: each column node's modulus scale (MaterialZones::node_scale), by
  // which its force state is scaled (lps_rows_detail.hpp).
  const MaterialZones zones = in.zones;
  const bool zoned = zones.boxes.extent(0) > 0;
  DeviceView<double*> s_col("fempd::lps::node_scale", zoned ? n_cols : 0);
  const double nan = std::numeric_limits<double>::quiet_NaN();
  const pd::BondWindow bonds = in.bond_window;
  const bool has_state = !bonds.empty();
  // The factor of bond (g, s); the window holds every node whose theta a row reads.
  auto mu = [=] KOKKOS_FUNCTION(GO g, int s) { return has_state ? bonds(g, s) : 1.0; };
  const Cutouts cutouts = in.zones.cutouts;
  const bool has_cutouts = !cutouts.empty();
  const double reach = double(pd::stencil_radius(in.horizon_ratio)) * grid.dx;
  // e = n . (u_k - u_c) of the bond from column c to column lk.
  auto extension = [=] KOKKOS_FUNCTION(const LpsOffset& o, LO lk, LO c) {
    double e = o.n[0] * (u(lk * Dim) - u(c * Dim));
    for (int a = 1; a < Dim; ++a) e += o.n[a] * (u(lk * Dim + a) - u(c * Dim + a));
    return e;
  };
  Kokkos::parallel_for(
      "fempd::lps::dilatation", RangePolicy(0, n_cols), KOKKOS_LAMBDA(const LO c) {
        const GO g = c < n_owned ? n0 + c : cols.ghosts(c - n_owned);
        const GO i = grid.ix(g), j = grid.iy(g), k = grid.iz(g);
        double m = 0.0, sum = 0.0;
        bool whole = !has_state || bonds.holds(g);  // every partner is a column, every bond known
        const bool near_cutout = has_cutouts && cutouts.near(grid, g, reach);
        for (int s = 0; s < int(offsets.extent(0)); ++s) {
          const LpsOffset& o = offsets(s);
          if (!inside_grid<Dim>(grid, i + o.di, j + o.dj, k + o.dk)) continue;
          const GO pk = grid_node<Dim>(grid, i + o.di, j + o.dj, k + o.dk);
          // The body's horizon, as lps_weighted_volumes takes it (lps_rows.cpp).
          if (near_cutout && cutouts.bond_cut(grid, g, pk)) continue;
          const LO lk = column_of(cols, pk);
          m += o.volume_moment;
          if (lk < 0 || !whole) {
            whole = false;
            continue;
          }
          sum += mu(g, s) * o.gradient * extension(o, lk, c);
        }
        if (m == 0.0) m = 1.0;  // a removed node: see lps_weighted_volumes
        m_col(c) = m;
        if (zoned) s_col(c) = zones.node_scale(grid, g);
        theta(c) = whole ? sum / m : nan;  // a NaN here would show in f: never read
      });
  const fem::ElementMatrix Ke = in.element;
  const fem::Hex8Table He = in.hex8;
  const bool scaled_cells = !zones.empty();
  const RegionMap regions = in.regions;
  const CouplingRule rule = in.rule;
  const pd::LpsMaterial mat = in.lps;
  Kokkos::parallel_for(
      "fempd::lps::matrix_free_apply", RangePolicy(0, n_owned), KOKKOS_LAMBDA(const GO n) {
        const GO g = n0 + n, i = grid.ix(g), j = grid.iy(g), k = grid.iz(g);
        double fn[Dim] = {};
        if (rules.bond_row(n)) {
          const double s_i = zoned ? s_col(n) : 1.0;
          const double m_i = m_col(n), a_i = s_i * mat.A / m_i, b_i = s_i * mat.B / m_i, th_i = theta(n);
          for (int s = 0; s < int(offsets.extent(0)); ++s) {
            const LpsOffset& o = offsets(s);
            if (!inside_grid<Dim>(grid, i + o.di, j + o.dj, k + o.dk)) continue;
            const GO pj = grid_node<Dim>(grid, i + o.di, j + o.dj, k + o.dk);
            if (rule.partners_must_be_pd() && !regions.is_pd(pj)) continue;
            const LO lj = column_of(cols, pj);
            const double e = extension(o, lj, LO(n));
            const double m_j = m_col(lj), s_j = zoned ? s_col(lj) : 1.0;
            // K u = -V F: -(pair (b_i + b_j) e + dilatation (a_i theta_i + a_j theta_j)) n.
            const double t = mu(g, s) * (o.pair * (b_i + s_j * mat.B / m_j) * e +
                                         o.dilatation * (a_i * th_i + s_j * mat.A / m_j * theta(lj)));
            for (int a = 0; a < Dim; ++a) fn[a] -= t * o.n[a];
          }
        } else {
          ElementBox<Dim> box;
          lps_element_blocks<Dim>(grid, Ke, He, zones, scaled_cells, g, rule.element_cells_tested(), regions, box);
          const auto& acc = box.v;
          for_each_box_node(grid, g, [&](int p, GO col) {
            const LO lc = column_of(cols, col);
            double d[Dim];
            for (int b = 0; b < Dim; ++b) d[b] = u(lc * Dim + b) - u(n * Dim + b);
            for (int a = 0; a < Dim; ++a) {
              double row = acc[p][a][0] * d[0];
              for (int b = 1; b < Dim; ++b) row += acc[p][a][b] * d[b];
              fn[a] += row;
            }
          });
        }
        for (int a = 0; a < Dim; ++a) f(n * Dim + a) = fn[a];
      });
}

// The force across x = cut (crossing_force in equilibrium_kernels.hpp) from each
// row's blocks, computed as the assembly does, for the rows near the cut.
template <int Dim>
struct LpsCrossing : DoubleDoubleReduceBase {
  static constexpr int BD = LpsRowKernel<Dim>::BD;
  LpsRowKernel<Dim> k;
  ColumnLayout cols;
  fem::ElementMatrix Ke;
  fem::Hex8Table He;
  MaterialZones zones;
  RegionMap regions;
  RowRules rules;
  DeviceView<const double*> u;
  bool pd_rows;
  double cut;
  int comp;

  KOKKOS_INLINE_FUNCTION void operator()(const GO n, value_type& acc) const {
    if ((rules.is_pd(n) != 0) != pd_rows) return;
    const GridDesc& grid = k.grid;
    const GO g = k.n0 + n;
    const bool right = grid.x(g) > cut;
    const double side = right ? 1.0 : -1.0;
    auto add = [&](GO col, const double b[BD][BD]) {
      if ((grid.x(col) > cut) == right) return;
      const LO lc = column_of(cols, col);
      double t = 0;
      for (int c = 0; c < Dim; ++c) t += b[comp][c] * (u(n * Dim + c) - u(lc * Dim + c));
      acc.add(-side * t);  // the force col exerts on g, tension positive
    };
    if (rules.bond_row(n)) {
      constexpr int kBox = LpsRowKernel<Dim>::kBoxSize;
      bool touched[kBox];
      double blk[kBox][BD][BD];
      k.general_row(g, touched, blk);
      k.for_each_touched(g, touched, [&](int p, GO col) { add(col, blk[p]); });
      return;
    }
    ElementBox<Dim> box;
    lps_element_blocks<Dim>(grid, Ke, He, zones, !zones.empty(), g, k.rule.element_cells_tested(), regions, box);
    for_each_box_node(grid, g, [&](int p, GO col) {
      if constexpr (Dim == 3) {
        add(col, box.v[p]);
      } else {
        const double b[2][2] = {{box.v[p][0][0], Dim == 2 ? box.v[p][0][1] : 0.0},
                                {Dim == 2 ? box.v[p][1][0] : 0.0, Dim == 2 ? box.v[p][1][1] : 0.0}};
        add(col, b);
      }
    });
  }
};

template <int Dim>
DoubleDouble lps_crossing(const CoupledRowsInput& in, const ColumnLayout& cols, bool pd_rows,
                      const DeviceView<const double*>& u, double cut, double reach, int comp) {
  const LpsCrossing<Dim> functor{{}, make_lps_kernel<Dim>(in), cols, in.element, in.hex8, in.zones, in.regions,
                                 RowRules(in), u, pd_rows, cut, comp};
  DoubleDouble out;
  const RowWindow w = rows_near_cut(in.grid, in.n0, in.n_owned, cut, reach);
  Kokkos::parallel_reduce("fempd::lps::crossing_force", RangePolicy(w.first, w.last), functor, out);
  return out;
}

}  // namespace

namespace detail {

MatrixFreeRows ModelRows<pd::StateBased>::matrix_free(const CoupledRowsInput& in) {
  MatrixFreeRows op;
  op.input = in;
  op.columns = mark_columns(in, DeviceView<size_t*>());
  return op;
}

void ModelRows<pd::StateBased>::apply(const MatrixFreeRows& op, const DeviceView<const double*>& u_col,
                                      const DeviceView<double*>& f) {
  const CoupledRowsInput& in = op.input;
  if (in.grid.dim == 1) lps_apply<1>(in, op.columns, u_col, f);
  else if (in.grid.dim == 2) lps_apply<2>(in, op.columns, u_col, f);
  else lps_apply<3>(in, op.columns, u_col, f);
}

DoubleDouble ModelRows<pd::StateBased>::crossing(const MatrixFreeRows& op, bool pd_rows,
                                                 const DeviceView<const double*>& u_col, double cut, double reach,
                                                 int comp) {
  const CoupledRowsInput& in = op.input;
  if (in.grid.dim == 3) return lps_crossing<3>(in, op.columns, pd_rows, u_col, cut, reach, comp);
  return in.grid.dim == 1 ? lps_crossing<1>(in, op.columns, pd_rows, u_col, cut, reach, comp)
                          : lps_crossing<2>(in, op.columns, pd_rows, u_col, cut, reach, comp);
}

}  // namespace detail

}  // namespace fempd
