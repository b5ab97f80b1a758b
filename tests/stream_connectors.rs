//! Stream connectors (spec 15) with the models of `tests/stream/`: `inStream` of one-to-one
//! connections, of a three-way junction (the mass-weighted mean of what flows in), through a
//! model whose connectors are outside ones (a tee), of an open port; `actualStream` through
//! flow reversal; the energy balance of a mixing volume against its exponential response;
//! the refusals (E0464-E0466) and the flat equations. Values are computed by hand from the
//! models' parameters. Runs the `hydrosim` binary as a user would.

#[path = "common/results.rs"]
mod results;
use results::Results;

#[path = "common/binary.rs"]
mod binary;
use binary::{error_codes, hydrosim};

const STREAMS: &str = "tests/stream/Streams.mo";

fn simulate(model: &str, extra: &[&str]) -> Results {
    let mut args = vec!["simulate", STREAMS, "--model", model];
    args.extend_from_slice(extra);
    let run = hydrosim(&args);
    assert!(run.ok, "{model} failed:\n{}", run.stderr);
    assert!(!run.stderr.contains("error["), "{}", run.stderr);
    Results::from_csv(&run.stdout)
}

/// `column` equals `exact(t)` at every output time, to `relative`.
fn follows(r: &Results, column: &str, relative: f64, exact: impl Fn(f64) -> f64) {
    let times = r.time();
    assert!(times.len() >= 3, "{column}: too few rows");
    for (t, x) in times.into_iter().zip(r.column(column)) {
        let e = exact(t);
        assert!(
            (x - e).abs() <= relative * e.abs().max(1.0),
            "{column} at {t}: {x}, not {e}"
        );
    }
}

#[test]
fn one_to_one_the_inflow_is_the_other_sides_outflow() {
    let r = simulate("Streams.SourceSink", &["--stop", "1"]);
    // The source pushes 2 kg/s at h = 3e5 into the sink, whose own outflow value is 0.
    follows(&r, "sink.h_in", 1e-12, |_| 3e5);
    follows(&r, "source.h_in", 1e-12, |_| 0.0);
    follows(&r, "sink.port.m_flow", 1e-12, |_| 2.0);
}

/// Junction3 and TeeJunction: a (0.3 + 0.2 t kg/s at 1e5 J/kg) and b (0.7 - 0.1 t kg/s at
/// 4e5 J/kg) flow into the sink.
fn mixed_enthalpy(t: f64) -> f64 {
    let (ma, mb) = (0.3 + 0.2 * t, 0.7 - 0.1 * t);
    (ma * 1e5 + mb * 4e5) / (ma + mb)
}

#[test]
fn a_three_way_junction_mixes_by_mass_flow() {
    let r = simulate("Streams.Junction3", &["--interval", "0.1"]);
    follows(&r, "sink.h_in", 1e-9, mixed_enthalpy);
    // What would flow into a source comes from b alone: the sink takes, it gives nothing.
    follows(&r, "a.h_in", 1e-9, |_| 4e5);
    follows(&r, "b.h_in", 1e-9, |_| 1e5);
    follows(&r, "sink.port.m_flow", 1e-12, |t| 1.0 + 0.1 * t);
}

#[test]
fn outside_connectors_carry_the_mixture_up_the_hierarchy() {
    // The same junction inside a Tee whose three ports are joined by `connect` within it:
    // each port's outflow is the mixing of what the other two bring (spec 15.2, the end).
    let r = simulate("Streams.TeeJunction", &["--interval", "0.1"]);
    follows(&r, "sink.h_in", 1e-9, mixed_enthalpy);
    follows(&r, "tee.p3.h_outflow", 1e-9, mixed_enthalpy);
    follows(&r, "a.h_in", 1e-9, |_| 4e5);
}

#[test]
fn an_open_port_sees_its_own_outflow_and_no_flow() {
    let r = simulate("Streams.Unconnected", &["--stop", "1"]);
    follows(&r, "h_in", 1e-12, |_| 7e5);
    follows(&r, "m", 1e-12, |_| 0.0);
}

#[test]
fn actual_stream_follows_the_flow_through_reversal() {
    let r = simulate("Streams.Reversal", &[]);
    let (m, h_a, big_h) = (
        r.column("pump.m"),
        r.column("pump.h_a"),
        r.column("pump.H_a"),
    );
    let mut both_ways = (0, 0);
    for (k, t) in r.time().into_iter().enumerate() {
        let exact_m = (2.0 * std::f64::consts::PI * t).sin();
        assert!((m[k] - exact_m).abs() <= 1e-9, "m at {t}: {}", m[k]);
        if exact_m.abs() < 1e-3 {
            continue; // at the reversal itself either side is right
        }
        // Into the pump at port_a: the left boundary's 1e5; out of it: what comes from the
        // right boundary through the pump, 5e5.
        let h = if exact_m > 0.0 { 1e5 } else { 5e5 };
        assert_eq!(h_a[k], h, "h_a at {t} with m = {exact_m}");
        assert!(
            (big_h[k] - m[k] * h).abs() <= 1e-9 * h,
            "H_a at {t}: {}",
            big_h[k]
        );
        if exact_m > 0.0 {
            both_ways.0 += 1;
        } else {
            both_ways.1 += 1;
        }
    }
    assert!(both_ways.0 > 50 && both_ways.1 > 50, "{both_ways:?}");
}

#[test]
fn a_mixing_volume_relaxes_exponentially_to_the_mixed_inflow() {
    // M dh/dt = (ma + mb) (h_mix - h): h_mix = (0.3 * 1e5 + 0.5 * 4e5) / 0.8 = 287500,
    // time constant M / (ma + mb) = 2.5 s, from h(0) = 2e5. Run at Tolerance = 1e-10.
    let r = simulate("Streams.MixingVolume", &[]);
    let exact = |t: f64| 287500.0 + (2e5 - 287500.0) * (-t / 2.5).exp();
    follows(&r, "volume.h", 1e-8, exact);
    follows(&r, "sink.h_in", 1e-8, exact);
    assert!((r.last("volume.h") - exact(10.0)).abs() < 1e-3);
}

/// The rendered errors of `hydrosim flatten` on a model of `tests/stream/Refusals.mo`,
/// which must have exactly the code given.
fn refusal(model: &str, code: &str) -> String {
    let run = hydrosim(&["flatten", "tests/stream/Refusals.mo", "--model", model]);
    assert!(!run.ok, "{model} was accepted:\n{}", run.stdout);
    assert_eq!(error_codes(&run.stderr), vec![code], "{}", run.stderr);
    run.stderr
}

#[test]
fn a_stream_connector_needs_exactly_one_flow() {
    insta::assert_snapshot!("without_flow", refusal("Refusals.WithoutFlow", "E0464"));
    insta::assert_snapshot!("two_flows", refusal("Refusals.WithTwoFlows", "E0464"));
}

#[test]
fn stream_operators_take_stream_variables_only() {
    let text = refusal("Refusals.InStreamOfPotential", "E0465");
    insta::assert_snapshot!("in_stream_of_potential", text);
    let text = refusal("Refusals.ActualStreamOfExpression", "E0465");
    insta::assert_snapshot!("actual_stream_of_expression", text);
}

#[test]
fn a_stream_connects_only_to_a_stream() {
    insta::assert_snapshot!(
        "stream_to_potential",
        refusal("Refusals.StreamToPotential", "E0466")
    );
}

fn flat(model: &str) -> String {
    let run = hydrosim(&["flatten", STREAMS, "--model", model]);
    assert!(run.ok, "{model}:\n{}", run.stderr);
    run.stdout
}

#[test]
fn flat_stream_equations() {
    // One-to-one and the tee: plain equalities; the reversal: the product with the flow
    // under noEvent, the bare actualStream with its event; the junction: the mixing rule.
    insta::assert_snapshot!("flat_source_sink", flat("Streams.SourceSink"));
    insta::assert_snapshot!("flat_tee_junction", flat("Streams.TeeJunction"));
    insta::assert_snapshot!("flat_reversal", flat("Streams.Reversal"));
    insta::assert_snapshot!("flat_junction3", flat("Streams.Junction3"));
}

#[test]
fn the_balance_counts_stream_equations_of_outside_connectors() {
    // Tee: 6 unknowns; 1 potential, 1 flow sum, 2 outside stream equations and its 2 flows
    // given from outside. The sink alone misses one: port.h_outflow.
    let text = refusal("Refusals.Unbalanced", "E0411");
    assert!(text.contains("`sink`"), "{text}");
    assert!(!text.contains("`tee`"), "{text}");
    insta::assert_snapshot!("unbalanced", text);
}
