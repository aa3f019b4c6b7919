// SPDX-License-Identifier: GPL-3.0-or-later
// Every input the fuzzers found a defect with (tests/data/fuzz/<target>/), replayed through the
// same code as its fuzz target (fuzz/fuzz_targets.hpp): it must now be read or rejected with an
// InputError, nothing else. docs/reliability.md lists what each input found.
#include <gtest/gtest.h>

#include <filesystem>
#include <functional>
#include <map>

#include "fuzz_targets.hpp"
#include "test_support.hpp"

namespace fs = std::filesystem;

namespace {

const std::map<std::string, std::function<void(std::string_view)>>& targets() {
  namespace f = headway::fuzz;
  static const std::map<std::string, std::function<void(std::string_view)>> t = {
      {"ipin_log", f::ipin_log},           {"msilc_trace", f::msilc_trace},
      {"headway_csv", f::headway_csv},     {"heading_steps_csv", f::heading_steps_csv},
      {"phyphox_folder", f::phyphox_folder}, {"sensor_logger_folder", f::sensor_logger_folder},
      {"project", f::project},             {"plan", f::plan},
      {"geojson_floor", f::geojson_floor}, {"walk_manifest", f::walk_manifest},
      {"brought_trajectory", f::brought_trajectory}, {"format_detector", f::format_detector},
      {"walls_image", f::walls_image},     {"phyphox_reply", f::phyphox_reply}};
  return t;
}

const fs::path kInputs = fs::path(HEADWAY_SOURCE_DIR) / "tests/data/fuzz";

}  // namespace

TEST(FuzzRegressions, EveryFindingIsReadOrRejectedWithAClearError) {
  std::size_t replayed = 0;
  for (const auto& dir : fs::directory_iterator(kInputs)) {
    if (!dir.is_directory()) continue;
    const std::string target = dir.path().filename().string();
    const auto it = targets().find(target);
    ASSERT_NE(it, targets().end()) << "tests/data/fuzz/" << target << ": no fuzz target of that name";
    for (const auto& file : fs::directory_iterator(dir.path())) {
      const std::string input = headway::test::read_file(file.path().string());
      try {
        headway::fuzz::expect_only_input_errors([&] { it->second(input); });
      } catch (const std::exception& e) {
        ADD_FAILURE() << file.path().string() << ": " << e.what();
      }
      ++replayed;
    }
  }
  EXPECT_GT(replayed, 0u);
  std::printf("%zu fuzz findings replayed\n", replayed);
}
