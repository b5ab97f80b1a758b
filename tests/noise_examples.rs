//! The Modelica Standard Library's noise examples (issue 11), simulated by the `hydrosim`
//! binary: their initialization sets Integer seeds through functions that accept an
//! Integer only (E0533 before: the finite differences of Newton handed them a fraction).
//! The statistics the examples compute of their noise are checked against the
//! distribution's, within five standard errors of the sample: 5,000 draws (one per 1 ms
//! over the first 5 s of their 20 s, which take minutes at their tolerance of 1e-9). The library is found through `MODELICAPATH`; without it the tests
//! skip with a message. ActuatorWithNoise's pattern, an array parameter bound to a call
//! with an array output, is checked on a small model of its own.

#[path = "common/binary.rs"]
mod binary;
use binary::{hydrosim, msl_root, msl_simulate_csv};
use std::process::Command;

#[path = "common/results.rs"]
mod results;
use results::Results;

/// How long the statistics examples are simulated, and the draws in that time (1 ms each).
const STOP: &str = "5";
const DRAWS: f64 = 5_000.0;

fn close(actual: f64, expected: f64, tolerance: f64, what: &str) {
    assert!(
        (actual - expected).abs() <= tolerance,
        "{what} = {actual} is not within {tolerance} of {expected}"
    );
}

/// The final mean, variance and standard deviation errors the example computes (its
/// estimate minus the distribution's), and its noise signal.
fn statistics(class: &str) -> Option<(f64, f64, f64, Vec<f64>)> {
    let vars = "meanError.y,varianceError.y,sigmaError.y,noise.y";
    let root = msl_root()?;
    let out = Command::new(env!("CARGO_BIN_EXE_hydrosim"))
        .args(["simulate", class, "--vars", vars, "--stop", STOP])
        .env("MODELICAPATH", root)
        .output()
        .expect("hydrosim runs");
    let stderr = String::from_utf8_lossy(&out.stderr);
    assert!(out.status.success(), "{class} failed:\n{stderr}");
    let r = Results::from_csv(&String::from_utf8_lossy(&out.stdout));
    assert_eq!(r.time().last().copied(), Some(5.0), "{class} runs to 5 s");
    let errors = (
        r.last("meanError.y"),
        r.last("varianceError.y"),
        r.last("sigmaError.y"),
    );
    Some((errors.0, errors.1, errors.2, r.column("noise.y")))
}

#[test]
fn uniform_noise_has_the_mean_and_variance_of_its_band() {
    let class = "Modelica.Blocks.Examples.Noise.UniformNoiseProperties";
    let Some((mean, variance, sigma, y)) = statistics(class) else {
        return;
    };
    // Uniform on [0, 6]: mean 3, variance 36/12 = 3, fourth central moment 6^4/80. The
    // standard errors of N draws: sigma/sqrt(N) for the mean, sqrt((m4 - var^2)/N) for the
    // variance, that over 2 sigma for the standard deviation.
    let var = 3.0f64;
    let se_mean = (var / DRAWS).sqrt();
    let se_var = ((1296.0 / 80.0 - var * var) / DRAWS).sqrt();
    close(mean, 0.0, 5.0 * se_mean, "mean - 3");
    close(variance, 0.0, 5.0 * se_var, "variance - 3");
    close(
        sigma,
        0.0,
        5.0 * se_var / (2.0 * var.sqrt()),
        "std - sqrt(3)",
    );
    assert!(
        y.iter().all(|v| (0.0..=6.0).contains(v)),
        "noise leaves [0, 6]"
    );
    // Not a constant: the noise takes many values.
    let distinct = y.iter().filter(|v| (**v - y[0]).abs() > 1e-3).count();
    assert!(distinct > y.len() / 2, "noise barely changes");
}

#[test]
fn normal_noise_has_the_mean_and_variance_of_its_distribution() {
    let class = "Modelica.Blocks.Examples.Noise.NormalNoiseProperties";
    let Some((mean, variance, sigma, y)) = statistics(class) else {
        return;
    };
    // Normal with mu = 3, sigma = 1: standard errors sigma/sqrt(N) (mean),
    // sigma^2 sqrt(2/N) (variance), sigma/sqrt(2N) (standard deviation).
    close(mean, 0.0, 5.0 / DRAWS.sqrt(), "mean - 3");
    close(variance, 0.0, 5.0 * (2.0 / DRAWS).sqrt(), "variance - 1");
    close(sigma, 0.0, 5.0 / (2.0 * DRAWS).sqrt(), "std - 1");
    let distinct = y.iter().filter(|v| (**v - y[0]).abs() > 1e-3).count();
    assert!(distinct > y.len() / 2, "noise barely changes");
}

#[test]
fn the_same_seed_gives_bit_identical_noise_twice() {
    let class = "Modelica.Blocks.Examples.Noise.UniformNoise";
    let vars = "uniformNoise1.y,uniformNoise2.y";
    let Some(first) = msl_simulate_csv(class, vars) else {
        return;
    };
    let second = msl_simulate_csv(class, vars).expect("the library is there");
    assert_eq!(first, second);
    // 100 draws in 2 s, in the band [-1, 3] of `uniformNoise2`, changing.
    let r = Results::from_csv(&first);
    let y = r.column("uniformNoise2.y");
    assert!(
        y.iter().all(|v| (-1.0..=3.0).contains(v)),
        "noise leaves [-1, 3]"
    );
    let distinct = y.iter().filter(|v| (**v - y[0]).abs() > 1e-3).count();
    assert!(distinct > y.len() / 2, "noise barely changes");
}

#[test]
fn each_element_of_an_array_parameter_bound_to_an_array_output_is_its_own() {
    // phi = orientation(3) = {0, 2/3, 4/3} (the odd branch), psi = orientation(4) =
    // {0, 1/4, 1/2, 3/4} (the loop); every element was the whole array (E0503, not a number).
    let file = "tests/noise/ArrayOutputBinding.mo";
    let run = hydrosim(&["simulate", file, "--stop", "1"]);
    assert!(run.ok, "{}", run.stderr);
    let r = Results::from_csv(&run.stdout);
    let phi: Vec<f64> = (1..=3).map(|k| r.last(&format!("a[{k}]"))).collect();
    let psi: Vec<f64> = (1..=4).map(|k| r.last(&format!("b[{k}]"))).collect();
    assert_eq!(phi, [0.0, 2.0 / 3.0, 4.0 / 3.0]);
    assert_eq!(psi, [0.0, 0.25, 0.5, 0.75]);
    let x = r.last("x");
    assert!((x - (4.0 / 3.0 + 0.75)).abs() <= 1e-9, "x(1) = {x}");
}
