#!/bin/sh
# One steady-state point of docs/rigs/regenerate.sh, started at its periodic steady state:
#   sh docs/rigs/point.sh MODE CLASS DUTY Q_LOAD DIR
# MODE is forward (throttle A -> T) or recuperation (load source -> A); CLASS a
# SteadyStateForward* or SteadyStateRecuperation model; DIR a folder of its own.
#
# Why: node A's accumulator on the throttle is a slow first-order system (time constant
# C_acc / (dq_load/dp_A), up to seconds at low flow), so a run from a guessed pressure is
# still charging the accumulator when its window is averaged. The start pressure p_start is
# therefore found first, by a secant iteration on short pilot runs of SW_PILOT s: over their
# second half, r = V_C / V_A, the volume stored at node A (accumulator and hose oil) over the
# volume through the load, must vanish. The measured run then starts at that p_start, and
# its own window reports the same kind of check, E_C/E_S (forward) or E_C/E_L (recuperation),
# the energy stored at node A over the supply (load) energy of the window.
#
# Known limit (measured at duty 0.25): with check-valve plate dynamics r scatters by about
# +-0.05 between starts 0.01 bar apart (irregular plate motion over 5-period windows), and
# at 2 l/min it stays near -0.14 for every start from 16 to 38 bar (a start-up transient of
# the plates longer than the pilot), so the iteration can end far from the steady state;
# the measured run's E_C/E_S then marks the point not settled. Static valves converge (1 and
# 5 l/min in 3-5 pilots); at 2 l/min, 40.5 bar, the accumulator's pre-charge kink (40 bar)
# slows the secant, so 5 pilots end at |r| = 0.019.
#
# Environment: HYDROSIM (binary), SW_STOP (measured run), SW_PERIODS (switching periods of
# its window), SW_PILOT (pilot run, default 0.1 s), R_TOL (|r| that ends the iteration,
# default 5e-3; at most 5 pilots), P_START (skip the iteration: start there). Writes DIR/point.csv (the
# one-point `hydrosim sweep` table), DIR/settle (p_start in Pa, pilots run, the last |r|),
# DIR/log.
set -eu
mode=$1 class=$2 duty=$3 q=$4 dir=$5
bin=${HYDROSIM:?} stop=${SW_STOP:?} periods=${SW_PERIODS:?}
pilot=${SW_PILOT:-0.1} r_tol=${R_TOL:-5e-3}
mkdir -p "$dir"
exec 2>> "$dir/log"
calc() { awk "BEGIN { printf \"$1\", $2 }"; }
pT=8e5
# The first guess, analytic: the ideal converter (switching valve open for |duty| T_P - 0.5 ms,
# the 50 % overlap of the 1 ms ramps; no valve or pipe losses) in discontinuous flow
# delivers t_on^2 (p_S - p_A)(p_S - p_T) / (2 L T_P (p_A - p_T)) forward and
# t_on^2 (p_A - p_T)(p_S - p_T) / (2 L T_P (p_S - p_A)) back to the supply, L = rho l / A of
# the pipe; where that is not discontinuous, the ideal continuous converter's
# p_T + (t_on / T_P)(p_S - p_T) (forward) or p_S - (t_on / T_P)(p_S - p_T) (recuperation).
# The guess is where the load's throttle passes that flow (bisection).
guess() {
    awk -v mode="$mode" -v duty="$duty" -v Q="$q" 'BEGIN {
        pS = 100e5; pT = 8e5; T = 0.01; L = 870 * 1.15 / (atan2(0, -1) / 4 * 3e-3 ^ 2)
        d = duty < 0 ? -duty : duty; ton = d * T - 0.5e-3; if (ton < 1e-4) ton = 1e-4; D = ton / T
        if (mode == "forward") { lo = pT + 1; hi = pS - 1 } else { lo = pT + 1; hi = 63.4e5 - 1 }
        for (i = 0; i < 100; i++) {
            p = 0.5 * (lo + hi)
            if (mode == "forward") {
                qc = ton ^ 2 * (pS - p) * (pS - pT) / (2 * L * T * (p - pT)); qa = Q * sqrt((p - pT) / 50e5)
                if (p < pT + D * (pS - pT)) qc = 1e9
                if (qc > qa) lo = p; else hi = p
            } else {
                qc = ton ^ 2 * (p - pT) * (pS - pT) / (2 * L * T * (pS - p)); qa = Q * sqrt((63.4e5 - p) / 10e5)
                if (p > pS - D * (pS - pT)) qc = 1e9
                if (qc > qa) hi = p; else lo = p
            }
        }
        printf "%.6g", p }'
}
case $mode in
    forward) lo=$(calc '%g' "$pT + 0.5e5") hi=99.5e5 ;;
    recuperation) lo=$(calc '%g' "$pT + 0.5e5") hi=62.9e5 ;;
    *) echo "point.sh: MODE forward or recuperation, not $mode" >&2; exit 2 ;;
esac
p=$(guess)

# r of a pilot run from p_start $1: V_C / V_A over [pilot / 2, pilot].
pilot_r() {
    tw=$(calc '%g' "$pilot / 2")
    "$bin" simulate "$class" --set "duty=$duty" --set "Q_load=$q" --set "p_start=$1" \
        --set "t_window=$tw" --stop "$pilot" --interval 0.01 --vars V_C,V_A \
        --out "$dir/pilot.csv" >&2
    awk -F, -v tw="$tw" 'NR == 1 { for (i = 1; i <= NF; i++) { n = $i; gsub(/"/, "", n); c[n] = i }; next }
        $1 <= tw + 1e-9 { va0 = $c["V_A"] } { vc = $c["V_C"]; va = $c["V_A"] }
        END { printf "%.9g", vc / (va - va0) }' "$dir/pilot.csv"
}

# The secant iteration on p_start, safeguarded: steps of at most 10 bar, and once a sign
# change of r is bracketed, the Illinois variant of regula falsi inside the bracket. r > 0:
# node A still charging, the steady state lies above.
settle() {
    n=1
    r=$(pilot_r "$p")
    echo "pilot 1: p_start $p Pa, r $r" >&2
    # The first step: Newton's with the slope of the ideal discontinuous converter against
    # the throttle, d ln(q_converter)/dp - d ln(q_load)/dp.
    case $mode in
        forward) slope=$(calc '%g' "-(100e5 - $pT) / ((100e5 - $p) * ($p - $pT)) - 1 / (2 * ($p - $pT))") ;;
        recuperation) slope=$(calc '%g' "-(100e5 - $pT) / (($p - $pT) * (100e5 - $p)) - 1 / (2 * (63.4e5 - $p))") ;;
    esac
    best_p=$p best_r=$r
    pos="" neg="" rpos="" rneg="" side="" last_side=""
    while :; do
        if awk -v r="$r" 'BEGIN { exit !(r > 0) }'; then pos=$p rpos=$r side=pos; else neg=$p rneg=$r side=neg; fi
        # Illinois: an end kept twice in a row has its r halved.
        if [ -n "$pos" ] && [ -n "$neg" ] && [ "$side" = "$last_side" ]; then
            if [ "$side" = pos ]; then rneg=$(calc '%g' "$rneg / 2"); else rpos=$(calc '%g' "$rpos / 2"); fi
        fi
        last_side=$side
        awk -v r="$r" -v b="$best_r" 'BEGIN { exit !((r < 0 ? -r : r) < (b < 0 ? -b : b)) }' && best_p=$p best_r=$r
        awk -v r="$r" -v t="$r_tol" 'BEGIN { exit !(r > t || -r > t) }' || break
        [ "$n" -lt 5 ] || break
        if [ -n "$pos" ] && [ -n "$neg" ]; then
            next=$(calc '%.6g' "$pos - $rpos * ($neg - $pos) / ($rneg - $rpos)")
        else
            next=$(awk -v p="$p" -v r="$r" -v s="$slope" -v lo="$lo" -v hi="$hi" 'BEGIN {
                d = -r / s; if (d > 10e5) d = 10e5; if (d < -10e5) d = -10e5; p += d
                printf "%.6g", (p < lo ? lo : (p > hi ? hi : p)) }')
        fi
        p_old=$p r_old=$r p=$next
        n=$((n + 1))
        r=$(pilot_r "$p")
        echo "pilot $n: p_start $p Pa, r $r" >&2
        # The secant slope for the next step while no sign change is bracketed.
        slope=$(calc '%g' "($p == $p_old) ? $slope : ($r - $r_old) / ($p - $p_old)")
        awk -v s="$slope" 'BEGIN { exit !(s < 0) }' || slope=$(calc '%g' "-1 / (2 * 40e5)")
    done
    echo "$best_p $n $(calc '%.3g' "$best_r < 0 ? -$best_r : $best_r")" > "$dir/settle"
    p=$best_p
}

if [ -n "${P_START:-}" ]; then
    p=$P_START
    echo "$p 0 -" > "$dir/settle"
else
    settle
fi
rm -f "$dir/pilot.csv"
case $mode in
    forward) set -- --measure 'p_A=mean(p_A)' --measure 'q_A=mean(q_A)' \
        --measure 'eta=final(E_A)/final(E_S)' --measure 'eta_R=final(E_A)/final(E_R)' \
        --measure 'stored=final(E_C)/final(E_S)' --measure 'p_min=min(p_0)' ;;
    recuperation) set -- --measure 'p_A=mean(p_A)' --measure 'q_A=mean(q_A)' \
        --measure 'eta=final(E_S)/final(E_L)' --measure 'stored=final(E_C)/final(E_L)' \
        --measure 'p_min=min(p_0)' ;;
esac
"$bin" sweep "$class" --param "duty=$duty" --param "Q_load=$q" --set "p_start=$p" \
    --stop "$stop" --set "t_window=$(calc '%g' "$stop - $periods * 0.01")" \
    --periodic 0.01 --periods "$periods" --jobs 1 "$@" --out "$dir/point.csv"
