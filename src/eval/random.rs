//! The C functions of `ModelicaRandom` that `Modelica.Math.Random` calls, run natively by
//! their external names: the xorshift64*, xorshift128+ and xorshift1024* generators of
//! S. Vigna ("An experimental exploration of Marsaglia's xorshift generators, scrambled",
//! 2016; "Further scramblings of Marsaglia's xorshift generators", 2017), as the MSL
//! adapts them to the Modelica external interface: the 64-bit words of the state are
//! pairs of 32-bit Integers (low word first, as on a little-endian machine), and the
//! uniform number is `(int64) x * 2^-64 + 0.5`, in (0, 1]. Each generator is a pure
//! function of its input state, so a run is deterministic.
//!
//! Reads the evaluated input arguments of the external call; produces the output
//! arguments' values. `ModelicaRandom_setInternalState_xorshift1024star` (called by
//! `initializeImpureRandom`, which every `Modelica.Blocks.Noise.GlobalSeed` calls) only
//! checks its state: the hidden state it would fill is read by `impureRandom` alone, and
//! `ModelicaRandom_impureRandom_xorshift1024star` and `ModelicaRandom_automaticGlobalSeed`
//! (time and process id) stay a clear "external function" error, never executed.

use super::Value;
use super::strings::{Args, Returned};

/// The functions run here.
pub(crate) const NATIVE: &[&str] = &[
    "ModelicaRandom_xorshift64star",
    "ModelicaRandom_xorshift128plus",
    "ModelicaRandom_xorshift1024star",
    "ModelicaRandom_convertRealToIntegers",
    "ModelicaRandom_setInternalState_xorshift1024star",
];

/// Whether an `external` clause calls a C function run natively here or in `strings`.
pub(crate) fn runs_natively(ext: &crate::syntax::ast::External) -> bool {
    super::strings::runs_natively(ext)
}

/// 2^-64.
const INV_2_64: f64 = 5.421_010_862_427_522e-20;

/// The uniform number in (0, 1] of a 64-bit output word (D. Doornik's conversion, as
/// `ModelicaRandom_RAND`).
pub fn uniform(x: u64) -> f64 {
    (x as i64) as f64 * INV_2_64 + 0.5
}

/// One step of xorshift64*: the new state and its output word.
pub fn xorshift64star(mut x: u64) -> (u64, u64) {
    x ^= x >> 12;
    x ^= x << 25;
    x ^= x >> 27;
    let out = x.wrapping_mul(2_685_821_657_736_338_717);
    (out, out)
}

/// One step of xorshift128+ on `[s0, s1]`: the new state and its output word.
pub fn xorshift128plus(s: [u64; 2]) -> ([u64; 2], u64) {
    let (mut s1, s0) = (s[0], s[1]);
    s1 ^= s1 << 23;
    let next = (s1 ^ s0 ^ (s1 >> 17) ^ (s0 >> 26)).wrapping_add(s0);
    ([s0, next], next)
}

/// One step of xorshift1024* on the 16 words and the index `p`: the new words, index and
/// output word.
pub fn xorshift1024star(mut s: [u64; 16], p: i64) -> ([u64; 16], i64, u64) {
    let p = (p & 15) as usize;
    let mut s0 = s[p];
    let q = (p + 1) & 15;
    let mut s1 = s[q];
    s1 ^= s1 << 31;
    s1 ^= s1 >> 11;
    s0 ^= s0 >> 30;
    s[q] = s0 ^ s1;
    (s, q as i64, s[q].wrapping_mul(1_181_783_497_276_652_981))
}

/// The 64-bit words of Integers taken as 32-bit pairs, low word first.
pub fn words(ints: &[i64]) -> Vec<u64> {
    ints.chunks(2)
        .map(|pair| {
            let low = u64::from(pair[0] as i32 as u32);
            let high = pair.get(1).map_or(0, |h| u64::from(*h as i32 as u32));
            low | (high << 32)
        })
        .collect()
}

/// The Integers (32-bit pairs, low word first) of 64-bit words.
pub fn integers(words: &[u64]) -> Vec<i64> {
    words
        .iter()
        .flat_map(|w| {
            [
                i64::from(*w as u32 as i32),
                i64::from((w >> 32) as u32 as i32),
            ]
        })
        .collect()
}

/// Runs the C function `name` on the input arguments (the output arguments left out);
/// `None` when it is not one of the functions run here.
pub(crate) fn call(name: &str, args: &[Value]) -> Option<Result<Returned, String>> {
    let a = Args(args);
    let result = match name {
        "ModelicaRandom_xorshift64star" => state_in(&a, 2).map(|s| {
            let (x, out) = xorshift64star(words(&s)[0]);
            generated(integers(&[x]), out)
        }),
        "ModelicaRandom_xorshift128plus" => state_in(&a, 4).map(|s| {
            let w = words(&s);
            let (next, out) = xorshift128plus([w[0], w[1]]);
            generated(integers(&next), out)
        }),
        "ModelicaRandom_xorshift1024star" => state_in(&a, 33).map(|s| {
            let w: [u64; 16] = words(&s[..32]).try_into().unwrap_or([0; 16]);
            let (next, p, out) = xorshift1024star(w, s[32]);
            let mut state = integers(&next);
            state.push(p);
            generated(state, out)
        }),
        "ModelicaRandom_convertRealToIntegers" => a.real(0).map(|d| Returned {
            value: None,
            outputs: vec![int_vector(integers(&[d.to_bits()]))],
        }),
        "ModelicaRandom_setInternalState_xorshift1024star" => set_internal_state(&a),
        _ => return None,
    };
    Some(result)
}

/// The state vector argument 1, of `n` Integers.
fn state_in(a: &Args, n: usize) -> Result<Vec<i64>, String> {
    let state = a.ints(0)?;
    if state.len() < n {
        return Err(format!(
            "the state vector has {} elements; the generator needs {n}",
            state.len()
        ));
    }
    Ok(state)
}

/// The outputs `stateOut` and `result` of a generator call.
fn generated(state: Vec<i64>, out: u64) -> Returned {
    Returned {
        value: None,
        outputs: vec![int_vector(state), Value::Real(uniform(out))],
    }
}

fn int_vector(ints: Vec<i64>) -> Value {
    let elements = ints.into_iter().map(Value::Integer).collect();
    super::value::Array::vector(elements)
        .map(Value::Array)
        .unwrap_or(Value::Integer(0))
}

/// `setInternalState(rngState, size(rngState, 1), id)`: the state is checked as the C
/// function does (at most 33 Integers); nothing here reads the hidden state it would set.
fn set_internal_state(a: &Args) -> Result<Returned, String> {
    let state = a.ints(0)?;
    if state.len() > 33 || a.int(1)? > 33 {
        return Err("the external state vector is too large: it should be 33".to_string());
    }
    Ok(Returned::default())
}
