# SPDX-License-Identifier: GPL-3.0-or-later
# libFuzzer targets, one per parser (scripts/fuzz builds them in build/fuzz and runs them).
set(HEADWAY_FUZZ_TARGETS ipin_log msilc_trace headway_csv heading_steps_csv phyphox_folder sensor_logger_folder
    project plan geojson_floor walk_manifest brought_trajectory format_detector walls_image phyphox_reply)
foreach(t IN LISTS HEADWAY_FUZZ_TARGETS)
  add_executable(fuzz_${t} fuzz_${t}.cpp)
  target_link_libraries(fuzz_${t} PRIVATE headway_core headway_warnings)
  target_link_options(fuzz_${t} PRIVATE -fsanitize=fuzzer)
endforeach()
