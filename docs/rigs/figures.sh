#!/bin/sh
# Regenerates the figures of docs/rigs.md: each drive on the sine and the ramp, simulated with
# the experiment's own settings, then drawn by `hydrosim plot`. Run from the repository root:
#   sh docs/rigs/figures.sh            (about 5 min on one core: the HBC runs dominate)
# HYDROSIM names the binary (default target/debug/hydrosim); STOP shortens every run (the
# test that checks this script sets it; the committed figures are from full runs).
set -eu
bin=${HYDROSIM:-target/debug/hydrosim}
out=${OUT:-docs/rigs}
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
stop=${STOP:+--stop $STOP}
for drive in HBC030 HPD; do
    for experiment in SineTracking RampTracking; do
        csv="$work/$drive-$experiment.csv"
        # shellcheck disable=SC2086
        "$bin" simulate "$drive.Experiments.$experiment" $stop \
            --vars 'x_ref,drive.x,drive.v,drive.port_A.p' --out "$csv"
        name=$(echo "$drive-$experiment" | tr 'A-Z' 'a-z')
        "$bin" plot "$csv" --vars x_ref,drive.x --size 900x450 -o "$out/$name-position.png"
        "$bin" plot "$csv" --vars drive.v --size 900x450 -o "$out/$name-velocity.png"
        "$bin" plot "$csv" --vars drive.port_A.p --size 900x450 -o "$out/$name-pA.png"
    done
done
