# Functions of docs/rigs/regenerate.sh (sourced after lib.sh, with its variables and `put`,
# `get`, `calc`, `timed`, `fresh`, `has`, `fail`): the steady-state characteristics, each
# point started at its periodic steady state by docs/rigs/point.sh and measured by a
# one-point `hydrosim sweep`, the points of a characteristic run $jobs at a time.

# The steady-state grids (l/min for the throttle's nominal flow), run time and window.
sweep_grid() {
    if [ "$quick" = 1 ]; then
        fwd_duty=0.25,0.75 fwd_q=2,5 plate_q=2,5 rec_duty=-0.25,-0.75 rec_q=5
        settle_duty=0.25 sw_stop=0.04 sw_periods=2 sw_pilot=0.02 r_tol=1
    else
        # The plate points are the slowest (the plates' 1 kHz dynamics), and the low-flow
        # cross-over is read from them: their flows reach below the static ones.
        fwd_duty=0.25,0.5,0.75 fwd_q=${FORWARD_Q:-1,2,5} plate_q=${PLATE_Q:-0.5,1,2} rec_duty=-0.25,-0.5,-0.75
        rec_q=2.5,10 settle_duty=0.25,0.5 sw_stop=${SWEEP_STOP:-0.4} sw_periods=20
        sw_pilot=${SW_PILOT:-0.1} r_tol=5e-3
    fi
}

lmin() { echo "$1" | awk -F, '{ for (i = 1; i <= NF; i++) printf "%s%.10g", (i > 1 ? "," : ""), $i / 60000 }'; }

# The settling tolerance every measured point is judged by: |E_C| (the energy stored at
# node A over the window) below this fraction of the window's supply (load) energy.
stored_tol=0.003

# settled_sweep ID MODE CLASS DUTIES FLOWS: the points duty x Q_load, each settled and
# measured by point.sh (P_START and the stop of $sw_stop may be set for all by the caller's
# environment), into $work/ID.csv: the sweep's columns with p_start (Pa), pilots and the
# pilots' last |r| before `status`; a point whose run failed is a failed row.
settled_sweep() {
    id=$1 mode=$2 class=$3 duties=$4 flows=$5
    if fresh "sweep-$id"; then
        rm -rf "$work/pts/$id"
        mkdir -p "$work/pts/$id"
        i=0
        for d in $(echo "$duties" | tr , ' '); do
            for q in $(lmin "$flows" | tr , ' '); do
                echo "$mode $class $d $q $work/pts/$id/$(printf %03d $i)"
                i=$((i + 1))
            done
        done > "$work/pts/$id.list"
        HYDROSIM=$bin SW_STOP=$sw_stop SW_PERIODS=$sw_periods SW_PILOT=$sw_pilot R_TOL=$r_tol \
            /usr/bin/time -f '%e %U %S' -o "$work/runs/sweep-$id.tmp" \
            xargs -P "$jobs" -L 1 sh "$here/point.sh" < "$work/pts/$id.list" || true
        merge_points "$id" > "$work/$id.csv" || fail "sweep $id" "$(ls "$work"/pts/"$id"/*/log | head -n 1)"
        mv "$work/runs/sweep-$id.tmp" "$work/runs/sweep-$id.time"
    fi
    has "sweep-$id" || return 0
    n=$(awk 'END { print NR - 1 }' "$work/$id.csv")
    put "${id}_points" "$n"
    put "${id}_failed" "$(sweep_awk "$work/$id.csv" '$c["status"] != "ok" { k++ } END { print k + 0 }')"
    put "${id}_wall" "$(awk '{ printf "%.0f", $1 }' "$work/runs/sweep-$id.time")"
    put "${id}_cpu" "$(awk '{ printf "%.0f", $2 + $3 }' "$work/runs/sweep-$id.time")"
    put "${id}_cpu_point" "$(calc '%.1f' "$(get "${id}_cpu") / $n")"
    put "${id}_pps" "$(calc '%.4f' "$n / $(awk '{ print $1 }' "$work/runs/sweep-$id.time")")"
    put "${id}_pilots" "$(sweep_awk "$work/$id.csv" '{ k += $c["pilots"] } END { print k + 0 }')"
    # The settling check over every point: the largest |E_C| / E.
    put "${id}_stored_max" "$(sweep_awk "$work/$id.csv" '$c["status"] == "ok" { s = $c["stored"]; if (s < 0) s = -s; if (s > m) m = s }
        END { printf "%.2g", m }')"
    put "${id}_settled" "$(sweep_awk "$work/$id.csv" '$c["status"] == "ok" { n++; s = $c["stored"]; if (s < 0) s = -s; if (s < '"$stored_tol"') k++ }
        END { printf "%d of %d", k, n }')"
}

# The one-point tables of sweep ID in one table, rows renumbered in grid order.
merge_points() {
    first=$(ls "$work"/pts/"$1"/*/point.csv 2> /dev/null | head -n 1)
    [ -n "$first" ] || return 1
    header=$(head -n 1 "$first")
    i=0
    while read -r mode class d q dir; do
        if [ -s "$dir/point.csv" ] && [ -s "$dir/settle" ]; then
            tail -n +2 "$dir/point.csv" | awk -F, -v OFS=, -v h="$header" -v i="$i" -v s="$(cat "$dir/settle")" '
                BEGIN { n = split(h, hc, ","); for (k = 1; k <= n; k++) if (hc[k] == "status") st = k; split(s, sv, " ") }
                { line = i; for (k = 2; k < st; k++) line = line "," $k
                  line = line "," sv[1] "," sv[2] "," sv[3]
                  for (k = st; k <= NF; k++) line = line "," $k
                  print line }'
        else
            # A point whose pilots or run failed: the measures empty, the log's last line.
            awk -v h="$header" -v i="$i" -v d="$d" -v q="$q" -v e="$(tail -n 1 "$dir/log" 2> /dev/null | tr -d ',')" '
                BEGIN { n = split(h, hc, ","); line = i "," d "," q
                        for (k = 4; k <= n; k++) { if (hc[k] == "status") { line = line ",,,,"; break } line = line "," }
                        print line "failed," e }'
        fi
        i=$((i + 1))
    done < "$work/pts/$1.list" > "$work/pts/$1.rows"
    echo "$header" | awk -F, -v OFS=, '{ line = $1; for (k = 2; k <= NF; k++) { if ($k == "status") line = line ",p_start,pilots,r_pilot"; line = line "," $k } print line }'
    cat "$work/pts/$1.rows"
}

# The settling check: the lowest forward flow at the first duty ratios run again twice as
# long from the same p_start (no pilots).
settle_sweep() {
    has sweep-forward || return 0
    if fresh sweep-settle; then
        rm -rf "$work/pts/settle"
        mkdir -p "$work/pts/settle"
        low=$(lmin "${fwd_q%%,*}")
        awk -v low="$low" '$4 == low' "$work/pts/forward.list" | while read -r mode class d q dir; do
            case ",$settle_duty," in *",$d,"*) ;; *) continue ;; esac
            echo "$mode $class $d $q $work/pts/settle/$(basename "$dir") $(awk '{ print $1 }' "$dir/settle")"
        done > "$work/pts/settle.all"
        cut -d " " -f 1-5 "$work/pts/settle.all" > "$work/pts/settle.list"
        HYDROSIM=$bin SW_STOP=$sw_stop SW_PERIODS=$sw_periods \
            /usr/bin/time -f '%e %U %S' -o "$work/runs/sweep-settle.tmp" sh -c '
            while read -r mode class d q dir p; do
                P_START=$p sh "$1" "$mode" "$class" "$d" "$q" "$dir" || true
            done' sh "$here/point.sh" < "$work/pts/settle.all"
        merge_points settle > "$work/settle.csv" || fail "sweep settle" "$(ls "$work"/pts/settle/*/log | head -n 1)"
        mv "$work/runs/sweep-settle.tmp" "$work/runs/sweep-settle.time"
    fi
}

# The three sweeps (or the one PART of them: forward, plate, recuperation) and their tables.
sweeps() {
    sweep_grid
    case ${1:-all} in
        forward) settled_sweep forward forward HBC030.Experiments.SteadyStateForward "$fwd_duty" "$fwd_q"; return ;;
        plate) settled_sweep plate forward HBC030.Experiments.SteadyStateForwardPlate "$fwd_duty" "$plate_q"; return ;;
        recuperation) settled_sweep recuperation recuperation HBC030.Experiments.SteadyStateRecuperation "$rec_duty" "$rec_q"; return ;;
        settle) (sw_stop=$(calc '%g' "2 * $sw_stop"); export SW_STOP=$sw_stop; settle_sweep); return ;;
    esac
    # The plate sweep first: the slowest, and the one the low-flow cross-over is read from.
    settled_sweep plate forward HBC030.Experiments.SteadyStateForwardPlate "$fwd_duty" "$plate_q"
    settled_sweep forward forward HBC030.Experiments.SteadyStateForward "$fwd_duty" "$fwd_q"
    settled_sweep recuperation recuperation HBC030.Experiments.SteadyStateRecuperation "$rec_duty" "$rec_q"
    (sw_stop=$(calc '%g' "2 * $sw_stop"); export SW_STOP=$sw_stop; settle_sweep)
    put sw_stop "$sw_stop"
    put sw_pilot "$sw_pilot"
    put jobs "$jobs"
    put stored_tol "$stored_tol"
    put r_tol "$r_tol"
    put sw_stop2 "$(calc '%g' "2 * $sw_stop")"
    put forward_flows "$(echo "$fwd_q" | sed 's/,/, /g')"
    put plate_flows "$(echo "$plate_q" | sed 's/,/, /g')"
    put recuperation_flows "$(echo "$rec_q" | sed 's/,/, /g')"
    put duties "$(echo "$fwd_duty" | sed 's/,/, /g')"
    put sw_periods "$sw_periods"
    put sw_t0 "$(calc '%g' "$sw_stop - $sw_periods * 0.01")"
    steady_tables
}

# awk over a sweep table by column name: sweep_awk FILE PROGRAM (c["name"] is the column;
# the measures come before `status`, so the error text's commas do not shift them).
sweep_awk() {
    awk -F, -v pT=8e5 -v pS=100e5 "FNR == 1 { for (i = 1; i <= NF; i++) c[\$i] = i; next } $2" "$1"
}

steady_tables() {
    # The sweeps' tables in $work/t/; a sweep not run (PARTIAL) as a table with no rows.
    mkdir -p "$work/t"
    for id in forward plate recuperation settle; do
        if has "sweep-$id"; then
            cp "$work/$id.csv" "$work/t/$id.csv"
        else
            echo "point,duty,Q_load,p_A,q_A,eta,eta_R,stored,p_min,p_start,pilots,r_pilot,status,error" > "$work/t/$id.csv"
        fi
    done
    for id in forward plate; do
        put "${id}_table" "$(sweep_awk "$work/t/$id.csv" '
            BEGIN { print "| duty | Q_load (l/min) | p_A (bar) | q_A (l/min) | eta HBC | eta resistance control | improvement (points) | p_min (bar) | p_start (bar), pilots | settling: E_C / E_S |"
                    print "|---|---|---|---|---|---|---|---|---|---|" }
            $c["status"] != "ok" { printf "| %s | %.1f | failed: %s |||||||\n", $c["duty"], $c["Q_load"] * 60000, $c["error"]; next }
            { d = ($c["eta"] - $c["eta_R"]) * 100
              u = ($c["stored"] < 0 ? -$c["stored"] : $c["stored"]) >= '"$stored_tol"'
              printf "| %s | %.1f | %.2f | %.3f | %.3f | %.3f | %s%+.1f%s | %.2f | %.2f, %d | %s%+.1e%s |\n", $c["duty"], $c["Q_load"] * 60000,
                  $c["p_A"] / 1e5, $c["q_A"] * 60000, $c["eta"], $c["eta_R"], (d < 0 ? "**" : ""), d, (d < 0 ? "**" : ""), $c["p_min"] / 1e5,
                  $c["p_start"] / 1e5, $c["pilots"], (u ? "**" : ""), $c["stored"], (u ? " not settled**" : "") }')"
        put "${id}_above" "$(sweep_awk "$work/t/$id.csv" '
            $c["status"] == "ok" { n++; if ($c["eta"] > $c["eta_R"]) k++ } END { printf "%d of %d", k, n }')"
        put "${id}_best" "$(sweep_awk "$work/t/$id.csv" '
            $c["status"] == "ok" && (!seen || $c["eta"] - $c["eta_R"] > best) { seen = 1; best = $c["eta"] - $c["eta_R"]
                line = sprintf("%+.1f points (duty %s, %.2f l/min at %.1f bar: %.3f against %.3f)", best * 100, $c["duty"], $c["q_A"] * 60000, $c["p_A"] / 1e5, $c["eta"], $c["eta_R"]) }
            END { print (seen ? line : "n/a") }')"
        put "${id}_below" "$(sweep_awk "$work/t/$id.csv" '
            $c["status"] == "ok" && $c["eta"] < $c["eta_R"] { printf "%sduty %s at %.2f l/min (%.3f against %.3f)", (n++ ? "; " : ""), $c["duty"], $c["q_A"] * 60000, $c["eta"], $c["eta_R"] }
            END { if (!n) printf "none" }')"
        put "${id}_pmin" "$(sweep_awk "$work/t/$id.csv" '
            $c["status"] == "ok" && (!seen || $c["p_min"] < m) { seen = 1; m = $c["p_min"] } END { if (seen) printf "%.2f", m / 1e5; else printf "n/a" }')"
    done
    # The low-flow cross-over per duty ratio: eta - eta_R over q_A, the crossing flow by
    # linear interpolation between the two grid points that bracket a sign change.
    for id in forward plate; do
        put "${id}_crossover" "$(sweep_awk "$work/t/$id.csv" '
            $c["status"] == "ok" { d = $c["duty"]; if (!(d in m)) order[++nd] = d; k = ++m[d]
                q[d, k] = $c["q_A"] * 60000; g[d, k] = $c["eta"] - $c["eta_R"]; e[d, k] = $c["eta"]; r[d, k] = $c["eta_R"]
                u[d, k] = (($c["stored"] < 0 ? -$c["stored"] : $c["stored"]) >= '"$stored_tol"' ? ", not settled" : "") }
            END { for (i = 1; i <= nd; i++) { d = order[i]; text = ""
                    for (k = 2; k <= m[d]; k++) if ((g[d, k - 1] < 0) != (g[d, k] < 0)) {
                        x = q[d, k - 1] + (q[d, k] - q[d, k - 1]) * g[d, k - 1] / (g[d, k - 1] - g[d, k])
                        text = text sprintf("%scrosses at about %.2f l/min (%.3f against %.3f at %.2f l/min%s, %.3f against %.3f at %.2f l/min%s)",
                            (text == "" ? "" : "; "), x, e[d, k - 1], r[d, k - 1], q[d, k - 1], u[d, k - 1], e[d, k], r[d, k], q[d, k], u[d, k]) }
                    if (text == "") text = sprintf("%s resistance control at every flow of the grid (lowest: %.3f against %.3f at %.2f l/min%s)",
                        (g[d, 1] < 0 ? "below" : "above"), e[d, 1], r[d, 1], q[d, 1], u[d, 1])
                    printf "%sduty %s: %s", (i > 1 ? "; " : ""), d, text } }')"
    done
    # Static against plate at the lowest and highest throttle flow of each duty.
    put plate_loss "$(awk -F, 'FNR == 1 { f++; for (i = 1; i <= NF; i++) c[f, $i] = i; next }
        $c[f, "status"] == "ok" { k = $c[f, "duty"] SUBSEP $c[f, "Q_load"]; eta[f, k] = $c[f, "eta"]; q[f, k] = $c[f, "q_A"]
            if (f == 1) { if (!($c[f, "duty"] in lo) || $c[f, "Q_load"] < lo[$c[f, "duty"]]) lo[$c[f, "duty"]] = $c[f, "Q_load"]; order[++n] = $c[f, "duty"] } }
        END { for (i = 1; i <= n; i++) { d = order[i]; if (d in done) continue; done[d] = 1; k = d SUBSEP lo[d]
              if ((2, k) in eta) printf "%sduty %s: %.3f -> %.3f at %.2f l/min", (m++ ? "; " : ""), d, eta[1, k], eta[2, k], q[2, k] * 60000 } }' \
        "$work/t/forward.csv" "$work/t/plate.csv")"
    # The settling check against the same points of the forward sweep.
    put settle_table "$(awk -F, 'FNR == 1 { f++; for (i = 1; i <= NF; i++) c[f, $i] = i; next }
        BEGIN { print "| duty | Q_load (l/min) | p_A (bar), short run | p_A (bar), twice as long | eta HBC, short | eta HBC, twice as long | eta resistance control, short | twice as long |"
                print "|---|---|---|---|---|---|---|---|" }
        $c[f, "status"] == "ok" { k = $c[f, "duty"] SUBSEP $c[f, "Q_load"]; p[f, k] = $c[f, "p_A"]; e[f, k] = $c[f, "eta"]; r[f, k] = $c[f, "eta_R"]
            if (f == 2) { keys[++n] = k; d[n] = $c[f, "duty"]; q[n] = $c[f, "Q_load"] } }
        END { for (i = 1; i <= n; i++) { k = keys[i]; if (!((1, k) in p)) continue
              printf "| %s | %.1f | %.2f | %.2f | %.3f | %.3f | %.3f | %.3f |\n", d[i], q[i] * 60000, p[1, k] / 1e5, p[2, k] / 1e5, e[1, k], e[2, k], r[1, k], r[2, k] } }' \
        "$work/t/forward.csv" "$work/t/settle.csv")"
    put recuperation_table "$(sweep_awk "$work/t/recuperation.csv" '
        BEGIN { print "| duty | Q_load (l/min at 10 bar) | p_A (bar) | q_A from the load (l/min) | eta recuperation | p_min (bar) | p_start (bar), pilots | settling: E_C / E_L |"
                print "|---|---|---|---|---|---|---|---|" }
        $c["status"] != "ok" { printf "| %s | %.1f | failed: %s ||||||\n", $c["duty"], $c["Q_load"] * 60000, $c["error"]; next }
        { u = ($c["stored"] < 0 ? -$c["stored"] : $c["stored"]) >= '"$stored_tol"'
          printf "| %s | %.1f | %.2f | %.3f | %.3f | %.2f | %.2f, %d | %s%+.1e%s |\n", $c["duty"], $c["Q_load"] * 60000, $c["p_A"] / 1e5, $c["q_A"] * 60000, $c["eta"], $c["p_min"] / 1e5,
            $c["p_start"] / 1e5, $c["pilots"], (u ? "**" : ""), $c["stored"], (u ? " not settled**" : "") }')"
    put recuperation_range "$(sweep_awk "$work/t/recuperation.csv" '
        $c["status"] == "ok" { if (!n++ || $c["eta"] < lo) lo = $c["eta"]; if (n == 1 || $c["eta"] > hi) hi = $c["eta"] }
        END { if (n) printf "%.3f .. %.3f", lo, hi; else printf "n/a" }')"
    put recuperation_pmin "$(sweep_awk "$work/t/recuperation.csv" '
        $c["status"] == "ok" && (!seen || $c["p_min"] < m) { seen = 1; m = $c["p_min"] } END { if (seen) printf "%.2f", m / 1e5; else printf "n/a" }')"
    plot_tables
}

# The tables the efficiency figures draw: x = load flow in l/min, one curve per duty ratio;
# forward: eta of the HBC with static check valves, with plate dynamics, and of resistance
# control (at the static points); each with its units sidecar.
plot_tables() {
    awk -F, 'FNR == 1 { f++; for (i = 1; i <= NF; i++) c[f, $i] = i; next }
        BEGIN { print "point,duty,q_A,eta_HBC,eta_HBC_plate,eta_resistance_control,status" }
        $c[f, "status"] == "ok" { q = $c[f, "q_A"] * 60000; e = $c[f, "eta"]; r = $c[f, "eta_R"]
            if (f == 1) printf "%d,%s,%.6g,%.6g,,%.6g,ok\n", n++, $c[f, "duty"], q, e, r
            else printf "%d,%s,%.6g,,%.6g,,ok\n", n++, $c[f, "duty"], q, e }' \
        "$work/t/forward.csv" "$work/t/plate.csv" > "$work/efficiency-forward.csv"
    printf 'name,unit,role\nduty,,parameter\nq_A,l/min,measure\neta_HBC,,measure\neta_HBC_plate,,measure\neta_resistance_control,,measure\n' \
        > "$work/efficiency-forward.units.csv"
    sweep_awk "$work/t/recuperation.csv" '
        BEGIN { print "point,Q_load,q_A,eta_recuperation,status" }
        $c["status"] == "ok" { printf "%d,%.6g,%.6g,%.6g,ok\n", n++, $c["Q_load"] * 60000, $c["q_A"] * 60000, $c["eta"] }' \
        > "$work/efficiency-recuperation.csv"
    printf 'name,unit,role\nQ_load,l/min,parameter\nq_A,l/min,measure\neta_recuperation,,measure\n' \
        > "$work/efficiency-recuperation.units.csv"
}

