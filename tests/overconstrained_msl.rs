//! Modelica.Electrical.QuasiStatic examples, whose every circuit is a loop of the virtual
//! connection graph (spec 9.4.2), against the analytic phasor solution. Skipped without
//! the Modelica Standard Library on `MODELICAPATH`.

#[path = "common/binary.rs"]
mod binary;

#[test]
fn the_library_series_resonance_has_the_current_of_r_plus_j_x() {
    // V = 1 at f ramping from 1e-6 to 2 Hz; R = 0.1, L = C = 1 / (2 pi):
    // Z = R + j (w L - 1 / (w C)) = 0.1 + j (f - 1 / f), I = V / Z.
    let class = "Modelica.Electrical.QuasiStatic.SinglePhase.Examples.SeriesResonance";
    let Some(csv) = binary::msl_simulate_csv(class, "I_abs,I_arg,f.y") else {
        return;
    };
    let mut lines = csv.lines();
    let header: Vec<&str> = lines.next().expect("a header").split(',').collect();
    let col = |name: &str| header.iter().position(|h| *h == name).expect(name);
    let (abs, arg, f) = (col("I_abs"), col("I_arg"), col("f.y"));
    let mut rows = 0;
    for line in lines {
        let v: Vec<f64> = line
            .split(',')
            .map(|x| x.parse().expect("a number"))
            .collect();
        let x = v[f] - 1.0 / v[f];
        let (expected_abs, expected_arg) = (1.0 / 0.1f64.hypot(x), -x.atan2(0.1));
        assert!(
            (v[abs] - expected_abs).abs() < 1e-9 * expected_abs,
            "{line}"
        );
        assert!((v[arg] - expected_arg).abs() < 1e-9, "{line}");
        rows += 1;
    }
    // Through the resonance at f = 1 Hz, where |I| = 10, to the stop time.
    assert!(rows > 100, "{rows} rows");
    assert!(
        csv.lines().last().unwrap().starts_with("1,")
            || csv.lines().last().unwrap().starts_with("1.0,")
    );
}
