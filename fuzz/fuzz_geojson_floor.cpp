// SPDX-License-Identifier: GPL-3.0-or-later
// libFuzzer target: The GeoJSON floor import and the directions its shapes suggest.
#include "fuzz_json.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  headway::fuzz::expect_only_input_errors([&] { headway::fuzz::geojson_floor(headway::fuzz::as_text(data, size)); });
  return 0;
}
