# SPDX-License-Identifier: GPL-3.0-or-later
# Google Benchmark programs (not run by ctest): scripts/bench runs them and prints the figures.
add_executable(headway_bench_readers bench_readers.cpp)
target_link_libraries(headway_bench_readers PRIVATE headway_core benchmark::benchmark)
add_executable(headway_bench_pipeline bench_pipeline.cpp)
target_link_libraries(headway_bench_pipeline PRIVATE headway_core benchmark::benchmark)
add_executable(headway_bench_export bench_export.cpp)
target_link_libraries(headway_bench_export PRIVATE headway_widgets benchmark::benchmark)
add_executable(headway_bench_gui bench_gui.cpp)
target_compile_definitions(headway_bench_gui PRIVATE HEADWAY_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
                           HEADWAY_SHARED_DATA_DIR="${HEADWAY_SHARED_DATA_DIR}")
target_link_libraries(headway_bench_gui PRIVATE headway_gui Qt6::Test benchmark::benchmark)
add_executable(headway_bench_evaluate bench_evaluate.cpp)
target_compile_definitions(headway_bench_evaluate PRIVATE HEADWAY_SHARED_DATA_DIR="${HEADWAY_SHARED_DATA_DIR}")
target_link_libraries(headway_bench_evaluate PRIVATE headway_core benchmark::benchmark)
add_executable(headway_make_long_log make_long_log.cpp)
target_compile_definitions(headway_make_long_log PRIVATE HEADWAY_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
target_compile_definitions(headway_bench_readers PRIVATE HEADWAY_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
target_compile_definitions(headway_bench_pipeline PRIVATE HEADWAY_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
# A measuring program (not a benchmark): MPF against the other methods on the MS ILC traces.
add_executable(headway_measure_mpf_msilc measure_mpf_msilc.cpp)
target_link_libraries(headway_measure_mpf_msilc PRIVATE headway_core)
add_executable(headway_bench_map_matching bench_map_matching.cpp)
target_link_libraries(headway_bench_map_matching PRIVATE headway_core benchmark::benchmark)
add_executable(headway_bench_image_walls bench_image_walls.cpp)
target_compile_definitions(headway_bench_image_walls PRIVATE HEADWAY_SHARED_DATA_DIR="${HEADWAY_SHARED_DATA_DIR}")
target_link_libraries(headway_bench_image_walls PRIVATE headway_core benchmark::benchmark)
# `headway-cli evaluate` on the 503 walks as a user runs it (time, peak memory, report size).
add_executable(headway_bench_evaluate_cli bench_evaluate_cli.cpp)
target_compile_definitions(headway_bench_evaluate_cli PRIVATE HEADWAY_SHARED_DATA_DIR="${HEADWAY_SHARED_DATA_DIR}"
                           HEADWAY_CLI="$<TARGET_FILE:headway-cli>")
target_link_libraries(headway_bench_evaluate_cli PRIVATE benchmark::benchmark)
add_dependencies(headway_bench_evaluate_cli headway-cli)
# A measuring program (not a benchmark): the window's live mode on a replayed walk (scripts/measure-live).
add_executable(headway_measure_live_gui measure_live_gui.cpp)
target_link_libraries(headway_measure_live_gui PRIVATE headway_gui headway_warnings)
