// SPDX-License-Identifier: GPL-3.0-or-later
// libFuzzer target: a PNG as a floor image's walls and as a walls mask (libpng row by row).
#include "fuzz_images.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  headway::fuzz::expect_only_input_errors([&] { headway::fuzz::walls_image(headway::fuzz::as_text(data, size)); });
  return 0;
}
