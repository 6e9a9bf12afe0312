// The picture of the optimised parameter space (docs/optimization.md): one panel per P_x value of
// the grid, P_z across and P_y down, a marker per grid point coloured by its E — filled where the
// requested P succeeded, a ring joined to the effective point P·0.8^s where it succeeded only after
// scaling, a cross where it never did, a dot where the run has not reached it yet.
#pragma once

#include <string>

#include "params/param_table.h"

namespace kw {

struct ParamSpaceFigure {
  std::string title;  // drawn at the top
  int width = 1280, height = 480;
  double success_E = 2000.0;  // the optimiser's early stop, marked on the colour bar
  double failure_E = 3000.0;  // the top of the colour scale
};

// Writes a PNG; throws InputError naming `path` if it cannot be written. Needs a table on a grid
// with at least one value per axis.
void write_param_space_png(const ParamTable& table, const ParamSpaceFigure& figure,
                           const std::string& path);

}  // namespace kw
