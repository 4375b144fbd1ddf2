#!/usr/bin/env bash
# Reruns every table and figure of this example's README into out/example-scaleup/. Until the calibrated
# libraries configs/library/{nano16,micro27}.json ship, it uses the MADE-UP test libraries: the numbers then
# exercise the method and are not results. Override with NANO16_LIBRARY=... MICRO27_LIBRARY=...; TSESIM=...
# picks the program (default ./build/tsesim).
set -euo pipefail
cd "$(dirname "$0")/../.."
tsesim=${TSESIM:-./build/tsesim}
nano=${NANO16_LIBRARY:-tests/onedmodel/data/test_library.json}
micro=${MICRO27_LIBRARY:-tests/scaleup/data/micro27_test_library.json}
out=out/example-scaleup
libs=(--library-from "$nano" --library-to "$micro")

"$tsesim" compare "${libs[@]}" -o "$out/compare"
"$tsesim" scaleup nano16_hme "${libs[@]}" -o "$out/derived"
"$tsesim" scaleup nano16_hme --screw-to micro27_hme "${libs[@]}" -o "$out/given"
"$tsesim" -q run "$out/derived/equal_sme/screw.json" -o "$out/rerun-equal_sme"
