#!/usr/bin/env bash
# Test (ctest bench.stability_classes): the stability map classes three cells whose outcome is known, through
# the real `tsesim sph`: a resolved drag flow with back-flow (stable, within the tolerance of the exact mean
# velocity), a force far past back-flow at c = 1 m/s (the guard's Mach limit: v -> 2.25 m/s > 0.5 c), a
# time step beyond the limits (refused at input), and two runs that end off the exact answer and say why: back-flow
# in a gap of 2 dx (unresolved) and a drag flow with p_bg = 1000 Pa that has not settled after one viscous time.
# Usage: bench/check_stability_classes.sh BUILD_DIR
set -euo pipefail
HERE=$(cd "$(dirname "${BASH_SOURCE[0]}")" && pwd)
REPO=$(dirname "$HERE")
TSESIM="$1/tsesim"
BENCH_BIN="$1/bench"
MODE=quick
OUT=$(mktemp -d)
trap 'rm -rf "$OUT"' EXIT
FAILURES="$OUT/.failures"
: >"$FAILURES"
export OMP_NUM_THREADS=1
source "$HERE/lib.sh"
source "$HERE/sections/stability.sh"

status=0
expect() {
  local want=$1 row
  shift
  row=$(stability_cell "$@")
  if [ "$(cut -d, -f6 <<<"$row")" != "$want" ]; then
    echo "FAIL: cell (gap_dx c p_bg k dt_factor) = ($*): expected $want, got: $row"
    status=1
  else
    echo "ok: ($*) $want: $(cut -d, -f12,14 <<<"$row")"
  fi
}
expect stable 8 1 0 3 1
expect guard 8 1 0 300 1
expect refused 8 1 0 3 1.5
expect warned 2 1 0 3 1
expect warned 8 1 1000 0 1
exit $status
