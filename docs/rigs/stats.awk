# The numbers docs/rigs.md reports, computed from result tables of `hydrosim simulate --out`
# (a header of names, then rows; event rows repeat a time). Called by docs/rigs/regenerate.sh:
#   awk -F, -v what=experiment -v t0=T0 -v t1=T1 -f stats.awk run.csv
#       key=value lines: stop, energy (J), reversals of v faster than 1 mm/s over [t0, t1],
#       RMS of x - x_ref, the lowest node pressure with its time and node, peak |v|, the
#       stuck rows (v = 0 here and in both neighbours) with their p_A range, the mean p_A over
#       [t0, t1], the mean supply power over the last second and p_A at the end
#   awk -F, -v what=frequency -v t0=T0 -f stats.awk run.csv
#       the frequency of x from its upward crossings of its mid-range after t0
#   awk -F, -v what=gain -f stats.awk run.csv
#       the oscillation test of shared/rigs.md over the last 1 s: the standard deviation of v
#       (over the rows, as tests/rigs/rig.rs takes it), its sign changes, oscillates=1 when
#       std > 1 mm/s and at least two sign changes
#   awk -F, -v what=compare -f stats.awk a.csv b.csv
#       b against a at the rows of a (b interpolated) over the span both cover: max |dx|,
#       max |dp_A|, the relative difference of the energy at the span's end and of the mean
#       p_A over the second half of the span
# Reads the files; writes key=value lines on stdout.

function abs(x) { return x < 0 ? -x : x }

FNR == 1 {
    file++
    for (i = 1; i <= NF; i++) { name = $i; gsub(/"/, "", name); col[file, name] = i }
    next
}

# Rows of the first file (compare: the second file's rows are the reference grid).
{
    n[file]++
    k = n[file]
    t[file, k] = $(col[file, "time"]) + 0
    x[file, k] = $(col[file, "x"]) + 0
    p[file, k] = $(col[file, "p_A"]) + 0
    w[file, k] = $(col[file, "energy.W"]) + 0
    if ((file, "v") in col) v[file, k] = $(col[file, "v"]) + 0
    if ((file, "x_ref") in col) xr[file, k] = $(col[file, "x_ref"]) + 0
    if ((file, "p_0") in col) p0[file, k] = $(col[file, "p_0"]) + 0
    else p0[file, k] = p[file, k]
}

# Linear interpolation of array a of file f at time s (rows ascending in time).
function interp(a, f, s,    i) {
    while (cursor[f] < n[f] && t[f, cursor[f] + 1] <= s) cursor[f]++
    i = cursor[f]
    if (i < 1) return a[f, 1]
    if (i >= n[f] || t[f, i + 1] == t[f, i]) return a[f, i]
    return a[f, i] + (a[f, i + 1] - a[f, i]) * (s - t[f, i]) / (t[f, i + 1] - t[f, i])
}

# Trapezoidal mean of array a of file f over [a0, a1].
function mean_over(a, f, a0, a1,    k, sum, lo, hi, ya, yb) {
    sum = 0
    for (k = 2; k <= n[f]; k++) {
        lo = t[f, k - 1] > a0 ? t[f, k - 1] : a0
        hi = t[f, k] < a1 ? t[f, k] : a1
        if (hi > lo && t[f, k] > t[f, k - 1]) {
            ya = a[f, k - 1] + (a[f, k] - a[f, k - 1]) * (lo - t[f, k - 1]) / (t[f, k] - t[f, k - 1])
            yb = a[f, k - 1] + (a[f, k] - a[f, k - 1]) * (hi - t[f, k - 1]) / (t[f, k] - t[f, k - 1])
            sum += 0.5 * (ya + yb) * (hi - lo)
        }
    }
    return sum / (a1 - a0)
}

function experiment(    k, last, rev, se, pmin, tmin, node, vmax, stuck, lo, hi, e, i0) {
    last = 0; rev = 0; se = 0; pmin = 1e300; vmax = 0; stuck = 0; lo = 1e300; hi = -1e300
    for (k = 1; k <= n[1]; k++) {
        if (t[1, k] >= t0 && t[1, k] <= t1 && abs(v[1, k]) > 1e-3) {
            s = v[1, k] > 0 ? 1 : -1
            if (last != 0 && s != last) rev++
            last = s
        }
        se += (x[1, k] - xr[1, k]) ^ 2
        if (p[1, k] < pmin) { pmin = p[1, k]; tmin = t[1, k]; node = "A" }
        if (p0[1, k] < pmin) { pmin = p0[1, k]; tmin = t[1, k]; node = "0" }
        if (abs(v[1, k]) > vmax) vmax = abs(v[1, k])
        if (k > 1 && k < n[1] && v[1, k - 1] == 0 && v[1, k] == 0 && v[1, k + 1] == 0) {
            stuck++
            if (p[1, k] < lo) lo = p[1, k]
            if (p[1, k] > hi) hi = p[1, k]
        }
    }
    e = w[1, n[1]]
    # The row nearest one second before the end: the mean power at rest.
    for (i0 = n[1]; i0 > 1 && t[1, i0] > t[1, n[1]] - 1; i0--) ;
    printf "stop=%.4g\nenergy=%.1f\nenergy_raw=%.6g\nreversals=%d\nrms_mm=%.2f\n", t[1, n[1]], e, e, rev, sqrt(se / n[1]) * 1e3
    printf "pmin_bar=%.2f\ntmin=%.3f\npmin_node=%s\nvmax_mm=%.0f\n", pmin / 1e5, tmin, node, vmax * 1e3
    printf "stuck=%d\nstuck_lo_bar=%.2f\nstuck_hi_bar=%.2f\n", stuck, lo / 1e5, hi / 1e5
    printf "mean_pA_bar=%.3f\n", mean_over(p, 1, t0, t1) / 1e5
    printf "power_last=%.6g\npA_end_bar=%.2f\n", (e - w[1, i0]) / (t[1, n[1]] - t[1, i0]), p[1, n[1]] / 1e5
}

function frequency(    k, lo, hi, mid, ups, first, lastup, c) {
    lo = 1e300; hi = -1e300; ups = 0
    for (k = 1; k <= n[1]; k++) if (t[1, k] > t0) {
        if (x[1, k] < lo) lo = x[1, k]
        if (x[1, k] > hi) hi = x[1, k]
    }
    mid = 0.5 * (lo + hi)
    for (k = 2; k <= n[1]; k++) {
        if (t[1, k - 1] > t0 && x[1, k - 1] < mid && x[1, k] >= mid) {
            c = t[1, k - 1] + (t[1, k] - t[1, k - 1]) * (mid - x[1, k - 1]) / (x[1, k] - x[1, k - 1])
            if (ups == 0) first = c
            lastup = c
            ups++
        }
    }
    if (ups < 3) { print "frequency: too few crossings of x: " ups > "/dev/stderr"; exit 1 }
    printf "frequency=%.6g\ncrossings=%d\n", (ups - 1) / (lastup - first), ups
}

function gain(    k, t1, m, s, sd, rev, last, c) {
    t1 = t[1, n[1]]; m = 0; c = 0; s = 0; rev = 0; last = 0
    for (k = 1; k <= n[1]; k++) if (t[1, k] >= t1 - 1) { m += v[1, k]; c++ }
    m /= c
    for (k = 1; k <= n[1]; k++) if (t[1, k] >= t1 - 1) {
        s += (v[1, k] - m) ^ 2
        if (v[1, k] != 0) {
            if (last != 0 && (v[1, k] > 0 ? 1 : -1) != last) rev++
            last = v[1, k] > 0 ? 1 : -1
        }
    }
    sd = sqrt(s / c)
    printf "sd_mm=%.3g\nreversals=%d\noscillates=%d\n", sd * 1e3, rev, (sd > 1e-3 && rev >= 2)
}

# File 2 against file 1 at the rows of file 1, over the time both cover (file 2 may be a
# run cut shorter): the energies at the end of that span.
function compare(    k, dx, dp, ea, eb, h0, h1) {
    dx = 0; dp = 0
    h1 = t[1, n[1]] < t[2, n[2]] ? t[1, n[1]] : t[2, n[2]]
    for (k = 1; k <= n[1] && t[1, k] <= h1; k++) {
        d = abs(x[1, k] - interp(x, 2, t[1, k])); if (d > dx) dx = d
    }
    cursor[2] = 0
    for (k = 1; k <= n[1] && t[1, k] <= h1; k++) {
        d = abs(p[1, k] - interp(p, 2, t[1, k])); if (d > dp) dp = d
    }
    cursor[1] = 0; cursor[2] = 0
    ea = interp(w, 1, h1); eb = interp(w, 2, h1)
    m = abs(ea) > abs(eb) ? abs(ea) : abs(eb); if (m < 1) m = 1
    h0 = 0.5 * (t[1, 1] + h1)
    ma = mean_over(p, 1, h0, h1); mb = mean_over(p, 2, h0, h1)
    printf "dx_max_m=%.3g\ndp_max_bar=%.3g\nenergy_rel=%.2g\nmean_pA_rel=%.2g\n", dx, dp / 1e5, abs(ea - eb) / m, abs(ma - mb) / abs(ma)
    printf "energy_a=%.6g\nenergy_b=%.6g\nspan=%.4g\n", ea, eb, h1
}

END {
    if (what == "experiment") experiment()
    else if (what == "frequency") frequency()
    else if (what == "compare") compare()
    else if (what == "gain") gain()
    else { print "stats.awk: unknown what=" what > "/dev/stderr"; exit 2 }
}
