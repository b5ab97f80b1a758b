#!/bin/sh
# Regenerates docs/rigs.md and its figures docs/rigs/*.png: runs every experiment of the rigs
# (HBC030, HPD), the small-signal test, the steady-state sweeps (forward with static check
# valves, forward with plate dynamics, recuperation; every point started at its periodic
# steady state by docs/rigs/point.sh and measured by `hydrosim sweep`), every experiment
# again with a second method at a tenth of the tolerance, the HPD experiments at 1e-6..1e-8,
# and the P-gain grids of the oscillation test; then fills the template
# docs/rigs/rigs.template.md with the numbers and draws the figures with `hydrosim plot`.
# Run from the repository root:
#   sh docs/rigs/regenerate.sh          (tens of minutes: the HBC runs dominate)
# Knobs (environment):
#   HYDROSIM  the binary (default target/debug/hydrosim)
#   OUT       the folder written: OUT/rigs.md and OUT/rigs/*.png (default docs)
#   QUICK=1   every run cut short and fewer sweep points: checks that the command works
#             (tests/rigs.rs runs it so); the numbers mean nothing then
#   JOBS      threads of the sweeps (default 2)
#   SWEEP_STOP  the run time of a steady-state point (default 0.4 s; the settling check
#             runs twice that); SW_PILOT the pilot runs that find its start (default 0.2 s);
#             PLATE_Q, FORWARD_Q the flows of the plate and the static sweeps (l/min)
#   SECOND_CUT  a stop time for the HBC experiments' second-method runs (default: their own;
#             ESDIRK34 at a tenth of the tolerance is the slowest part)
#   KEEP      a folder that keeps the result tables (default: a temporary folder, removed)
#   RUN_ONLY  with KEEP: only these parts (experiments second frequency sweeps gains
#             ladder, or one sweep: forward plate recuperation settle), no page
#   EXPERIMENTS  with RUN_ONLY: only these experiments (ids of lib.sh, e.g. "hpd_sine")
#   PARTIAL=1 with REUSE: write the page from the runs that finished, the rest marked
#             "not run" (a run cut short by a deadline)
#   REUSE=1   with KEEP: reuse the tables of an earlier run kept there (only the runs it
#             lacks are made), e.g. to refill the page after an edit of the template
# Needs a POSIX sh, awk and /usr/bin/time. Reads models/ through the binary; writes OUT only.
set -eu
here=$(cd "$(dirname "$0")" && pwd)
bin=${HYDROSIM:-target/debug/hydrosim}
out=${OUT:-docs}
quick=${QUICK:-0}
jobs=${JOBS:-2}
if [ -n "${KEEP:-}" ]; then
    work=$KEEP
    mkdir -p "$work"
else
    work=$(mktemp -d)
    trap 'rm -rf "$work"' EXIT
fi
mkdir -p "$out/rigs" "$work/v" "$work/runs"
. "$here/lib.sh"
. "$here/steady.sh"
. "$here/checks.sh"

# RUN_ONLY: only these runs, into KEEP, and no page (the parts of a run split over
# several invocations; a last one with REUSE=1 writes the page).
if [ -n "${RUN_ONLY:-}" ]; then
    for part in $RUN_ONLY; do
        case $part in
            experiments) experiments_stream ;;
            second) second_method_stream ;;
            frequency) natural_frequency ;;
            sweeps) sweeps ;;
            gains) gain_stream ;;
            ladder) ladder_stream ;;
            forward | plate | recuperation | settle) sweeps "$part" ;;
            *) echo "regenerate: RUN_ONLY: no part \`$part' (experiments second frequency sweeps forward plate recuperation settle gains ladder)" >&2; exit 2 ;;
        esac
    done
    exit 0
fi
# The values of the page, all computed afresh (KEEP may hold an earlier run's).
rm -f "$work"/v/*
# The load when the runs started (kept with the tables, for REUSE).
fresh load && cut -d " " -f 1-3 /proc/loadavg > "$work/runs/load" && echo 0 0 0 > "$work/runs/load.time"
put load "$(cat "$work/runs/load")"
stage "experiments; the second method, the HPD convergence ladder and the gain grids; the small-signal test and the sweeps (three streams)"
experiments_stream > "$work/experiments.log" 2>&1 &
first=$!
(second_method_stream; ladder_stream; gain_stream) > "$work/second.log" 2>&1 &
second=$!
(natural_frequency; sweeps) > "$work/sweeps.log" 2>&1 &
third=$!
wait "$first" || fail "experiments" "$work/experiments.log"
wait "$second" || fail "second method, ladder or gain grid" "$work/second.log"
wait "$third" || fail "the small-signal test or a sweep" "$work/sweeps.log"
sweep_grid
stage "tables"
experiment_tables
comparison_table
ladder_table
gain_table
stage "figures"
figures
put total_wall "$(total_wall)"
mode='full runs'
[ "$quick" = 1 ] && mode='QUICK mode (runs cut short: these numbers mean nothing)'
[ "${REUSE:-0}" = 1 ] && mode="$mode, the page filled from the tables of runs made earlier (REUSE=1)"
[ "${PARTIAL:-0}" = 1 ] && mode="$mode, PARTIAL: the runs marked not run are missing"
put mode "$mode"
fill "$here/rigs.template.md" > "$out/rigs.md"
stage "wrote $out/rigs.md"
