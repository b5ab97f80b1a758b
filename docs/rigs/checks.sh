# Functions of docs/rigs/regenerate.sh (sourced after lib.sh, with its variables and `put`,
# `get`, `calc`, `timed`, `fresh`, `has`): the P-gain grids of the oscillation test of
# shared/rigs.md, and the convergence ladder of the HPD experiments.

# The gain grids: drive id, class, gains (1/m). The HBC points are 3 s runs of about 90 s
# of CPU each, so its grid is the default and the next gain.
gain_grids() {
    cat <<'EOF'
hpd HPD.Experiments.GainStep 50,60,70,80,90,100
hbc HBC030.Experiments.GainStep 100,125
EOF
}

# The default K_P of a drive's experiments, from its model file.
default_gain() {
    sed -n 's/.*parameter Real K_P(unit = "1\/m") = \([0-9.]*\) .*/\1/p' "models/$1/Experiments/PartialDrive.mo"
}

# Every gain of every grid, the GainStep run at it (its own 3 s, cut short in quick mode).
gain_stream() {
    gain_grids | while read -r drive class gains; do
        for k in $(echo "$gains" | tr , ' '); do
            fresh "gain-$drive-$k" || continue
            # shellcheck disable=SC2046
            timed "gain-$drive-$k" simulate "$class" $(stop_option 0.05) --set "K_P=$k" \
                --vars x,v,p_A,energy.W --out "$work/runs/gain-$drive-$k.csv" 2> "$work/runs/gain-$drive-$k.stats"
            echo "gain-$drive-$k: $(cat "$work/runs/gain-$drive-$k.time")"
        done
    done
}

# The table of the gain grids: the gain found is the last one of the grid before the first
# that oscillates (raised until the loop starts to oscillate), against the model default.
gain_table() {
    rows=""
    gain_grids | {
        while read -r drive class gains; do
            calm="" first="" found="" all=""
            for k in $(echo "$gains" | tr , ' '); do
                has "gain-$drive-$k" || { all="$all, $k: not run"; continue; }
                awk -F, -v what=gain -f "$here/stats.awk" "$work/runs/gain-$drive-$k.csv" > "$work/gain"
                sd=$(sed -n 's/^sd_mm=//p' "$work/gain") rev=$(sed -n 's/^reversals=//p' "$work/gain")
                all="$all, $k: $sd mm/s, $rev"
                if [ "$(sed -n 's/^oscillates=//p' "$work/gain")" = 1 ]; then
                    [ -z "$first" ] && first="$k (std(v) $sd mm/s, $rev sign changes)"
                elif [ -z "$first" ]; then
                    calm="$calm, $k" found=$k
                fi
            done
            d=$(default_gain "$(echo "$class" | cut -d . -f 1)")
            verdict=no
            [ -n "$found" ] && [ -n "$first" ] && awk -v a="$found" -v b="$d" 'BEGIN { exit !(a == b) }' && verdict=yes
            calm=${calm#, }
            rows="$rows| \`$class\` | $(echo "$gains" | sed 's/,/ /g') | ${calm:-none} | ${first:-none on the grid} | ${found:-none} | $d | $verdict | ${all#, } |
"
            put "gain_found_$drive" "${found:-none}"
            put "gain_first_$drive" "${first:-none on the grid}"
            put "gain_default_$drive" "$d"
            put "gain_agrees_$drive" "$verdict"
        done
        put gain_table "| experiment | K_P run (1/m) | not oscillating | first oscillating | gain found (1/m) | model default (1/m) | default = found | K_P: std(v) over the last 1 s, sign changes of v |
|---|---|---|---|---|---|---|---|
${rows%?}"
    }
}

# The convergence ladder of the HPD experiments (cheap runs): BDF at 1e-5 (the experiment
# runs), 1e-6, 1e-7 and 1e-8, and ESDIRK34 at 1e-6 (the second-method runs) and 1e-7; each
# against BDF at 1e-8.
ladder_runs() {
    cat <<'EOF'
bdf 1e-6
bdf 1e-7
bdf 1e-8
esdirk34 1e-7
EOF
}

ladder_stream() {
    experiments | awk '$1 ~ /^hpd_/' | while read -r id class vars; do
        ladder_runs | while read -r method tol; do
            run="$id-$method-$tol"
            fresh "$run" || continue
            # shellcheck disable=SC2046
            timed "$run" simulate "$class" $(stop_option) --method "$method" --tolerance "$tol" \
                --vars "$vars" --out "$work/runs/$run.csv" 2> "$work/runs/$run.stats" || true
            echo "$run: $(cat "$work/runs/$run.time")"
        done
    done
}

# One row per HPD experiment: energy and mean p_A over the second half of each run,
# relative to BDF at 1e-8, for BDF 1e-5 / 1e-6 / 1e-7 and ESDIRK34 1e-6 / 1e-7.
ladder_table() {
    rows=""
    for id in hpd_ramp hpd_sine hpd_hold hpd_gain; do
        class=$(all_experiments | awk -v id="$id" '$1 == id { print $2 }')
        ref="$work/runs/$id-bdf-1e-8.csv"
        has "$id-bdf-1e-8" && has "$id" && has "$id-2" || { rows="$rows| \`$class\` | not run (PARTIAL) | | | | | | |
"; continue; }
        cells="" worst_e=0 worst_p=0
        for run in "$id" "$id-bdf-1e-6" "$id-bdf-1e-7" "$id-2" "$id-esdirk34-1e-7"; do
            if [ "$run" != "$id" ] && { ! has "$run" || grep -q '^error' "$work/runs/$run.stats"; }; then
                cells="$cells | failed"
                continue
            fi
            awk -F, -v what=compare -f "$here/stats.awk" "$ref" "$work/runs/$run.csv" > "$work/cmp"
            de=$(sed -n 's/^energy_rel=//p' "$work/cmp") dp=$(sed -n 's/^mean_pA_rel=//p' "$work/cmp")
            cells="$cells | $de / $dp"
            case $run in "$id" | "$id-2") ;; *)
                worst_e=$(calc '%.2g' "($de > $worst_e) ? $de : $worst_e")
                worst_p=$(calc '%.2g' "($dp > $worst_p) ? $dp : $worst_p") ;;
            esac
        done
        cells="$cells | $worst_e / $worst_p"
        e=$(awk -F, 'NR == 1 { for (i = 1; i <= NF; i++) { n = $i; gsub(/"/, "", n); c[n] = i }; next } { w = $c["energy.W"] } END { printf "%.2f", w }' "$ref")
        rows="$rows| \`$class\` | $e$cells |
"
    done
    put ladder_table "| experiment | energy at BDF 1e-8 (J) | BDF 1e-5 | BDF 1e-6 | BDF 1e-7 | ESDIRK34 1e-6 | ESDIRK34 1e-7 | converged to |
|---|---|---|---|---|---|---|---|
${rows%?}"
}
