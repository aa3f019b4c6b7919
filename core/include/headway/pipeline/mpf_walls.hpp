// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
// The walls MPF runs in, chosen by mpf.walls: the plan's outlines, or its floor image's walls (a
// walls mask where there is one, else found from the image's colours), or the outlines where the
// plan has them and else the image; walls painted in the editor stand for the image's. Walls from an
// image are kept in a small cache shared by the analyses of one process (evaluate's many walks on
// one floor read its image once), each entry under the bytes of the file it was made from: a mask
// or an image written again, even within the file system's timestamp resolution, is read again.
#include <memory>
#include <string>
#include <vector>

#include "headway/base/diagnostics.hpp"
#include "headway/mapmatching/wall_index.hpp"
#include "headway/pipeline/analysis.hpp"
#include "headway/plan/wall_grid.hpp"
#include "headway/plan/wall_paint.hpp"

namespace headway {

struct MpfWalls {
  std::shared_ptr<const WallIndex> index;  ///< null: no walls (why_not says why)
  std::shared_ptr<const WallGrid> grid;    ///< walls from the image: their grid
  std::string source;                      ///< "outlines", "image", "mask" or "painted"
  std::string file;                        ///< the image or mask read
  std::vector<Diagnostic> warnings;        ///< the grid's own (downsampled, ...)
  std::string why_not;                     ///< one line, when there are no walls
  std::string why_not_file;                ///< the file it is about, when one is
};

/// The walls of `plan` for `o.walls`. Relative image and mask paths are resolved against the folder
/// of `plan_file` (the working directory when it is empty). Never throws for bad images: they give
/// no walls and why_not names the file and what is wrong. `painted`, when given, are the walls painted
/// over the plan's image (the editor's): used wherever the image's would be, placed as the plan
/// places the image now.
MpfWalls mpf_walls(const Plan& plan, const MpfOptions& o, const std::string& plan_file,
                   const std::shared_ptr<const PaintedWalls>& painted = nullptr);

}  // namespace headway
