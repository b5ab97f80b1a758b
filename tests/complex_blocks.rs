//! Arrays of operator records (issue 11): the Modelica Standard Library's `Complex` in
//! array comprehensions (`{if c[k] then conj(u[k]) else u[k] for k in 1:n}`), in `fill`
//! of a record constructor and of a record component, and with operator arithmetic inside
//! a comprehension (the polynomial `b(jw)` of ComplexBlocks' TransferFunction), each in a
//! binding and in an equation, against values computed by hand; the MSL's
//! ShowTransferFunction against its analytic frequency response; and the product of two
//! arrays of records (`'*'.scalarProduct`, array inputs not inlined yet) refused by name.

#[path = "common/results.rs"]
mod results;
use results::Results;

#[path = "common/binary.rs"]
mod binary;
use binary::msl_root;

/// `hydrosim simulate` of `Arrays.model` over 1 s with `MODELICAPATH` set to `root`.
fn simulate(model: &str, root: &std::path::Path) -> Results {
    let out = std::process::Command::new(env!("CARGO_BIN_EXE_hydrosim"))
        .args([
            "simulate",
            "tests/complex_blocks/Arrays.mo",
            "--model",
            &format!("Arrays.{model}"),
            "--stop",
            "1",
            "--interval",
            "0.25",
        ])
        .current_dir(env!("CARGO_MANIFEST_DIR"))
        .env("MODELICAPATH", root)
        .output()
        .expect("hydrosim runs");
    let stderr = String::from_utf8_lossy(&out.stderr);
    assert!(out.status.success(), "{model} failed:\n{stderr}");
    assert!(!stderr.contains("error["), "{stderr}");
    Results::from_csv(&String::from_utf8_lossy(&out.stdout))
}

/// Every row of `column` against `exact(t)`, relative to `1 + |exact|`.
fn follows(r: &Results, column: &str, exact: impl Fn(f64) -> f64) {
    for (t, x) in r.time().into_iter().zip(r.column(column)) {
        let want = exact(t);
        assert!(
            (x - want).abs() <= 1e-12 * (1.0 + want.abs()),
            "{column} at t = {t}: {x} is not {want}"
        );
    }
}

#[test]
fn a_comprehension_of_conjugates_conjugates_the_chosen_elements() {
    let Some(root) = msl_root() else { return };
    let r = simulate("ConjComprehension", &root);
    // u = {1+2j, 3-1j, t+1j}; c = {true, false, true}: v conjugates u[1] and u[3].
    follows(&r, "v[1].re", |_| 1.0);
    follows(&r, "v[1].im", |_| -2.0);
    follows(&r, "v[2].re", |_| 3.0);
    follows(&r, "v[2].im", |_| -1.0);
    follows(&r, "v[3].re", |t| t);
    follows(&r, "v[3].im", |_| -1.0);
    // e (an equation) conjugates the others: u[1], conj(u[2]) = 3+1j, u[3].
    follows(&r, "e[1].im", |_| 2.0);
    follows(&r, "e[2].re", |_| 3.0);
    follows(&r, "e[2].im", |_| 1.0);
    follows(&r, "e[3].re", |t| t);
    follows(&r, "e[3].im", |_| 1.0);
}

#[test]
fn fill_of_a_record_repeats_its_fields() {
    let Some(root) = msl_root() else { return };
    let r = simulate("Filled", &root);
    for k in 1..=3 {
        follows(&r, &format!("kv[{k}].re"), |_| 1.0);
        follows(&r, &format!("kv[{k}].im"), |_| 0.0);
    }
    // u = 2 + t j, in the binding z and in the equation y.
    for k in 1..=2 {
        for name in ["y", "z"] {
            follows(&r, &format!("{name}[{k}].re"), |_| 2.0);
            follows(&r, &format!("{name}[{k}].im"), |t| t);
        }
    }
}

#[test]
fn operator_arithmetic_inside_a_comprehension_evaluates_the_polynomial() {
    let Some(root) = msl_root() else { return };
    let r = simulate("Polynomial", &root);
    // bw[i] = b[i] w^(3-i) j^(3-i) with b = {1, 2, 3}, w = 1 + t:
    // bw = {-w^2, 2wj, 3}, so b(jw) = (3 - w^2) + 2w j.
    let w = |t: f64| 1.0 + t;
    follows(&r, "bw[1].re", |t| -w(t) * w(t));
    follows(&r, "bw[1].im", |_| 0.0);
    follows(&r, "bw[2].re", |_| 0.0);
    follows(&r, "bw[2].im", |t| 2.0 * w(t));
    follows(&r, "bw[3].re", |_| 3.0);
    follows(&r, "bSum.re", |t| 3.0 - w(t) * w(t));
    follows(&r, "bSum.im", |t| 2.0 * w(t));
}

#[test]
fn the_msl_transfer_function_example_follows_the_analytic_frequency_response() {
    let Some(csv) = binary::msl_simulate_csv(
        "Modelica.ComplexBlocks.Examples.ShowTransferFunction",
        "lg_w,dB,phi",
    ) else {
        return;
    };
    let r = Results::from_csv(&csv);
    // H(jw) = -m / (m (jw)^2 + d jw + c) with m = 0.2, d = 0.01, c = 0.1.
    let (m, d, c) = (0.2, 0.01, 0.1);
    let rows = r
        .column("lg_w")
        .into_iter()
        .zip(r.column("dB"))
        .zip(r.column("phi"));
    for ((lg_w, db), phi) in rows {
        let w = 10f64.powf(lg_w);
        let (re, im) = (c - m * w * w, d * w);
        let den = re * re + im * im;
        // -m / (re + j im) = -m (re - j im) / den.
        let (h_re, h_im) = (-m * re / den, m * im / den);
        let want_db = 20.0 * (h_re.hypot(h_im)).log10();
        let want_phi = h_im.atan2(h_re);
        assert!(
            (db - want_db).abs() <= 1e-9 * (1.0 + want_db.abs()),
            "dB at lg w = {lg_w}: {db} is not {want_db}"
        );
        assert!(
            (phi - want_phi).abs() <= 1e-9,
            "phi at lg w = {lg_w}: {phi} is not {want_phi}"
        );
    }
    assert!(r.column("lg_w").len() > 100, "the sweep has its rows");
}

#[test]
fn a_product_of_two_arrays_of_records_is_refused_by_name() {
    let Some(root) = msl_root() else { return };
    let out = std::process::Command::new(env!("CARGO_BIN_EXE_hydrosim"))
        .args([
            "flatten",
            "tests/complex_blocks/Arrays.mo",
            "--model",
            "Arrays.VectorProduct",
        ])
        .current_dir(env!("CARGO_MANIFEST_DIR"))
        .env("MODELICAPATH", root)
        .output()
        .expect("hydrosim runs");
    let stderr = String::from_utf8_lossy(&out.stderr);
    assert!(
        !out.status.success(),
        "accepted:\n{}",
        String::from_utf8_lossy(&out.stdout)
    );
    // Not `c1.re` of `'*'.multiply` reported unknown (the arrays were taken for records).
    assert_eq!(binary::error_codes(&stderr), ["E0405"], "{stderr}");
    assert!(stderr.contains("`*` of an array of records"), "{stderr}");
}
