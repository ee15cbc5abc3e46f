// Local column numbering of one rank's rows: owned nodes first (in global order),
// then ghost nodes in increasing global id - the layout Tpetra's makeColMap uses
// for contiguous row maps, so imports and Ifpack2/MueLu behave as usual.
#pragma once

#include "kokkos_types.hpp"

namespace fempd {

struct ColumnLayout {
  GO n0 = 0, n_owned = 0;              // owned node range [n0, n0 + n_owned)
  GO lo = 0, hi = 0;                   // window of reachable nodes [lo, hi)
  DeviceView<LO*> window_local;        // local column of node lo + k, -1 if unused
  DeviceView<int*> marks;              // build-time only: 1 where a row uses ghost node lo + k
  DeviceView<GO*> ghosts;              // ghost node ids, ascending

  KOKKOS_INLINE_FUNCTION LO local(GO g) const { return window_local(g - lo); }
  LO num_columns() const { return LO(n_owned + GO(ghosts.extent(0))); }
};

// Allocates the window [lo, hi) around the owned range (reach = farthest column
// any owned row can have, in global-id distance); marks are filled by the caller
// and turned into local numbers by finalize_column_layout.
ColumnLayout make_column_window(GO n0, GO n_owned, GO num_nodes, GO reach);
void finalize_column_layout(ColumnLayout& layout);

}  // namespace fempd
