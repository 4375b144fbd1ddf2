#!/usr/bin/env bash
# Reruns every table and figure of this example's README into out/example-scaleup/ (or $OUT), from the shipped
# libraries configs/library/{nano16,micro27}.json. NANO16_LIBRARY=... MICRO27_LIBRARY=... pick others; TSESIM=...
# picks the program (default ./build/tsesim).
set -euo pipefail
cd "$(dirname "$0")/../.."
tsesim=${TSESIM:-./build/tsesim}
nano=${NANO16_LIBRARY:-configs/library/nano16.json}
micro=${MICRO27_LIBRARY:-configs/library/micro27.json}
out=${OUT:-out/example-scaleup}
libs=(--library-from "$nano" --library-to "$micro")

# Step 1: equivalents, both machines' characteristics in one figure each (pressure.png, power.png: Bauer 2016
# Fig. 4.12 redone) and the statements of Bauer 2016 §4.3 checked with the coefficients' errors (bauer2016_checks.md).
"$tsesim" compare "${libs[@]}" -o "$out/compare"
# Step 2: the rules on the derived (geometrically similar) screw, at the 1-D model's 5 mm cells and at half; the
# first also with equal_sme's speed at the coefficients' errors (error_spread.csv). Step 3: a target screw given
# by hand. The three are independent and run side by side.
"$tsesim" -q scaleup nano16_hme "${libs[@]}" --cell-mm 2.5 -o "$out/derived-2.5mm-cells" &
halved=$!
"$tsesim" -q scaleup nano16_hme --screw-to micro27_hme "${libs[@]}" -o "$out/given" &
given=$!
"$tsesim" scaleup nano16_hme "${libs[@]}" --error-spread -o "$out/derived"
wait "$halved"
wait "$given"
# Step 4: a proposal rerun as it is.
"$tsesim" -q run "$out/derived/equal_sme/screw.json" -o "$out/rerun-equal_sme"

# The cells halved: every rule's operating point and figures at 5 mm and at 2.5 mm cells, and how far apart
# (cells.csv; the largest relative difference is printed). Rows pair by label and exponent; a rule that has an
# answer at one cell length only stops the script.
awk -F, -v csv="$out/cells.csv" 'NR == FNR { if (FNR > 1) half[$1 "," $2] = $0; next }
  FNR == 1 { n = split($0, name, ","); print "label,quantity,value_5mm,value_2.5mm,relative_difference" > csv; next }
  { key = $1 "," $2; label = $2 == "" ? $1 : $1 " x=" $2
    if (!(key in half)) { printf "cells halved: %s has no answer at 2.5 mm cells\n", label; missing = 1; next }
    split(half[key], h, ",")
    for (k = 3; k <= n; ++k) {
      if ($k == "" || h[k] == "") continue
      d = ($k == 0) ? 0 : (h[k] - $k) / $k; if (d < 0) d = -d
      if (d > worst) { worst = d; where = label " " name[k] }
      printf "%s,%s,%.8g,%.8g,%.3e\n", label, name[k], $k, h[k], d > csv }
  }
  END { printf "cells halved: largest relative difference %.2e (%s)\n", worst, where; exit missing }' \
  "$out/derived-2.5mm-cells/tradeoff.csv" "$out/derived/tradeoff.csv" >&2
