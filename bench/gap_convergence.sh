#!/usr/bin/env bash
# C15's characteristic against the particle spacing, with and without the unresolved-gap model, extrapolated to zero
# spacing (tsesim convergence). The runs without the model are in the shipped run cache (configs/library/runs/nano16);
# those with it of the model's formulation 2 (docs/gap-model.md) are there from 0.6 to 0.2 mm. --gap-dx takes the gap
# series' spacings in mm; --run computes the runs that are missing (0.15 mm: 1.6 h on 2 busy cores).
# usage: bench/gap_convergence.sh [-o DIR] [--build DIR] [--run] [--element ID] [--gap-dx "DX ..."]
set -euo pipefail
REPO=$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)
# The repository's configs, from whatever folder this runs in.
export TSESIM_CONFIG_DIR="${TSESIM_CONFIG_DIR:-$REPO/configs}"
OUT="$REPO/out/gap-convergence" BUILD="$REPO/build" CACHED="--cached-only" ELEMENT=C15
GAP_DX="0.6 0.5 0.4 0.3 0.25 0.2 0.15"
while [ $# -gt 0 ]; do
  case $1 in
  -o) OUT=${2:?-o needs a folder}; shift ;;
  --build) BUILD=${2:?--build needs a folder}; shift ;;
  --run) CACHED="" ;;
  --element) ELEMENT=${2:?--element needs an ID}; shift ;;
  --gap-dx) GAP_DX=${2:?--gap-dx needs spacings}; shift ;;
  *) echo "error: unknown argument '$1'" >&2; exit 2 ;;
  esac
  shift
done
RESOLVED_DX="0.6 0.5 0.4 0.3 0.15"
WORK=$(mktemp -d)
trap 'rm -rf "$WORK"' EXIT
calibrate() {  # label dx extra-options...
  local label=$1 dx=$2; shift 2
  "$BUILD/tsesim" -q -j2 calibrate --machine nano16 --elements "$ELEMENT" --points 3 --extra-points 0 --dx-mm "$dx" \
    --spin-up-rev 0 $CACHED --output "$WORK/$label-$dx.json" -o "$WORK/cal-$label-$dx" "$@" >"$WORK/$label-$dx.log" 2>&1 ||
    { echo "calibrate $label at $dx mm failed:" >&2; tail -3 "$WORK/$label-$dx.log" >&2; exit 1; }
  printf '%s' "$WORK/$label-$dx.json"
}
gap="" resolved=""
for dx in $GAP_DX; do gap+="${gap:+,}$(calibrate gap "$dx" --gap-model)"; done
for dx in $RESOLVED_DX; do resolved+="${resolved:+,}$(calibrate resolved "$dx")"; done
rm -rf "$OUT"
"$BUILD/tsesim" convergence --element "$ELEMENT" --series "gap=$gap" --series "resolved=$resolved" -o "$OUT"
