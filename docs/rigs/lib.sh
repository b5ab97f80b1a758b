# Functions of docs/rigs/regenerate.sh (sourced by it; uses its variables bin, out, quick,
# jobs, work, here). Every number docs/rigs.md shows is stored by `put KEY VALUE` as the file
# $work/v/KEY and filled into the template by `fill` ({{KEY}}; a key never put is an error).

stage() { echo "regenerate: $*" >&2; }
fail() {
    echo "regenerate: $1 failed; the end of its log:" >&2
    tail -n 40 "$2" >&2
    exit 1
}
# The wall time from the start of the first run to the end of the last one: each run's end
# is its timing file's modification time, its start that less its wall time.
total_wall() {
    for f in "$work"/runs/*.time; do
        [ "$f" = "$work/runs/load.time" ] && continue
        echo "$(date -r "$f" +%s) $(cat "$f")"
    done | awk '{ s = $1 - $2; if (NR == 1 || s < lo) lo = s; if (NR == 1 || $1 > hi) hi = $1 }
        END { printf "%.0f", hi - lo }'
}
put() { printf '%s\n' "$2" > "$work/v/$1"; }
get() { cat "$work/v/$1"; }
# Arithmetic and formatting: calc FORMAT EXPR (awk syntax).
calc() { awk "BEGIN { printf \"$1\", $2 }"; }

# The experiments: id, class, vars. The id names the result table and the figures.
experiments() {
    all_experiments | awk -v only="${EXPERIMENTS:-}" 'only == "" || index(" " only " ", " " $1 " ")'
}

all_experiments() {
    cat <<'EOF'
hbc_ramp HBC030.Experiments.RampTracking x_ref,x,v,p_A,p_0,p_min_nodes,energy.W
hbc_sine HBC030.Experiments.SineTracking x_ref,x,v,p_A,p_0,p_min_nodes,energy.W
hbc_hold HBC030.Experiments.Holding x_ref,x,v,p_A,p_0,p_min_nodes,energy.W
hbc_comp HBC030.Experiments.ComplementaryHolding x_ref,x,v,p_A,p_0,p_min_nodes,energy.W
hpd_ramp HPD.Experiments.RampTracking x_ref,x,v,p_A,p_min_nodes,energy.W
hpd_sine HPD.Experiments.SineTracking x_ref,x,v,p_A,p_min_nodes,energy.W
hpd_hold HPD.Experiments.Holding x_ref,x,v,p_A,p_min_nodes,energy.W
hpd_gain HPD.Experiments.GainStep x_ref,x,v,p_A,p_min_nodes,energy.W
EOF
}

# The stop option: none (the experiment's own) in full mode, a short cut in quick mode.
stop_option() { if [ "$quick" = 1 ]; then echo "--stop ${1:-0.03}"; fi; }

# The annotated tolerance of a class, from its model file.
tolerance_of() {
    file="models/$(echo "$1" | tr . /).mo"
    sed -n 's/.*Tolerance = \([0-9.e+-]*\).*/\1/p' "$file" | head -n 1
}

# Whether the run ID is to be made: always, but with REUSE=1 (and KEEP) only when KEEP has
# no timing of it from an earlier run (then its tables are reused).
fresh() {
    [ "${PARTIAL:-0}" = 1 ] && return 1
    if [ "${REUSE:-0}" = 1 ] && [ -s "$work/runs/$1.time" ]; then
        echo "regenerate: reusing $1" >&2
        return 1
    fi
}

# Whether the run ID finished (its timing written); without PARTIAL=1 every run must have.
has() {
    [ -s "$work/runs/$1.time" ] && return 0
    [ "${PARTIAL:-0}" = 1 ] || { echo "regenerate: the run $1 is missing" >&2; exit 1; }
    return 1
}

# The annotated stop time of a class, from its model file.
stop_of() {
    sed -n 's/.*StopTime = \([0-9.e+-]*\).*/\1/p' "models/$(echo "$1" | tr . /).mo" | head -n 1
}

# timed ID ARGS...: `hydrosim ARGS` with wall and CPU time in $work/runs/ID.time.
timed() {
    timed_file="$work/runs/$1.time"
    shift
    /usr/bin/time -f '%e %U %S' -o "$timed_file" "$bin" "$@"
}

experiments_stream() {
    experiments | while read -r id class vars; do
        fresh "$id" || continue
        # shellcheck disable=SC2046
        timed "$id" simulate "$class" $(stop_option) --stats --vars "$vars" \
            --out "$work/runs/$id.csv" 2> "$work/runs/$id.stats"
        echo "$id: $(cat "$work/runs/$id.time")"
    done
}

# Every experiment with ESDIRK34 at a tenth of its tolerance; a failure is kept in its
# stats file (the run's exit status is not an error of this command).
second_method_stream() {
    experiments | while read -r id class vars; do
        tol=$(calc '%g' "$(tolerance_of "$class") / 10")
        fresh "$id-2" || continue
        cut=$(stop_option)
        case $id in hbc_*)
            # The cut only where it shortens the run.
            if [ -n "${SECOND_CUT:-}" ] && [ "$quick" != 1 ] && awk -v c="$SECOND_CUT" -v s="$(stop_of "$class")" 'BEGIN { exit !(c < s) }'; then
                cut="--stop $SECOND_CUT"
            fi ;;
        esac
        # shellcheck disable=SC2086
        timed "$id-2" simulate "$class" $cut --method esdirk34 --tolerance "$tol" \
            --vars "$vars" --out "$work/runs/$id-2.csv" 2> "$work/runs/$id-2.stats" || true
        echo "$id-2: $(second_status "$id")"
    done
}

# ok, or the first error line of the second-method run of ID.
second_status() {
    grep -m 1 '^error' "$work/runs/$1-2.stats" || echo ok
}

# The gas spring and load at the holding pressure: friction and controller off, p_A 0.5 bar
# above the holding pressure; the frequency of x from its crossings.
natural_frequency() {
    stop=0.5
    [ "$quick" = 1 ] && stop=0.25
    p0=$(calc '%.6f' "$(band_values | awk '{ print $1 }') + 0.5e5")
    if fresh freq; then
        timed freq simulate HBC030.Experiments.Holding --stop "$stop" --set drive.r_H=0 \
            --set drive.d_c=0 --set drive.d_v=0 --set K_P=0 --set "drive.p_A_start=$p0" \
            --vars x,v,p_A,energy.W --out "$work/runs/freq.csv" 2> "$work/runs/freq.stats"
    fi
    has freq || return 0
    f=$(awk -F, -v what=frequency -v t0=0.05 -f "$here/stats.awk" "$work/runs/freq.csv" | sed -n 's/^frequency=//p')
    put f_measured "$(calc '%.3f' "$f")"
    put f_dev "$(calc '%+.1f' "($f / 15.9 - 1) * 100")"
    put f_stop "$stop"
}

# p_hold, band low, band high (Pa) and the gas-spring frequencies (rigs.md formula, and with
# the oil volumes of hose, chamber, pipe and node 0), from the rig's parameters.
band_values() {
    awk 'BEGIN {
        pi = atan2(0, -1); pS = 100e5; m = 20; g = 9.81; rH = 400; E = 1.4e9
        a1 = pi / 4 * 0.032 ^ 2; a2 = pi / 4 * (0.032 ^ 2 - 0.020 ^ 2)
        p = (pS * a2 + m * g) / a1
        vA = 0.04e-3; vG = vA * (40e5 / p) ^ (1 / 1.4)
        c = vG / (1.4 * p) + (vA - vG) / E
        oil = 10e-6 + 1e-9 + a1 * 0.1 + pi / 4 * 3e-3 ^ 2 * 1.15 + 0.5e-6
        f1 = sqrt(a1 * a1 / (m * c)) / (2 * pi); f2 = sqrt(a1 * a1 / (m * (c + oil / E))) / (2 * pi)
        printf "%.6f %.6f %.6f %.6f %.6f\n", p, p - rH / a1, p + rH / a1, f1, f2 }'
}

# The window of the per-period numbers: the sine's second period (the second half of a cut
# run), the whole run otherwise.
window_of() {
    stop=$(awk -F, 'END { print $1 }' "$work/runs/$1.csv")
    case $1 in
        *_sine) if [ "$quick" = 1 ]; then calc '%.6f %.6f' "$stop / 2, $stop"; else calc '%.6f %.6f' "1 / 0.33, 2 / 0.33"; fi ;;
        *) echo "0 $stop" ;;
    esac
}

# The numbers of one experiment, as keys ID_NAME.
experiment_numbers() {
    id=$1
    set -- $(window_of "$id")
    awk -F, -v what=experiment -v t0="$1" -v t1="$2" -f "$here/stats.awk" "$work/runs/$id.csv" |
        while IFS='=' read -r k v; do put "${id}_$k" "$v"; done
    read -r wall user sys < "$work/runs/$id.time"
    stop=$(get "${id}_stop")
    put "${id}_wall" "$(calc '%.1f' "$wall")"
    put "${id}_cpu" "$(calc '%.1f' "$user + $sys")"
    put "${id}_rtf" "$(calc '%.2f' "$wall / $stop")"
    put "${id}_cpu_rtf" "$(calc '%.2f' "($user + $sys) / $stop")"
    put "${id}_power" "$(calc '%.2f' "$(get "${id}_energy_raw") / $stop")"
}

experiment_tables() {
    set -- $(band_values)
    put p_hold "$(calc '%.2f' "$1 / 1e5")"
    put band_lo "$(calc '%.2f' "$2 / 1e5")"
    put band_hi "$(calc '%.2f' "$3 / 1e5")"
    put f_rigs "$(calc '%.3f' "$4")"
    put f_oil "$(calc '%.3f' "$5")"
    rows=""
    for id in $(all_experiments | awk '{ print $1 }'); do
        class=$(all_experiments | awk -v id="$id" '$1 == id { print $2 }')
        if ! has "$id"; then
            rows="$rows| \`$class\` | not run (PARTIAL) | | | | | | | | |
"
            continue
        fi
        experiment_numbers "$id"
        g() { get "${id}_$1"; }
        node=""
        [ "$(g pmin_node)" = 0 ] && node=" (node 0)"
        rows="$rows| \`$class\` | $(g stop) | $(calc '%.1f' "$(g energy)") | $(g power) | $(g reversals) | $(calc '%.2f' "$(g rms_mm)") | $(calc '%.0f' "$(g vmax_mm)") | $(calc '%.2f' "$(g pmin_bar)") at $(calc '%.3f' "$(g tmin)") s$node | $(g wall) ($(g cpu)) | $(g rtf) ($(g cpu_rtf)) |
"
        # Stuck rows inside the stiction band?
        inside=yes
        if [ "$(g stuck)" -gt 0 ]; then
            awk -v a="$(g stuck_lo_bar)" -v b="$(g stuck_hi_bar)" -v lo="$(get band_lo)" -v hi="$(get band_hi)" \
                'BEGIN { exit !(a > lo - 0.01 && b < hi + 0.01) }' || inside=NO
            put "${id}_stuck_text" "$(g stuck) stuck rows, p_A $(calc '%.2f' "$(g stuck_lo_bar)") .. $(calc '%.2f' "$(g stuck_hi_bar)") bar, inside the band: $inside"
        else
            put "${id}_stuck_text" "never stuck"
        fi
        put "${id}_mean_pA_dev" "$(calc '%+.2f' "($(g mean_pA_bar) / $(get p_hold) - 1) * 100")"
    done
    put experiments_table "| experiment | stop (s) | supply energy (J) | mean power (W) | reversals | RMS x - x_ref (mm) | peak abs(v) (mm/s) | p_min (bar) | wall (s) (CPU) | wall / simulated s (CPU) |
|---|---|---|---|---|---|---|---|---|---|
${rows%?}"
    energy_table
}

energy_table() {
    row() {
        if ! has "hbc_$2" || ! has "hpd_$2"; then
            echo "| $1 | not run (PARTIAL) | | | | |"
            return
        fi
        a=$(get "hbc_$2_energy_raw") b=$(get "hpd_$2_energy_raw")
        echo "| $1 | $(calc '%.1f' "$a") | $(get "hbc_$2_power") | $(calc '%.1f' "$b") | $(get "hpd_$2_power") | $(calc '%.2f' "$b == 0 ? 0 : $a / $b") |"
    }
    put energy_table "| trajectory | HBC (J) | HBC (W) | HPD (J) | HPD (W) | HBC / HPD |
|---|---|---|---|---|---|
$(row "ramp (0.05 -> 0.15 -> 0.05 m at 70 mm/s)" ramp)
$(row "sine (0.33 Hz, +-50 mm)" sine)
$(row "holding still" hold)"
    # The HPD at rest: the supply power over the last second against p_S G (p_A - p_T).
    has hpd_hold && has hbc_hold && has hbc_comp || return 0
    put hpd_rest_formula "$(calc '%.2f' "100e5 * 0.2 / 60000 / 100e5 * ($(get hpd_hold_pA_end_bar) - 8) * 1e5")"
    put hpd_rest_power "$(calc '%.2f' "$(get hpd_hold_power_last)")"
    put hbc_rest_power "$(calc '%.3g' "$(get hbc_hold_power_last)")"
    put hbc_comp_rest_power "$(calc '%.1f' "$(get hbc_comp_power_last)")"
}

comparison_table() {
    rows=""
    for id in $(all_experiments | awk '{ print $1 }'); do
        class=$(all_experiments | awk -v id="$id" '$1 == id { print $2 }')
        tol=$(tolerance_of "$class")
        if ! has "$id" || ! has "$id-2"; then
            rows="$rows| \`$class\` | $tol | not run (PARTIAL) | | | | | |
"
            continue
        fi
        status=$(second_status "$id")
        read -r wall user sys < "$work/runs/$id-2.time"
        if [ "$status" = ok ]; then
            awk -F, -v what=compare -f "$here/stats.awk" "$work/runs/$id.csv" "$work/runs/$id-2.csv" > "$work/cmp"
            c() { sed -n "s/^$1=//p" "$work/cmp"; }
            rows="$rows| \`$class\` | $tol | $(c span) | $(c dx_max_m) | $(c dp_max_bar) | $(c energy_rel) | $(c mean_pA_rel) | $(calc '%.1f' "$wall") ($(calc '%.1f' "$user + $sys")) |
"
        else
            rows="$rows| \`$class\` | $tol | | ESDIRK34 failed: $(echo "$status" | sed 's/|/\\|/g') | | | | $(calc '%.1f' "$wall") ($(calc '%.1f' "$user + $sys")) |
"
        fi
    done
    put comparison_table "| experiment | BDF tolerance | compared over (s) | max abs x difference (m) | max abs p_A difference (bar) | energy (relative) | mean p_A over the 2nd half (relative) | ESDIRK34 wall (s) (CPU) |
|---|---|---|---|---|---|---|---|
${rows%?}"
}

# name: the figure name of an experiment id (hbc_sine -> hbc030-sinetracking).
figure_name() {
    case $1 in hbc_*) d=hbc030 ;; *) d=hpd ;; esac
    case $1 in *_sine) e=sinetracking ;; *_ramp) e=ramptracking ;; *) e=holding ;; esac
    echo "$d-$e"
}

figures() {
    mkdir -p "$work/fig"
    for id in hbc_sine hbc_ramp hpd_sine hpd_ramp hbc_hold hpd_hold; do
        has "$id" || continue
        # The figure's title is its table's file name: the class.
        class=$(all_experiments | awk -v id="$id" '$1 == id { print $2 }')
        cp "$work/runs/$id.csv" "$work/fig/$class.csv"
        cp "$work/runs/$id.units.csv" "$work/fig/$class.units.csv"
    done
    for id in hbc_sine hbc_ramp hpd_sine hpd_ramp; do
        has "$id" || continue
        class=$(all_experiments | awk -v id="$id" '$1 == id { print $2 }')
        csv="$work/fig/$class.csv" name=$(figure_name "$id")
        "$bin" plot "$csv" --vars x_ref,x --size 900x450 -o "$out/rigs/$name-position.png"
        "$bin" plot "$csv" --vars v --size 900x450 -o "$out/rigs/$name-velocity.png"
        "$bin" plot "$csv" --vars p_A --size 900x450 -o "$out/rigs/$name-pA.png"
    done
    for id in hbc_hold hpd_hold; do
        has "$id" || continue
        class=$(all_experiments | awk -v id="$id" '$1 == id { print $2 }')
        "$bin" plot "$work/fig/$class.csv" --vars x,p_A,energy.W --size 900x700 \
            -o "$out/rigs/$(figure_name "$id").png"
    done
    # Forward: one figure per duty ratio, the HBC with static and with plate check valves
    # and resistance control over the load flow.
    for duty in $(echo "$fwd_duty" | tr , ' '); do
        has sweep-forward || has sweep-plate || break
        csv="$work/fig/efficiency forward, duty $duty.csv"
        awk -F, -v d="$duty" 'NR == 1 || $2 == d' "$work/efficiency-forward.csv" > "$csv"
        cp "$work/efficiency-forward.units.csv" "${csv%.csv}.units.csv"
        vars=eta_HBC,eta_HBC_plate,eta_resistance_control
        has sweep-plate || vars=eta_HBC,eta_resistance_control
        has sweep-forward || vars=eta_HBC_plate
        "$bin" plot "$csv" --x q_A --vars "$vars" \
            --size 900x450 -o "$out/rigs/efficiency-forward-duty$duty.png"
    done
    forward_figures
    has sweep-recuperation || return 0
    csv="$work/fig/efficiency recuperation.csv"
    cp "$work/efficiency-recuperation.csv" "$csv"
    cp "$work/efficiency-recuperation.units.csv" "${csv%.csv}.units.csv"
    "$bin" plot "$csv" --x q_A --by Q_load --vars eta_recuperation --size 900x450 \
        -o "$out/rigs/efficiency-recuperation.png"
}

# The markdown of the forward figures, one per duty ratio.
forward_figures() {
    put forward_figures "$(for duty in $(echo "$fwd_duty" | tr , ' '); do
        printf '![forward efficiency at duty %s](rigs/efficiency-forward-duty%s.png)\n' "$duty" "$duty"
    done)"
}

# The template with every {{KEY}} replaced by the value put; a key never put is an error.
fill() {
    awk -v dir="$work/v" -v partial="${PARTIAL:-0}" '{
        line = $0; done = ""
        while (match(line, /[{][{][A-Za-z0-9_]+[}][}]/)) {
            key = substr(line, RSTART + 2, RLENGTH - 4); file = dir "/" key; val = ""; n = 0
            while ((getline l < file) > 0) val = val (n++ ? "\n" : "") l
            close(file)
            if (n == 0 && partial) val = "n/a (not run)"
            else if (n == 0) { print "regenerate: no value for {{" key "}}" > "/dev/stderr"; bad = 1 }
            done = done substr(line, 1, RSTART - 1) val
            line = substr(line, RSTART + RLENGTH)
        }
        print done line
    } END { exit bad }' "$1"
}
