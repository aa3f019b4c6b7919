// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
// PNG images read and written one row at a time (libpng), so that an image of any size costs the
// memory of one row: the floor images walls are made from, and the walls masks.
#include <cstdint>
#include <functional>
#include <iosfwd>
#include <string>

namespace headway {

struct PngSize {
  int width_px = 0;
  int height_px = 0;
};

/// Decodes the PNG in `in` row by row, top to bottom, as 8-bit RGBA (palette, grey, 16-bit samples
/// and tRNS transparency converted; no alpha: opaque). `on_size` is called once before any row (it
/// may throw to stop), `on_row(y, rgba)` once per row with width × 4 bytes. Throws InputError
/// naming `name` for anything that is not a whole, readable PNG. Interlaced images are decoded
/// whole, and refused above `max_interlaced_pixels`.
void read_png_rows(std::istream& in, const std::string& name, const std::function<void(const PngSize&)>& on_size,
                   const std::function<void(int y, const std::uint8_t* rgba)>& on_row,
                   std::uint64_t max_interlaced_pixels = 16'000'000);
/// The same from a file.
void read_png_file_rows(const std::string& path, const std::function<void(const PngSize&)>& on_size,
                        const std::function<void(int y, const std::uint8_t* rgba)>& on_row);

/// A 1-bit grey PNG of `size`: `fill_row(y, row)` sets row y's width bytes, one per pixel, 0 black
/// and anything else white. Returns the file's bytes.
std::string encode_png_1bit(const PngSize& size, const std::function<void(int y, std::uint8_t* row)>& fill_row);
/// An 8-bit RGBA PNG of `size`: `fill_row(y, row)` sets row y's width × 4 bytes. Returns the file's bytes.
std::string encode_png_rgba(const PngSize& size, const std::function<void(int y, std::uint8_t* row)>& fill_row);

}  // namespace headway
