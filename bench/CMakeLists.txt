# Benchmarks (not tests): each prints its figure and exits non-zero when it misses its target.
add_executable(bench_onedmodel_steady onedmodel_steady.cpp)
target_link_libraries(bench_onedmodel_steady PRIVATE tsesim_onedmodel tsesim_warnings)
target_compile_definitions(bench_onedmodel_steady PRIVATE TSESIM_SOURCE_DIR="${CMAKE_SOURCE_DIR}")
