//! Mutations of Modelica text for the no-panic tests and the bounded fuzzer
//! (`examples/fuzz.rs`): token insertions, deletions, duplications, truncations, single
//! characters, and number/operator swaps that keep a model parsing so that its values reach
//! the solver. Deterministic for a seed. Reads the corpus files; writes nothing.

use std::path::PathBuf;

/// Tokens worth inserting: the ones whose absence or surplus breaks a parser.
pub const INSERTS: &[&str] = &[
    ";",
    "end",
    "(",
    ")",
    "[",
    "]",
    "{",
    "}",
    "\"",
    "'",
    "/*",
    "*/",
    "//",
    "model",
    "=",
    ":=",
    "^",
    "-",
    ",",
    ".",
    ":",
    "if",
    "then",
    "for",
    "loop",
    "equation",
    "algorithm",
    "annotation(",
    "end if;",
    "connect(",
    "der(",
    "1e",
    ".5",
    "'q",
    "\\",
    "Δ",
    "\u{FEFF}",
    "\n",
    "within;",
    "break",
    "final",
];

/// xorshift64*: deterministic, so a failure reproduces.
pub struct Rng(pub u64);

impl Rng {
    pub fn next(&mut self) -> u64 {
        self.0 ^= self.0 >> 12;
        self.0 ^= self.0 << 25;
        self.0 ^= self.0 >> 27;
        self.0.wrapping_mul(0x2545_F491_4F6C_DD1D)
    }

    pub fn below(&mut self, n: usize) -> usize {
        (self.next() % n.max(1) as u64) as usize
    }
}

pub fn corpus() -> Vec<PathBuf> {
    let mut files = Vec::new();
    // Absolute: the fuzzers run with a scratch directory as the working directory.
    let root = PathBuf::from(env!("CARGO_MANIFEST_DIR"));
    let mut dirs = vec![root.join("tests"), root.join("models"), root.join("stdlib")];
    while let Some(dir) = dirs.pop() {
        let Ok(entries) = std::fs::read_dir(&dir) else {
            continue;
        };
        for entry in entries {
            let path = entry.unwrap().path();
            if path.is_dir() {
                dirs.push(path);
            } else if path.extension().is_some_and(|e| e == "mo") {
                files.push(path);
            }
        }
    }
    files.sort();
    files
}

/// A char boundary of `text` chosen at random.
pub fn boundary(text: &str, rng: &mut Rng) -> usize {
    let mut i = rng.below(text.len() + 1);
    while !text.is_char_boundary(i) {
        i -= 1;
    }
    i
}

pub fn mutate(text: &str, rng: &mut Rng) -> String {
    let a = boundary(text, rng);
    let b = boundary(text, rng);
    let (lo, hi) = (a.min(b), a.max(b));
    let mut hi = hi.min(lo + 40);
    while !text.is_char_boundary(hi) {
        hi += 1;
    }
    match rng.below(6) {
        0 => format!("{}{}", &text[..lo], &text[hi..]),
        1 => format!(
            "{}{}{}",
            &text[..lo],
            INSERTS[rng.below(INSERTS.len())],
            &text[lo..]
        ),
        2 => format!("{}{}{}", &text[..hi], &text[lo..hi], &text[hi..]),
        3 => text[..lo].to_string(),
        4 => format!(
            "{}{}{}",
            &text[..lo],
            INSERTS[rng.below(INSERTS.len())],
            &text[hi..]
        ),
        _ => {
            let c = char::from(32 + rng.below(95) as u8);
            format!("{}{c}{}", &text[..lo], &text[hi..])
        }
    }
}

/// Values that stress a simulation: zero, signs, extremes.
pub const NUMBERS: &[&str] = &[
    "0", "-1", "1e300", "1e-300", "0.5", "-0.0", "1e9", "2", "-1e-9",
];
pub const OPERATORS: &[&str] = &["+", "-", "*", "/", "^"];

/// Replaces one number literal or one arithmetic operator: the model still parses, and
/// mostly still flattens, so the numbers reach the solver.
pub fn mutate_values(text: &str, rng: &mut Rng) -> String {
    let spots: Vec<(usize, usize)> = value_spots(text);
    if spots.is_empty() {
        return text.to_string();
    }
    let (lo, hi) = spots[rng.below(spots.len())];
    let pool = if text[lo..hi].starts_with(|c: char| c.is_ascii_digit()) {
        NUMBERS
    } else {
        OPERATORS
    };
    format!(
        "{}{}{}",
        &text[..lo],
        pool[rng.below(pool.len())],
        &text[hi..]
    )
}

/// Byte ranges of number literals and of `+ - * / ^` in `text`.
pub fn value_spots(text: &str) -> Vec<(usize, usize)> {
    let bytes = text.as_bytes();
    let mut spots = Vec::new();
    let mut i = 0;
    while i < bytes.len() {
        let c = bytes[i];
        let after_name = i > 0 && (bytes[i - 1].is_ascii_alphanumeric() || bytes[i - 1] == b'_');
        if c.is_ascii_digit() && !after_name {
            let start = i;
            while i < bytes.len() && (bytes[i].is_ascii_alphanumeric() || bytes[i] == b'.') {
                i += 1;
            }
            spots.push((start, i));
            continue;
        }
        if b"+-*/^".contains(&c) && bytes.get(i + 1).is_none_or(|n| !b"/*".contains(n)) {
            spots.push((i, i + 1));
        }
        i += 1;
    }
    spots
}
