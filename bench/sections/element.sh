# Element-run benchmarks of issue #9 (sourced by bench/run_benchmarks). The C15 characteristic against the finest
# affordable spacing is measured from the run cache that ships with the library (configs/library/runs/nano16): the
# quick suite refits the cached runs (`calibrate --cached-only`, seconds), --full also runs what a spacing lacks.
# The rows of issue #9 that are not measured yet are listed as such, so that the report says so instead of
# leaving a gap.

# Spacings of the C15 front, the finest first (it is the reference). 0.25 and 0.4 mm are in the shipped cache.
element_c15_spacings() { if [ "$MODE" = full ]; then echo "0.25 0.3 0.4"; else echo "0.25 0.4"; fi; }

# The shipped library's run settings (README "Status"): the C15 plan with three points and no extras.
element_c15_calibrate() {
  local dx=$1 dir=$2 only=$3
  # shellcheck disable=SC2086 # $only is one flag or nothing
  "$TSESIM" -q -j1 calibrate --machine nano16 --elements C15 --points 3 --extra-points 0 --dx-mm "$dx" --pbg-Pa 5000 \
    --hold-free-volume --density-diffusion 0.1 --max-density-deviation 0.25 --tol-abs-vstar 1e-3 $only \
    --cache "$dir/runs" --output "$dir/lib_$dx.json" -o "$dir/cal_$dx"
}

# Largest relative error of A1, A2, B1, B2 (fields 2-5 of a line points,A1,A2,B1,B2,...) against a reference line:
# the four errors in % and their largest magnitude, comma separated.
element_errors() {
  awk -F, -v r="$1" 'BEGIN { split(r, q, ",") }
    { m = 0; s = ""
      for (i = 2; i <= 5; ++i) { e = 100 * ($i - q[i]) / q[i]; a = e < 0 ? -e : e; if (a > m) m = a; s = s sprintf("%.2f,", e) }
      printf "%s%.2f", s, m }' <<<"$2"
}

element_c15_front() {
  local dir="$OUT/element_c15" csv="$OUT/element_c15.csv" dx only="" ref="" line rows=""
  rm -rf "$dir"
  mkdir -p "$dir/runs"
  cp -f "$REPO"/configs/library/runs/nano16/C15_*.json "$dir/runs/"
  [ "$MODE" = full ] || only=--cached-only
  for dx in $(element_c15_spacings); do
    bench_note "element: C15 characteristic at dx = $dx mm${only:+ (cached runs only)}"
    if ! element_c15_calibrate "$dx" "$dir" "$only" >"$dir/.calibrate.log" 2>&1; then
      record_failure "element: C15 at dx = $dx mm: calibrate failed: $(grep -m3 error "$dir/.calibrate.log" | tr '\n' ' ')"
      continue
    fi
    line=$(json_csv "$dir/lib_$dx.json" /elements/0/characteristic/points /elements/0/characteristic/A1 \
      /elements/0/characteristic/A2 /elements/0/characteristic/B1 /elements/0/characteristic/B2 \
      /elements/0/provenance/simulated_revolutions /elements/0/provenance/wall_time_s)
    [ -n "$ref" ] || ref=$line
    rows+="$dx,$line,$(element_errors "$ref" "$line")"$'\n'
  done
  rm -f "$dir/.calibrate.log"
  printf 'dx_mm,points,A1,A2,B1,B2,revolutions,wall_s,err_A1_pct,err_A2_pct,err_B1_pct,err_B2_pct,err_max_pct\n%s' \
    "$rows" | write_atomic "$csv"
  {
    gp_header element_c15
    cat <<'GP'
set title 'C15 characteristic: largest error of A1, A2, B1, B2 against the finest spacing'
set xlabel 'wall time of the runs [s] (1 thread)'
set ylabel 'largest error [%]'
set logscale x
plot 'element_c15.csv' skip 1 using 8:13 with points pt 7 ps 1.5 notitle, \
     '' skip 1 using 8:13:(sprintf('dx = %g mm', $1)) with labels offset 0,1.2 notitle
GP
  } | write_atomic "$OUT/element_c15.gp"
  render_png "$OUT" element_c15
  local how="the runs are those made for the library, and their wall times are theirs"
  [ -n "$only" ] || how="the runs a spacing lacks are made here"
  cat <<EOF
## Element runs

### C15 characteristic against the finest affordable spacing

\`tsesim calibrate --machine nano16 --elements C15 --points 3 --extra-points 0 --dx-mm DX\` with the shipped
library's settings (\`--pbg-Pa 5000 --hold-free-volume --density-diffusion 0.1 --max-density-deviation 0.25\`) on a
copy of the shipped run cache${only:+ with \`--cached-only\`}: $how (1 thread). A plan starts from every cached run
of its spacing, so a spacing may fit more than three points. Errors are against the finest spacing,
$(element_c15_spacings | cut -d' ' -f1) mm. Plot: \`element_c15.png\`.

| dx [mm] | points | A1 | A2 | B1 | B2 | revolutions | wall time [s] | A1 err [%] | A2 err [%] | B1 err [%] | B2 err [%] |
| --- | --- | --- | --- | --- | --- | --- | --- | --- | --- | --- | --- |
EOF
  awk -F, 'NR > 1 { printf "| %s | %s | %.4g | %.4g | %.4g | %.4g | %.3g | %.0f | %s | %s | %s | %s |\n", $1, $2, $3, $4, $5, $6, $7, $8, $9, $10, $11, $12 }' "$csv"
  echo
}

section_element() {
  element_c15_front
  cat <<'EOF'
### Not measured in this suite yet

| benchmark of issue #9 | measured by | state |
| --- | --- | --- |
| Headline: C15 characteristic at dx = 0.15 mm end to end, aim <= 30 min on 2 cores | `tsesim calibrate --machine nano16 --elements C15` | not measured in this suite yet |
| Element sweeps of dx, c, time-step factor, cell length, averaging window | `tsesim element` options | dx above (C15); the rest not measured in this suite yet (c and the time-step factor are swept on exact solutions above) |
| DESIGN.md §7 ideas 1, 2, 4, 5, 7, 8 on and off (periodic cell, c from the pressure scale, steady-state detection with period averaging, warm start, wall terms within the support, tracers) | element runs | not measured in this suite yet |
| DESIGN.md §7 idea 3 (time step at the stability limit) | exact solutions | time-step factor sweep above; adaptive stepping does not exist yet |
| DESIGN.md §7 idea 6 (cell lists, sorting, OpenMP, MPI slabs) | `tsesim sph channel_3d_benchmark` | OpenMP and MPI in the throughput table above; no on/off switch for the rest |
| Defaults of `tsesim calibrate` and `--quick` taken from the element front, and the error each buys | the rows above | not measured in this suite yet |
| Stability map rows with element geometry (tip and flank clearances / dx) | `tsesim element --dx-mm` | not measured in this suite yet |
EOF
}
