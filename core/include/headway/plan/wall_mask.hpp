// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
// A walls mask: a PNG the size of the floor image, white walkable and black wall (1-bit or 8-bit
// grey; any other PNG is read by its grey level on white, 128 and above walkable), so that walls
// painted or corrected by hand (or in any image editor) replace the ones found from the image's
// colours. Format: docs/formats.md, "Walls mask".
#include <iosfwd>
#include <string>

#include "headway/plan/wall_extraction.hpp"

namespace headway {

/// The mask a floor image's walls come from: its walls_mask (resolved against the image's folder
/// when relative), else IMAGE.walls.png beside the image when that file exists; empty when none.
std::string wall_mask_path(const FloorImage& image);

/// Reads a mask for `image` (its placement and its recorded size, when it has one; else the
/// image file's size when the file is there). Throws InputError naming the mask when it is no
/// readable PNG, when its size is not the image's, or when it has no walkable pixel.
WallGridResult read_wall_mask(const std::string& mask_path, const FloorImage& image, std::size_t max_cells = 16'000'000);
WallGridResult read_wall_mask(std::istream& in, const std::string& name, const FloorImage& image,
                              std::size_t max_cells = 16'000'000);

/// The grid as a mask of the image's size (each cell k × k pixels where it was downsampled): a 1-bit PNG's bytes.
std::string encode_wall_mask(const WallGrid& grid);
/// Writes it atomically; throws std::runtime_error naming the path on failure.
void write_wall_mask(const std::string& path, const WallGrid& grid);

}  // namespace headway
