# Benchmarks (not tests): each prints its figure and exits non-zero when it misses its target. bench_json is
# the suite's JSON reader and editor (bench/run_benchmarks).
add_executable(bench_onedmodel_steady onedmodel_steady.cpp)
target_link_libraries(bench_onedmodel_steady PRIVATE tsesim_onedmodel tsesim_warnings)
target_compile_definitions(bench_onedmodel_steady PRIVATE TSESIM_SOURCE_DIR="${CMAKE_SOURCE_DIR}")

add_executable(bench_json json_tool.cpp)
target_link_libraries(bench_json PRIVATE nlohmann_json::nlohmann_json tsesim_warnings)

add_executable(bench_conservation conservation.cpp)
target_link_libraries(bench_conservation PRIVATE tsesim_sph tsesim_warnings)

if(TSESIM_BUILD_TESTS)
  add_test(NAME bench.stability_classes COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/check_stability_classes.sh ${CMAKE_BINARY_DIR})
  set_tests_properties(bench.stability_classes PROPERTIES TIMEOUT 300)
endif()
