# Google Benchmark programs (not run by ctest): scripts/bench runs them and prints the figures.
add_executable(headway_bench_readers bench_readers.cpp)
target_link_libraries(headway_bench_readers PRIVATE headway_core benchmark::benchmark)
add_executable(headway_bench_pipeline bench_pipeline.cpp)
target_link_libraries(headway_bench_pipeline PRIVATE headway_core benchmark::benchmark)
add_executable(headway_bench_export bench_export.cpp)
target_link_libraries(headway_bench_export PRIVATE headway_widgets benchmark::benchmark)
