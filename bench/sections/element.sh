# Element-run benchmarks of issue #9 (sourced by bench/run_benchmarks). They belong to the element-run work and
# are not measured by this suite yet; the section lists each one as a row so that the report says so instead of
# leaving a gap. HOOK: to measure one, replace its row's "not measured" by a function that runs `tsesim element`
# (or `tsesim calibrate`), writes its CSV into $OUT and prints the measured row; failures go to record_failure.

section_element() {
  cat <<'EOF'
## Element runs (not measured in this suite yet)

| benchmark of issue #9 | measured by | state |
| --- | --- | --- |
| C15 characteristic (A1, A2, B1, B2) against the finest affordable run, error against wall time | `tsesim element nano16/C15` per operating point, or `tsesim calibrate --elements C15` | not measured in this suite yet |
| Headline: C15 characteristic at dx = 0.15 mm end to end, aim <= 30 min on 2 cores | `tsesim calibrate --machine nano16 --elements C15` | not measured in this suite yet |
| Element sweeps of dx, c, time-step factor, cell length, averaging window | `tsesim element` options | not measured in this suite yet (c and the time-step factor are swept on exact solutions above) |
| DESIGN.md §7 ideas 1, 2, 4, 5, 7, 8 on and off (periodic cell, c from the pressure scale, steady-state detection with period averaging, warm start, wall terms within the support, tracers) | element runs | not measured in this suite yet |
| DESIGN.md §7 idea 3 (time step at the stability limit) | exact solutions | time-step factor sweep above; adaptive stepping does not exist yet |
| DESIGN.md §7 idea 6 (cell lists, sorting, OpenMP, MPI slabs) | `tsesim sph channel_3d_benchmark` | OpenMP and MPI in the throughput table above; no on/off switch for the rest |
| Defaults of `tsesim calibrate` and `--quick` taken from the element front, and the error each buys | the rows above | not measured in this suite yet |
| Stability map rows with element geometry (tip and flank clearances / dx) | `tsesim element --dx-mm` | not measured in this suite yet |
EOF
}
