//! Modelica.Math.Random and Modelica.Blocks.Noise (issue 11): the generators of
//! `ModelicaRandom` run natively (`eval::random`) give the values of the MSL's C code,
//! a constant reached through a renaming import in an inherited declaration sizes an
//! array (`Integer state[generator.nState]` of `PartialNoise`), an external function's
//! outputs are read one by one in a tuple equation, and `getInstanceName()` names the
//! instance.

use hydrosim::eval::random;
use hydrosim::pipeline::SimulateOptions;

#[path = "common/binary.rs"]
mod binary;
#[path = "common/results.rs"]
mod results;
#[path = "common/run.rs"]
mod run;
use binary::hydrosim;
use results::Results;

fn simulate(file: &str, model: &str, stop: f64) -> Results {
    let options = SimulateOptions {
        stop: Some(stop),
        ..SimulateOptions::default()
    };
    run::try_run(&format!("tests/noise/{file}"), Some(model), &options)
        .unwrap_or_else(|e| panic!("{model}: {e}"))
        .results
}

fn at(r: &Results, name: &str, t: f64) -> f64 {
    r.column(name)[r.row_at(t)]
}

// Reference values: the MSL's ModelicaRandom.c (Vigna's algorithms through 32-bit Integer
// pairs, low word first, on a little-endian machine) compiled with gcc and run on the
// states below.

#[test]
fn xorshift64star_gives_the_c_librarys_values() {
    let (x, out) = random::xorshift64star(random::words(&[1, 2])[0]);
    assert_eq!(random::integers(&[x]), [1898718301, -1041382294]);
    assert_eq!(random::uniform(out), 0.2575342903011664);
    let (x, out) = random::xorshift64star(random::words(&[-7, 123456789])[0]);
    assert_eq!(random::integers(&[x]), [-436486438, -1493633135]);
    assert_eq!(random::uniform(out), 0.15223643600437153);
}

#[test]
fn xorshift64star_ten_times_from_seeds_1_2_is_the_initial_state_of_the_msl() {
    // Xorshift64star.initialState(1, 2): ten steps from {localSeed, globalSeed}.
    let mut x = random::words(&[1, 2])[0];
    let mut out = 0;
    for _ in 0..10 {
        (x, out) = random::xorshift64star(x);
    }
    assert_eq!(random::integers(&[x]), [2049721705, -416146649]);
    assert_eq!(random::uniform(out), 0.40310830797004465);
}

#[test]
fn xorshift128plus_and_xorshift1024star_give_the_c_librarys_values() {
    let w = random::words(&[1, 2, 3, 4]);
    let (next, out) = random::xorshift128plus([w[0], w[1]]);
    assert_eq!(random::integers(&next), [3, 4, 8454469, 16777354]);
    assert_eq!(random::uniform(out), 0.5039062821310871);
    let state: Vec<i64> = (1..=32).collect();
    let words: [u64; 16] = random::words(&state).try_into().unwrap();
    let (next, p, out) = random::xorshift1024star(words, 0);
    assert_eq!(p, 1);
    assert_eq!(random::integers(&next[1..2]), [-2135949302, 7]);
    assert_eq!(random::integers(&next[2..]), state[4..]);
    assert_eq!(random::uniform(out), 0.37670097295847393);
}

#[test]
fn uniform_numbers_lie_in_the_half_open_unit_interval() {
    let mut s = [0x9E37_79B9_7F4A_7C15_u64, 42];
    for _ in 0..10_000 {
        let (next, out) = random::xorshift128plus(s);
        let r = random::uniform(out);
        assert!(r > 0.0 && r <= 1.0, "{r}");
        s = next;
    }
}

#[test]
fn an_external_functions_outputs_in_a_tuple_equation() {
    let r = simulate("External.mo", "External.OneDraw", 0.1);
    assert_eq!(r.last("r"), 0.5039062821310871);
    let s: Vec<f64> = (1..=4).map(|i| r.last(&format!("s[{i}]"))).collect();
    assert_eq!(s, [3.0, 4.0, 8454469.0, 16777354.0]);
}

#[test]
fn sampled_draws_follow_the_generators_sequence() {
    let r = simulate("External.mo", "External.Sampled", 0.25);
    assert_eq!(at(&r, "r", 0.05), 0.5039062821310871);
    assert_eq!(at(&r, "r", 0.15), 0.5156251248568117);
    assert_eq!(r.last("r"), 0.7656308515043019);
    assert_eq!(r.last("state[4]"), 1140875820.0);
}

#[test]
fn get_instance_name_is_the_simulated_class_then_the_instance_path() {
    // Flattened: a call of an external String function is not simulated yet (E0501).
    let run = hydrosim(&[
        "flatten",
        "tests/noise/External.mo",
        "--model",
        "External.Vehicle",
    ]);
    assert!(run.ok, "{}", run.stderr);
    assert!(
        run.stdout.contains("n = 'External.len'(\"Vehicle\");"),
        "{}",
        run.stdout
    );
    let inner = "'engine.controller.n' = 'External.len'(\"Vehicle.engine.controller\");";
    assert!(run.stdout.contains(inner), "{}", run.stdout);
}

#[test]
fn a_parameter_bound_to_a_fixed_false_parameter_is_known_after_the_initialization() {
    // `actual = if ... then seed else 0` with `seed(fixed = false)`: E0503 before; the
    // external `automatic()` in the branch not taken is never called (E0501 before); a
    // call with a String literal argument is evaluated when compiling (E0502 before).
    let r = simulate("External.mo", "External.SeedChain", 0.1);
    assert_eq!(r.last("y"), 5.0 + "SeedChain".len() as f64);
    assert_eq!(r.column("y")[0], r.last("y"));
}

#[test]
fn an_imported_package_constant_sizes_an_inherited_array() {
    // `import generator = ...Gen;` in the base class: imports are not inherited (spec
    // 13.2.1), the declaration's names are looked up where it is written.
    let r = simulate("ImportedPackage.mo", "ImportedPackage.Use", 0.1);
    assert_eq!(r.last("m"), 3.0);
    assert_eq!(r.last("state[3]"), 13.0);
    assert_eq!(r.last("total"), 36.0);
}
