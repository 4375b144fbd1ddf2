# The 1-D model (sourced by bench/run_benchmarks): bench_onedmodel_steady on NANO16 screws of 10, 40 and 200
# elements with the tests' made-up library, start-up to steady state and a feed step 1.0 -> 1.3 kg/h at
# 150 rpm. The 40-element start-up has the target < 0.2 s; missing it is a failure of the suite.

section_onedmodel() {
  local csv="$OUT/onedmodel.csv" t0 load repeats=5 n rc out
  [ "$MODE" = full ] && repeats=20
  t0=$(now_s)
  load=$(load_1min)
  {
    echo "elements,phase,cells,cvode_steps,process_time_to_steady_s,die_bar,wall_s,repeats"
    for n in 10 40 200; do
      bench_note "1-D model: $n elements"
      rc=0
      out=$("$BENCH_BIN/bench_onedmodel_steady" "$n" "$repeats" 2>&1) || rc=$?
      # Lines `phase P elements N cells C cvode_steps S steady_at_s T imbalance I die_bar D wall_s W repeats R`.
      awk '$1 == "phase" { printf "%s,%s,%s,%s,%s,%s,%s,%s\n", $4, $2, $6, $8, $10, $14, $16, $18 }' <<<"$out"
      case $rc in
      0) ;;
      1) record_failure "1-D model: $n-element start-up missed its target: $(grep target <<<"$out")" ;;
      *) record_failure "1-D model: bench_onedmodel_steady $n failed (exit $rc): $(tr '\n' ' ' <<<"$out")" ;;
      esac
    done
  } | write_atomic "$csv"
  cat <<EOF
## 1-D model

\`bench_onedmodel_steady N $repeats\` (N = 10, 40, 200 elements; \`tests/onedmodel/data/test_library.json\`, made-up
test data): start-up from empty to steady state at 1.0 kg/h and 150 rpm, then from that state a feed step to
1.3 kg/h until the new steady state. Wall time: best of $repeats, one thread. Target of the 40-element start-up:
< 0.2 s. Load average at the start: $load; section time $(elapsed_s "$t0") s.

| elements | phase | cells | CVODE steps | process time to steady [s] | die pressure [bar] | wall time [s] |
| --- | --- | --- | --- | --- | --- | --- |
EOF
  awk -F, 'NR > 1 { printf "| %s | %s | %s | %s | %s | %s | %.4f |\n", $1, ($2 == "startup" ? "start-up" : "feed step"), $3, $4, $5, $6, $7 }' "$csv"
}
