# Stability stress map (sourced by bench/run_benchmarks): plane drag flow (configs/scenes/drag_channel_stress.json,
# top wall at U = 1 cm/s along z) against an adverse body force, over time-step factor x c x p_bg x f_z x
# clearance/dx. f_z is given as k = f/f0 with f0 = 6 nu U / W^2, the force of zero net flow: back-flow at the
# fixed wall starts at k = 1/3, and k = 300 is far past it. Each cell runs `tsesim sph` and is classed:
#   stable   exit 0 with a finite state and the exact mean velocity U/2 (1 - k) within STABILITY_TOLERANCE
#   guard    exit 3, stopped by the stability guard; its diagnosis is kept
#   refused  exit 2, the input check refuses the cell (a step beyond the limits, a gap that holds no particle)
#   warned   exit 0 off the exact answer, with a warning that says why (run.json results.warnings: an unresolved
#            gap, a flow that had not settled; sph/scene/scene_checks.hpp)
# and anything else is a failure of the suite: a non-finite result, a hang (no exit within the time limit),
# a crash, or garbage (exit 0, no warning, but the mean velocity off the exact answer by more than the tolerance).

# Four times the 2.5 % error of the validated 8-across Poiseuille mean: a resolved gap meets it with margin,
# so a completed run beyond it is not an answer.
STABILITY_TOLERANCE=0.10
STABILITY_TIME_LIMIT_S=300  # a quick cell takes seconds; one that runs this long has hung
STABILITY_U=0.01 STABILITY_NU=1e-4 STABILITY_DX_MM=0.1

# The map's axes; each line of the plan is one cell: gap_dx c_m_s p_bg_Pa k dt_factor.
stability_axes() {
  if [ "$MODE" = full ]; then
    GAPS="1 2 4 8 16" SPEEDS="0.2 1 5 10" PRESSURES="0 100 1000 10000" FORCES="0 0.33 1 3 30 300 3000" FACTORS="0.25 0.5 1"
  else
    GAPS="1 2 4 8" SPEEDS="0.2 1 5" PRESSURES="0 1000" FORCES="0 3 30 300" FACTORS="0.5 1"
  fi
}
stability_plan() {
  combinations5 "$GAPS" "$SPEEDS" "$PRESSURES" "$FORCES" "$FACTORS"
  # Edges that the input check must refuse: a step beyond the limits, a gap narrower than one lattice row.
  echo "8 1 0 3 1.5"
  echo "0.5 1 0 3 1"
}

# The cell's scene: gap W = g dx, run for one viscous time of the wider of W and 8 dx (steady to e^-pi^2).
stability_scene() {
  local g=$1 c=$2 p=$3 k=$4 d=$5 W f t
  W=$(calc "$g * $STABILITY_DX_MM")
  f=$(calc "-$k * 6 * $STABILITY_NU * $STABILITY_U / ($W * 1e-3)^2")
  t=$(calc "(($g > 8 ? $g : 8) * $STABILITY_DX_MM * 1e-3)^2 / $STABILITY_NU")
  json_set "$REPO/configs/scenes/drag_channel_stress.json" "/box/hi_mm/1=$W" "/walls/1/point_mm/1=$W" \
    "/walls/1/velocity_m_s=[0, 0, $STABILITY_U]" "/fluid/sound_speed_m_s=$c" "/fluid/background_pressure_Pa=$p" \
    "/numerics/dt_factor=$d" "/body_force_m_s2=[0, 0, $f]" "/duration_s=$t" "/output/interval_s=$(calc "$t / 20")"
}

# One cell: prints its CSV row (gap_dx,c,p_bg,k,dt_factor,class,exit,wall_s,steps,mean_vz,exact_vz,error,max_density_deviation,diagnosis).
stability_cell() {
  local g=$1 c=$2 p=$3 k=$4 d=$5 dir="$OUT/stability/cell" rc=0 t0 class diag="" steps="" vz="" err="" dev=""
  local exact
  exact=$(awk -v U=$STABILITY_U -v k="$k" 'BEGIN { printf "%.6g", U / 2 * (1 - k) }')
  rm -rf "$dir" && mkdir -p "$dir"
  stability_scene "$@" >"$dir/scene.json"
  t0=$(now_s)
  timeout "$STABILITY_TIME_LIMIT_S" "$TSESIM" -q sph "$dir/scene.json" -o "$dir/run" 2>"$dir/stderr" >/dev/null || rc=$?
  local wall
  wall=$(elapsed_s "$t0")
  diag=$(sed -e 's/^error: //' -e 's/^simulation unstable: //' -e "s|$dir/||" "$dir/stderr" | tr '\n,' ' ;' | sed 's/ *$//')
  [ "$rc" = 0 ] && [ ! -s "$dir/run/run.json" ] && rc=1 diag="exit 0 without run.json"
  case $rc in
  0)
    local r="$dir/run/run.json"
    IFS=, read -r steps vz dev vx vy < <(json_csv "$r" /results/steps /results/mean_velocity_m_s/2 \
      /results/max_density_deviation /results/mean_velocity_m_s/0 /results/mean_velocity_m_s/1)
    # run.json holds a non-finite number as null.
    if [[ ",$vz,$dev,$vx,$vy," == *,null,* ]]; then
      class=nan diag="completed with a non-finite mean velocity or density"
    elif err=$(awk -v v="$vz" -v e="$exact" -v U=$STABILITY_U 'BEGIN { d = e < 0 ? -e : e; if (d < U / 2) d = U / 2
                                                                 x = v - e; printf "%.4g", (x < 0 ? -x : x) / d }') &&
      awk -v e="$err" -v t=$STABILITY_TOLERANCE 'BEGIN { exit !(e <= t) }'; then
      class=stable
    else
      local warning
      warning=$(json_get "$r" /results/warnings/0)
      if [ "$warning" != null ]; then
        class=warned diag="mean velocity $vz m/s against the exact $exact m/s; warned: $(tr ',' ';' <<<"$warning")"
      else
        class=garbage diag="completed without a warning; mean velocity $vz m/s against the exact $exact m/s"
      fi
    fi
    ;;
  2) class=refused ;;
  3) class=guard ;;
  124) class=hang diag="no exit within $STABILITY_TIME_LIMIT_S s" ;;
  *) class=crash diag="exit $rc: $diag" ;;  # a crash, or exit 0 without its run.json
  esac
  case $class in
  stable | guard | refused | warned) ;;
  *)
    mkdir -p "$OUT/stability/failed"
    cp "$dir/scene.json" "$OUT/stability/failed/gap${g}_c${c}_p${p}_k${k}_dt${d}.json"
    ;;
  esac
  echo "$g,$c,$p,$k,$d,$class,$rc,$wall,$steps,$vz,$exact,$err,$dev,$diag"
}

# Guard diagnoses by kind, from the start of their text (CSV column COL, default 14; the class is column 6).
stability_guard_kind() {
  awk -F, -v c="${2:-14}" '$6 == "guard" { t = $c; k = t; sub(/ .*/, "", k)
             if (t ~ /^density/) k = "density limit"; else if (t ~ /^speed/) k = "Mach limit";
             else if (t ~ /^non-finite/) k = "non-finite state"; else if (t ~ /inside the solid/) k = "particle in a wall";
             else if (t ~ /^kinetic/) k = "kinetic-energy growth"; n[k]++ }
           END { for (k in n) printf "%s: %d; ", k, n[k] }' "$1" | sed 's/; $//'
}

# Counts of each class along one axis (CSV column `col`, named `name`).
stability_margin_md() {
  local csv=$1 col=$2 name=$3
  echo "| $name | stable | guard | refused | warned | failures |"
  echo "| --- | --- | --- | --- | --- | --- |"
  awk -F, -v c="$col" 'NR > 1 { v = $c; if (!(v in seen)) { seen[v] = 1; order[++n] = v }
                                if ($6 == "stable" || $6 == "guard" || $6 == "refused" || $6 == "warned") cnt[v, $6]++; else cnt[v, "fail"]++ }
                       END { for (i = 1; i <= n; ++i) { v = order[i]
                               printf "| %s | %d | %d | %d | %d | %d |\n", v, cnt[v, "stable"], cnt[v, "guard"], cnt[v, "refused"], cnt[v, "warned"], cnt[v, "fail"] } }' "$csv"
}

# One panel per (p_bg, c): f/f0 across, gap up, the cell's class as a coloured square per time-step factor.
stability_plot() {
  local stem=stability_map i=0 j=0 k d p c nf kx="" dx="" xtics=""
  nf=$(wc -w <<<"$FACTORS")
  # kx(k): the index of a force value; dx(d): the offset of a time-step factor within its cell.
  for k in $FORCES; do kx+="k == $k ? $i : " xtics+="${xtics:+, }'$k' $i"; i=$((i + 1)); done
  for d in $FACTORS; do dx+="d == $d ? $(awk -v j=$j -v n="$nf" 'BEGIN { print (j - (n - 1) / 2) * 0.25 }') : "; j=$((j + 1)); done
  {
    gp_header "$stem" | sed 's/size 1000,700/size 1400,900/'
    cat <<EOF
set key off
set multiplot layout $(wc -w <<<"$PRESSURES"),$(wc -w <<<"$SPEEDS") title 'green stable, orange guard stop, grey refused, olive warned, red failure; left to right in a cell: time-step factor $FACTORS'
set logscale y 2
set xlabel 'k = f/f0'
set ylabel 'gap / dx'
set xtics ($xtics)
set xrange [-0.5:$((i - 1)).5]
set yrange [0.35:$(awk -v g="${GAPS##* }" 'BEGIN { print g * 1.4 }')]
kx(k) = ${kx}1/0
dx(d) = ${dx}1/0
col(s) = s eq 'stable' ? 0x2ca02c : s eq 'guard' ? 0xff7f0e : s eq 'refused' ? 0x999999 : s eq 'warned' ? 0xbcbd22 : 0xd62728
EOF
    for p in $PRESSURES; do
      for c in $SPEEDS; do
        printf "set title 'p_bg = %s Pa, c = %s m/s'\n" "$p" "$c"
        printf "plot 'stability.csv' using (\$2 == %s && \$3 == %s ? kx(\$4) + dx(\$5) : 1/0):1:(col(strcol(6))) with points pt 5 ps 2 lc rgb variable\n" "$c" "$p"
      done
    done
    echo "unset multiplot"
  } | write_atomic "$OUT/$stem.gp"
  render_png "$OUT" "$stem"
}

# One failure line per failing class, with its cells counted along each axis (the cells are in the CSV).
stability_record_failures() {
  local csv=$1 class
  for class in nan hang crash garbage; do
    [ "$(stability_count "$csv" $class)" = 0 ] && continue
    record_failure "stability map: $(stability_count "$csv" $class) cells $class$([ $class = garbage ] && echo " (exit 0 but off the exact mean velocity by more than $(calc "100 * $STABILITY_TOLERANCE") %)"); $(
      awk -F, -v k=$class 'NR == 1 { for (i = 1; i <= 5; ++i) name[i] = $i }
        NR > 1 && $6 == k { for (i = 1; i <= 5; ++i) { if (!((i, $i) in n)) order[i] = order[i] " " $i; n[i, $i]++ } }
        END { for (i = 1; i <= 5; ++i) { s = s (i > 1 ? "; " : "") "by " name[i] ":"; m = split(order[i], v, " ")
                for (j = 1; j <= m; ++j) s = s " " v[j] " (" n[i, v[j]] ")" }
              print s }' "$csv"); cells in stability.csv, scenes in stability/failed/"
  done
}

stability_count() { awk -F, -v k="$2" 'NR > 1 && $6 == k { n++ } END { print n + 0 }' "$1"; }

section_stability() {
  local csv="$OUT/stability.csv" t0 load cells
  t0=$(now_s)
  load=$(load_1min)
  stability_axes
  rm -rf "$OUT/stability" && mkdir -p "$OUT/stability"
  cells=$(stability_plan | wc -l)
  {
    echo "gap_dx,c_m_s,p_bg_Pa,k,dt_factor,class,exit,wall_s,steps,mean_vz_m_s,exact_vz_m_s,error,max_density_deviation,diagnosis"
    local n=0 line
    while read -r line; do
      n=$((n + 1))
      ((n % 20 == 1)) && bench_note "stability: cell $n of $cells"
      # shellcheck disable=SC2086
      stability_cell $line
    done < <(stability_plan)
  } | write_atomic "$csv"
  rm -rf "$OUT/stability/cell"
  stability_record_failures "$csv"
  stability_plot
  cat <<EOF
## Stability stress map

Plane drag flow, \`configs/scenes/drag_channel_stress.json\` varied by \`bench/sections/stability.sh\`: the top wall
moves at U = 1 cm/s along z, an adverse body force f_z = -k f0 acts (f0 = 6 nu U / W^2 gives zero net flow;
back-flow at the fixed wall from k = 1/3), each cell runs one viscous time of the wider of its gap and 8 dx with
\`tsesim sph\`. Axes: gap/dx $GAPS; c $SPEEDS m/s; p_bg $PRESSURES Pa; k $FORCES; time-step factor
$FACTORS; plus two cells the input check must refuse (factor 1.5; a gap of 0.5 dx). Stable means exit 0, a finite
state and the exact mean velocity U/2 (1 - k) within $(awk -v t=$STABILITY_TOLERANCE 'BEGIN { print 100 * t }') % of max(|exact|, U/2); exit 3 with a diagnosis is
a guard stop; exit 2 a refusal; a completed run off the exact answer that says why in a warning (an unresolved gap,
a flow that had not settled; \`sph/scene/scene_checks.hpp\`) is warned; anything else (non-finite, hang, crash, a
completed run off the exact answer without a warning: garbage) is a failure of the suite. Every cell with its diagnosis: \`stability.csv\`; picture: \`stability_map.png\`. Load average
at the start: $load; section time $(elapsed_s "$t0") s.

$cells cells: $(stability_count "$csv" stable) stable, $(stability_count "$csv" guard) stopped by the guard ($(stability_guard_kind "$csv")), $(stability_count "$csv" refused) refused, $(stability_count "$csv" warned) warned,
$(($(stability_count "$csv" nan) + $(stability_count "$csv" hang) + $(stability_count "$csv" crash) + $(stability_count "$csv" garbage))) failures (non-finite $(stability_count "$csv" nan), hang $(stability_count "$csv" hang), crash $(stability_count "$csv" crash), garbage $(stability_count "$csv" garbage)).

EOF
  stability_margin_md "$csv" 1 "gap / dx"
  echo
  stability_margin_md "$csv" 4 "k = f/f0"
  echo
  stability_margin_md "$csv" 2 "c [m/s]"
  echo
  stability_margin_md "$csv" 3 "p_bg [Pa]"
  echo
  stability_margin_md "$csv" 5 "time-step factor"
}
