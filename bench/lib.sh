# Helpers shared by bench/run_benchmarks and its sections (sourced, never run). They expect OUT (the output
# folder) and FAILURES (the file that collects the suite's failures) to be set.

bench_note() { printf '[bench %s] %s\n' "$(date +%H:%M:%S)" "$*" >&2; }

# Writes stdin to FILE through a temporary name in the same folder and a rename, so that a reader sees the
# old file or the whole new one, never a part.
write_atomic() {
  local file=$1
  cat >"$file.tmp.$$" && mv -f "$file.tmp.$$" "$file"
}

now_s() { date +%s.%N; }
elapsed_s() { awk -v a="$1" -v b="$(now_s)" 'BEGIN { printf "%.2f", b - a }'; }

# 1-minute load average: the machine is shared, so every section states how busy it was.
load_1min() { cut -d' ' -f1 /proc/loadavg; }

# A failure of the suite: listed at the top of benchmarks.md, and the suite exits 1.
record_failure() { printf -- '- %s\n' "$*" >>"$FAILURES"; }

# Markdown table from a CSV file (header first; the fields hold no commas).
csv_to_md() {
  awk -F, 'NR == 1 { sep = "|"; for (i = 1; i <= NF; ++i) sep = sep " --- |" }
           { row = "|"; for (i = 1; i <= NF; ++i) row = row " " $i " |"; print row; if (NR == 1) print sep }' "$1"
}

# Renders DIR/STEM.png from DIR/STEM.gp. Like common/plot.hpp, the script (with its terminal) and the CSV
# it reads stay beside the picture, so `cd DIR && gnuplot STEM.gp` redraws it without rerunning anything.
# A missing or failing gnuplot leaves the script and says so; the numbers are in the tables either way.
render_png() {
  local dir=$1 stem=$2
  if ! command -v gnuplot >/dev/null; then
    bench_note "gnuplot not found: $dir/$stem.gp written, $stem.png not rendered (apt-get install gnuplot-nox)"
    return 0
  fi
  if (cd "$dir" && sed "s|^set output '$stem.png'|set output '.$stem.tmp.png'|" "$stem.gp" | gnuplot 2>".$stem.log") &&
    [ -s "$dir/.$stem.tmp.png" ]; then
    mv -f "$dir/.$stem.tmp.png" "$dir/$stem.png"
    rm -f "$dir/.$stem.log"
  else
    bench_note "gnuplot failed on $dir/$stem.gp (see $dir/.$stem.log)"
    rm -f "$dir/.$stem.tmp.png"
  fi
}

# The first lines of a gnuplot script: PNG terminal and output, CSV input.
gp_header() {
  printf "set terminal pngcairo size 1000,700 font 'Sans,11' noenhanced\nset output '%s.png'\n" "$1"
  printf "set datafile separator ','\nset key outside right top\nset grid\n"
}

# JSON by JSON pointer through bench_json (built with the suite): one line per value, null when missing.
json_get() { "$BENCH_BIN/bench_json" get "$@"; }
# FILE (or - for stdin) with values replaced, POINTER=JSON each, to stdout.
json_set() { "$BENCH_BIN/bench_json" set "$@"; }
# Values of several pointers as one comma-separated CSV fragment.
json_csv() { json_get "$@" | paste -sd, -; }
# Floating-point arithmetic: calc EXPR prints the awk expression's value with 10 significant digits.
calc() { awk "BEGIN { printf \"%.10g\", $1 }"; }

# Every combination of five space-separated lists, one per line, the last list varying fastest (a map's plan).
combinations5() {
  local a b c d e
  for a in $1; do for b in $2; do for c in $3; do for d in $4; do for e in $5; do
    echo "$a $b $c $d $e"
  done; done; done; done; done
}
