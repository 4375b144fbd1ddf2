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

"$tsesim" compare "${libs[@]}" -o "$out/compare"
"$tsesim" scaleup nano16_hme "${libs[@]}" -o "$out/derived"
"$tsesim" scaleup nano16_hme --screw-to micro27_hme "${libs[@]}" -o "$out/given"
"$tsesim" -q run "$out/derived/equal_sme/screw.json" -o "$out/rerun-equal_sme"
