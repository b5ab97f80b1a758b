//! Examples of `Modelica.Electrical.Digital` (issue 11) simulated by the `hydrosim` binary
//! and checked against the logic they build, read off the example's own sources and
//! delays. The library is found through `MODELICAPATH`; the tests skip without it. Logic
//! values are the enumeration's ordinals: 'U' 1, 'X' 2, '0' 3, '1' 4.

#[path = "common/binary.rs"]
mod binary;
#[path = "common/results.rs"]
mod results;

use results::Results;

const U: f64 = 1.0;
const X: f64 = 2.0;
const ZERO: f64 = 3.0;
const ONE: f64 = 4.0;

fn run(class: &str, vars: &str) -> Option<Results> {
    binary::msl_simulate_csv(class, vars).map(|csv| Results::from_csv(&csv))
}

/// The value of `name` in the row closest to `t`.
fn at(r: &Results, name: &str, t: f64) -> f64 {
    r.column(name)[r.row_at(t)]
}

#[test]
fn the_half_adder_adds_its_inputs_one_gate_delay_later() {
    let Some(r) = run("Modelica.Electrical.Digital.Examples.HalfAdder", "Adder.*") else {
        return;
    };
    // a: '0', then 1 0 1 0 at t = 1 2 3 4; b: '0', then 1 0 at t = 2 4; each gate 0.3 s.
    let a = |t: f64| [1.0, 3.0].iter().any(|&s| t >= s && t < s + 1.0);
    let b = |t: f64| (2.0..4.0).contains(&t);
    let logic = |x: bool| if x { ONE } else { ZERO };
    for k in 0..10 {
        let t = 0.5 + 0.5 * k as f64 + 0.05;
        let (ai, bi) = (a(t - 0.3), b(t - 0.3));
        assert_eq!(at(&r, "Adder.s", t), logic(ai != bi), "s at {t}");
        // The carry too is '0' from 0.3 s (it stayed 'U' when the event iteration after
        // the initialization did not see its input change).
        assert_eq!(at(&r, "Adder.c", t), logic(ai && bi), "c at {t}");
    }
    assert_eq!(at(&r, "Adder.c", 0.1), U);
}

#[test]
fn the_d_register_takes_its_data_at_rising_clock_edges() {
    let Some(r) = run(
        "Modelica.Electrical.Digital.Examples.DFFREG",
        "dFFREG.dataOut*",
    ) else {
        return;
    };
    // reset '1' from 1 to 2 s: '0' after tHL = 5 s, at 6 s. Rising clock edges at 7, 10
    // and 15 s. Bit 1 (data '1' until 12 s, then '0'): '1' from 7 + tLH = 13 s, '0' from
    // 15 + tHL = 20 s. Bit 2 (data 'H', 'X' from 10 s): the '1' taken at 7 s would come
    // out at 13 s, but the 'X' taken at 10 s replaces it first (an inertial delay): 'X'
    // from 10 + 6 = 16 s. At the falling edges the register's loop leaves by `break`.
    let expected = [
        (3.0, U, U),
        (6.5, ZERO, ZERO),
        (12.5, ZERO, ZERO),
        (13.5, ONE, ZERO),
        (16.5, ONE, X),
        (19.5, ONE, X),
        (20.5, ZERO, X),
        (24.5, ZERO, X),
    ];
    for (t, bit1, bit2) in expected {
        assert_eq!(at(&r, "dFFREG.dataOut[1]", t), bit1, "bit 1 at {t}");
        assert_eq!(at(&r, "dFFREG.dataOut[2]", t), bit2, "bit 2 at {t}");
    }
}

#[test]
fn the_counter_counts_the_falling_clock_edges_in_binary() {
    let Some(r) = run("Modelica.Electrical.Digital.Examples.Counter", "Counter.q*") else {
        return;
    };
    // Enable '1' from 1 s; the clock (period 1 s, 50 %) falls at 1.5, 2.5, ...; each JKFF
    // toggles 1 ms after the edge that reaches it. At k + 0.75 s the four bits q[1..4]
    // hold k mod 16 (k edges since enable), over all 100 s. Before the delays of events
    // stopped bounding every step (0.001 s), the clock's instants drifted by rounding and
    // the counter skipped: at 1.75 s it still read 0.
    for k in 1..100 {
        let t = k as f64 + 0.75;
        let count = k % 16;
        for bit in 0..4 {
            let want = if count >> bit & 1 == 1 { ONE } else { ZERO };
            let name = format!("Counter.q[{}]", bit + 1);
            assert_eq!(at(&r, &name, t), want, "{name} at {t} (count {count})");
        }
    }
}
