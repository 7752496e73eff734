#pragma once
/// \file
/// \brief Verlet pairs with a skin over the cell grid: the pair list is built with a margin and
/// kept until some particle has moved more than half of it.
#include "pipedem/search/cell_grid.hpp"

namespace pipedem::search {

/// \brief A CellGrid searched with margin `skin`; the soil rebuilds the list only when the largest
/// displacement since the last build exceeds skin / 2 (Verlet 1967). skin = 0 picks 0.2 r_max.
class VerletCells : public CellGrid {
 public:
  VerletCells() = default;
  explicit VerletCells(double skin_m_) { skin = skin_m_; }
  /// Called by the soil before the first build: a default skin from the largest radius.
  void choose_skin(double max_radius_m) {
    if (skin <= 0.0) skin = 0.2 * max_radius_m;
  }
};

}  // namespace pipedem::search
