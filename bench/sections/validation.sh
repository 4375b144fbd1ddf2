# Run time against error on exact solutions (sourced by bench/run_benchmarks): `tsesim validate` for plane
# Poiseuille and Taylor-Couette, sweeping the resolution (both kernels), the speed of sound c, the time-step
# factor and the run length; each case's error against the solver's wall time, with its Pareto front.

# One run per line: sweep kernel resolution sound_speed_m_s dt_factor viscous_times. The base point (the
# case's validated set-up) is in the resolution sweep; the other sweeps vary one knob from it.
validation_plan() {
  local base=$1 vt=$2 resolutions=$3 wendland=$4 speeds=$5 factors=$6 lengths=$7 r x
  for r in $resolutions; do echo "resolution cubic_spline $r 1 1 $vt"; done
  for r in $wendland; do echo "resolution wendland_c2 $r 1 1 $vt"; done
  for x in $speeds; do echo "sound_speed cubic_spline $base $x 1 $vt"; done
  for x in $factors; do echo "dt_factor cubic_spline $base 1 $x $vt"; done
  for x in $lengths; do echo "viscous_times cubic_spline $base 1 1 $x"; done
}

# Plans per case. Poiseuille costs ~ resolution^3 (particles x steps), Taylor-Couette ~ resolution^4.
validation_case_plan() {
  local case=$1
  if [ "$MODE" = full ]; then
    case $case in
    poiseuille) validation_plan 16 1.0 "8 12 16 24 32 48 64" "8 12 16 24 32 48" "0.25 0.5 2 4" "0.25 0.5" "0.5 0.75 1.5 2" ;;
    taylor_couette) validation_plan 10 0.8 "8 10 12 16 20 24" "8 10 12 16 20" "0.25 0.5 2 4" "0.25 0.5" "0.4 0.6 1.2 1.6" ;;
    esac
  else
    case $case in
    poiseuille) validation_plan 16 1.0 "8 12 16 24" "8 12 16" "0.5 2" "0.5" "0.5 1.5" ;;
    taylor_couette) validation_plan 10 0.8 "8 10 12 14" "8 10" "0.5 2" "0.5" "0.4 1.2" ;;
    esac
  fi
}

# Error against wall time of one case into validation_<case>.csv; its front into validation_<case>_front.csv.
validation_case() {
  local case=$1 csv="$OUT/validation_$case.csv" rows="" sweep kernel res c dtf vt json line
  local header="case,sweep,kernel,resolution,sound_speed_m_s,dt_factor,viscous_times,particles,steps,solver_s,error_main,error_profile,error_max"
  while read -r sweep kernel res c dtf vt; do
    bench_note "validation: $case $sweep: $kernel, $res across, c = $c m/s, dt factor $dtf, $vt viscous times"
    if ! json=$("$TSESIM" -q validate "$case" --json --resolution "$res" --kernel "$kernel" --sound-speed-m-s "$c" \
      --dt-factor "$dtf" --viscous-times "$vt" 2>"$OUT/.validate.err"); then
      record_failure "validation $case ($sweep, $kernel, $res across, c $c, dt factor $dtf): tsesim validate failed: $(tr '\n' ' ' <"$OUT/.validate.err")"
      continue
    fi
    # Element 0 is the case's main quantity (mean velocity, torque), 1 its velocity profile; the front uses the
    # larger of the two errors.
    line=$(json_csv - /0/particles /0/steps /0/seconds /0/rel_error /1/rel_error <<<"$json")
    rows+="$case,$sweep,$kernel,$res,$c,$dtf,$vt,$line,$(awk -F, '{ print ($4 > $5 ? $4 : $5) }' <<<"$line")"$'\n'
  done < <(validation_case_plan "$case")
  rm -f "$OUT/.validate.err"
  printf '%s\n%s' "$header" "$rows" | write_atomic "$csv"
  # Pareto front: in order of wall time, each run whose error is below that of every faster run.
  { echo "$header"; tail -n +2 "$csv" | sort -t, -k10,10g | awk -F, 'NR == 1 || $13 < best { print; best = $13 }'; } |
    write_atomic "$OUT/validation_${case}_front.csv"
  validation_plot "$case"
}

validation_plot() {
  local case=$1 stem="validation_$case"
  {
    gp_header "$stem"
    cat <<EOF
set title '$case: larger of the main-quantity and profile errors against solver wall time'
set logscale xy
set xlabel 'solver wall time [s] (shared 2-core machine)'
set ylabel 'relative error [-]'
sel(s, k) = (strcol(2) eq s && strcol(3) eq k) ? \$13 : 1/0
plot '$stem.csv' using 10:(sel('resolution', 'cubic_spline')) with linespoints pt 7 title 'resolution, cubic spline', \\
     '' using 10:(sel('resolution', 'wendland_c2')) with linespoints pt 5 title 'resolution, Wendland C2', \\
     '' using 10:(sel('sound_speed', 'cubic_spline')) with points pt 9 ps 1.5 title 'speed of sound c', \\
     '' using 10:(sel('dt_factor', 'cubic_spline')) with points pt 11 ps 1.5 title 'time-step factor', \\
     '' using 10:(sel('viscous_times', 'cubic_spline')) with points pt 13 ps 1.5 title 'run length (viscous times)', \\
     '${stem}_front.csv' using 10:13 with steps lw 2 lc rgb 'black' title 'Pareto front'
EOF
  } | write_atomic "$OUT/$stem.gp"
  render_png "$OUT" "$stem"
}

# The front of one case as a Markdown table.
validation_front_md() {
  awk -F, 'NR == 1 { print "| sweep | kernel | across | c [m/s] | dt factor | viscous times | particles | steps | solver [s] | main error | profile error |"
                     print "| --- | --- | --- | --- | --- | --- | --- | --- | --- | --- | --- |"; next }
           { printf "| %s | %s | %s | %s | %s | %s | %s | %s | %.2f | %.2f %% | %.2f %% |\n", $2, $3, $4, $5, $6, $7, $8, $9, $10, 100 * $11, 100 * $12 }' "$1"
}

section_validation() {
  local t0 load case
  t0=$(now_s)
  load=$(load_1min)
  for case in poiseuille taylor_couette; do validation_case "$case"; done
  cat <<EOF
## Run time against error: exact solutions

\`tsesim validate CASE --json\` with the options in each row (one thread; wall time is the solver's own, without
start-up). Error: the larger of the relative errors of the case's main quantity (plane Poiseuille: mean velocity;
Taylor-Couette: torque on the inner cylinder) and of its velocity profile (relative L2 over the particles). All
runs: \`validation_<case>.csv\`; plot: \`validation_<case>.png\`. Below, each case's Pareto front: no run of the sweep is both
faster and more accurate than a run listed. Load average at the start: $load; section time $(elapsed_s "$t0") s.

EOF
  for case in poiseuille taylor_couette; do
    printf '### %s (%d runs)\n\n' "$case" "$(($(wc -l <"$OUT/validation_$case.csv") - 1))"
    validation_front_md "$OUT/validation_${case}_front.csv"
    echo
  done
}
