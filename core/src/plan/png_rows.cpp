// SPDX-License-Identifier: GPL-3.0-or-later
// libpng behind a row-by-row interface. libpng reports errors by longjmp to a setjmp point; every
// object with a destructor is made before that point, and the C++ callbacks (which may throw) run
// only between libpng calls, so neither an exception nor a jump crosses the other's frames.
#include "headway/plan/png_rows.hpp"

#include <png.h>

#include <algorithm>
#include <csetjmp>
#include <fstream>
#include <istream>
#include <stdexcept>
#include <vector>

#include "headway/base/diagnostics.hpp"

namespace headway {

namespace {

struct ReadState {
  std::istream* in = nullptr;
  std::string error;  ///< libpng's last message
};

void read_bytes(png_structp png, png_bytep out, png_size_t n) {
  auto* s = static_cast<ReadState*>(png_get_io_ptr(png));
  if (!s->in->read(reinterpret_cast<char*>(out), static_cast<std::streamsize>(n))) png_error(png, "the file ends early");
}

void on_error(png_structp png, png_const_charp message) {
  auto* s = static_cast<ReadState*>(png_get_error_ptr(png));
  if (s) s->error = message;
  png_longjmp(png, 1);
}

void on_warning(png_structp, png_const_charp) {}

// The largest image read (its decoding streams, but takes time in proportion): 50,000 px square.
constexpr std::uint64_t kMaxPixels = 2'500'000'000;  // a damaged ancillary chunk: the pixels are still usable

// The decoder's structures, freed however the decoding ends.
struct Decoder {
  png_structp png = nullptr;
  png_infop info = nullptr;
  ~Decoder() { png_destroy_read_struct(&png, info ? &info : nullptr, nullptr); }
};

// Sets up the conversions to 8-bit RGBA; returns the number of interlace passes.
int to_rgba(png_structp png, png_infop info) {
  const png_byte colour = png_get_color_type(png, info);
  const png_byte depth = png_get_bit_depth(png, info);
  if (colour == PNG_COLOR_TYPE_PALETTE) png_set_palette_to_rgb(png);
  if ((colour & PNG_COLOR_MASK_COLOR) == 0 && depth < 8) png_set_expand_gray_1_2_4_to_8(png);
  if (png_get_valid(png, info, PNG_INFO_tRNS)) png_set_tRNS_to_alpha(png);
  if (depth == 16) png_set_strip_16(png);
  if ((colour & PNG_COLOR_MASK_COLOR) == 0) png_set_gray_to_rgb(png);
  if ((colour & PNG_COLOR_MASK_ALPHA) == 0 && !png_get_valid(png, info, PNG_INFO_tRNS)) {
    png_set_filler(png, 0xff, PNG_FILLER_AFTER);
  }
  const int passes = png_set_interlace_handling(png);
  png_read_update_info(png, info);
  return passes;
}

}  // namespace

void read_png_rows(std::istream& in, const std::string& name, const std::function<void(const PngSize&)>& on_size,
                   const std::function<void(int, const std::uint8_t*)>& on_row, std::uint64_t max_interlaced_pixels) {
  unsigned char signature[8] = {};
  if (!in.read(reinterpret_cast<char*>(signature), 8) || png_sig_cmp(signature, 0, 8) != 0) {
    throw InputError(name, 0, "not a PNG image");
  }
  ReadState state;
  state.in = &in;
  Decoder d;
  d.png = png_create_read_struct(PNG_LIBPNG_VER_STRING, &state, on_error, on_warning);
  if (!d.png) throw InputError(name, 0, "cannot start the PNG decoder");
  d.info = png_create_info_struct(d.png);
  if (!d.info) throw InputError(name, 0, "cannot start the PNG decoder");
  std::vector<std::uint8_t> rows;  // one row, or every row of an interlaced image
  PngSize size;
  int passes = 1;
  // After a libpng error, control comes back here with a non-zero value.
  if (setjmp(png_jmpbuf(d.png))) throw InputError(name, 0, "not a readable PNG image: " + state.error);
  png_set_read_fn(d.png, &state, read_bytes);
  png_set_sig_bytes(d.png, 8);
  png_set_user_limits(d.png, 1u << 20, 1u << 20);
  png_read_info(d.png, d.info);
  size.width_px = static_cast<int>(png_get_image_width(d.png, d.info));
  size.height_px = static_cast<int>(png_get_image_height(d.png, d.info));
  if (static_cast<std::uint64_t>(size.width_px) * static_cast<std::uint64_t>(size.height_px) > kMaxPixels) {
    throw InputError(name, 0, "an image of " + std::to_string(size.width_px) + " × " + std::to_string(size.height_px) +
                                  " px is more than the 2.5 billion pixels Headway reads");
  }
  passes = to_rgba(d.png, d.info);
  if (png_get_rowbytes(d.png, d.info) != static_cast<png_size_t>(size.width_px) * 4) {
    throw InputError(name, 0, "a PNG layout the reader does not convert");
  }
  on_size(size);
  const std::size_t row_bytes = static_cast<std::size_t>(size.width_px) * 4;
  if (passes == 1) {
    rows.resize(row_bytes);
    for (int y = 0; y < size.height_px; ++y) {
      png_read_row(d.png, rows.data(), nullptr);
      on_row(y, rows.data());
    }
    return;
  }
  const std::uint64_t pixels = static_cast<std::uint64_t>(size.width_px) * static_cast<std::uint64_t>(size.height_px);
  if (pixels > max_interlaced_pixels) {
    throw InputError(name, 0, "an interlaced PNG of " + std::to_string(size.width_px) + " × " +
                                  std::to_string(size.height_px) + " px is too large to decode whole; save it without interlacing");
  }
  rows.resize(row_bytes * static_cast<std::size_t>(size.height_px));
  std::vector<png_bytep> pointers(static_cast<std::size_t>(size.height_px));
  for (std::size_t y = 0; y < pointers.size(); ++y) pointers[y] = rows.data() + y * row_bytes;
  png_read_image(d.png, pointers.data());
  for (int y = 0; y < size.height_px; ++y) on_row(y, pointers[static_cast<std::size_t>(y)]);
}

void read_png_file_rows(const std::string& path, const std::function<void(const PngSize&)>& on_size,
                        const std::function<void(int, const std::uint8_t*)>& on_row) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw InputError(path, 0, "cannot open the image");
  read_png_rows(in, path, on_size, on_row);
}

namespace {
void append_bytes(png_structp png, png_bytep data, png_size_t n) {
  static_cast<std::string*>(png_get_io_ptr(png))->append(reinterpret_cast<const char*>(data), n);
}
void flush_nothing(png_structp) {}

struct Encoder {
  png_structp png = nullptr;
  png_infop info = nullptr;
  ~Encoder() { png_destroy_write_struct(&png, info ? &info : nullptr); }
};

// One encoder for both layouts: `rgba` 8-bit RGBA, else 1-bit grey from one byte a pixel.
std::string encode_png(const PngSize& size, bool rgba, const std::function<void(int, std::uint8_t*)>& fill_row) {
  if (size.width_px <= 0 || size.height_px <= 0) throw std::invalid_argument("encode_png: an empty image");
  std::string out;
  ReadState state;
  Encoder e;
  e.png = png_create_write_struct(PNG_LIBPNG_VER_STRING, &state, on_error, on_warning);
  if (!e.png) throw std::runtime_error("cannot start the PNG encoder");
  e.info = png_create_info_struct(e.png);
  if (!e.info) throw std::runtime_error("cannot start the PNG encoder");
  const std::size_t w = static_cast<std::size_t>(size.width_px);
  std::vector<std::uint8_t> pixels(rgba ? 4 * w : w), packed((w + 7) / 8);
  if (setjmp(png_jmpbuf(e.png))) throw std::runtime_error("PNG encoding failed: " + state.error);
  png_set_write_fn(e.png, &out, append_bytes, flush_nothing);
  png_set_IHDR(e.png, e.info, static_cast<png_uint_32>(size.width_px), static_cast<png_uint_32>(size.height_px), rgba ? 8 : 1,
               rgba ? PNG_COLOR_TYPE_RGB_ALPHA : PNG_COLOR_TYPE_GRAY, PNG_INTERLACE_NONE, PNG_COMPRESSION_TYPE_DEFAULT,
               PNG_FILTER_TYPE_DEFAULT);
  png_write_info(e.png, e.info);
  for (int y = 0; y < size.height_px; ++y) {
    fill_row(y, pixels.data());
    if (rgba) {
      png_write_row(e.png, pixels.data());
      continue;
    }
    std::fill(packed.begin(), packed.end(), std::uint8_t{0});
    for (std::size_t x = 0; x < w; ++x) {
      if (pixels[x] != 0) packed[x / 8] = static_cast<std::uint8_t>(packed[x / 8] | (0x80u >> (x % 8)));
    }
    png_write_row(e.png, packed.data());
  }
  png_write_end(e.png, nullptr);
  return out;
}
}  // namespace

std::string encode_png_1bit(const PngSize& size, const std::function<void(int, std::uint8_t*)>& fill_row) {
  return encode_png(size, false, fill_row);
}

std::string encode_png_rgba(const PngSize& size, const std::function<void(int, std::uint8_t*)>& fill_row) {
  return encode_png(size, true, fill_row);
}

}  // namespace headway
