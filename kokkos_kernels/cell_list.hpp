// PD families of a general point set (no grid assumed) by a cell list: the points
// are binned into square cells no smaller than the search radius delta + dx/2, and
// each owned PD point searches its own and the neighbouring cells. count -> scan ->
// fill, each family sorted by point id. dx is the nominal spacing that sets the
// partial volumes (cells of size dx around each point). On the structured grid the
// integer-offset stencil (neighbor_list.hpp) gives the same families faster; this
// path is for point sets the stencil cannot describe, and it is tested against it.
#pragma once

#include "partial_volume.hpp"

namespace fempd::pd {

struct PointFamilies {
  DeviceView<size_t*> offsets;  // owned point n: [offsets(n), offsets(n + 1))
  DeviceView<GO*> neighbor;     // point id of the family member
  DeviceView<double*> beta;     // its partial-volume factor
};

// points(k, 0..1): coordinates of every point k (ids are row indices); the owned
// points are [n0, n0 + n_owned), with owned_is_pd marking which have families.
PointFamilies build_neighbor_list_cells(int dim, const DeviceView<double* [2]>& points, GO n0, GO n_owned,
                                        const DeviceView<std::uint8_t*>& owned_is_pd, double dx, double m,
                                        PartialVolumeRule rule);

}  // namespace fempd::pd
