//! Test helpers: read an ASCII incidence (see [`Incidence::from_ascii_named`]) and return
//! matchings, variable sets and blocks spelled with the matrix's names, so expected results
//! in tests read like the matrices themselves.

use super::incidence::Incidence;
use super::matching::Matching;

/// An ASCII incidence together with its row and column names.
pub struct Named {
    pub inc: Incidence,
    pub vars: Vec<String>,
    pub eqs: Vec<String>,
}

impl Named {
    pub fn parse(text: &str) -> Self {
        let (inc, vars, eqs) = Incidence::from_ascii_named(text);
        Named { inc, vars, eqs }
    }

    /// Variable id by name (panics if unknown: a typo in the test).
    pub fn var(&self, name: &str) -> u32 {
        let i = self.vars.iter().position(|v| v == name);
        i.unwrap_or_else(|| panic!("no variable {name}")) as u32
    }

    pub fn var_name(&self, v: u32) -> &str {
        self.vars.get(v as usize).map_or("?", String::as_str)
    }

    pub fn eq_name(&self, e: u32) -> &str {
        self.eqs.get(e as usize).map_or("?", String::as_str)
    }

    /// `"e0-x e1-y e2-"`: each equation with its matched variable (blank if unmatched).
    pub fn show_matching(&self, m: &Matching) -> String {
        let pairs = m.eq_to_var.iter().enumerate().map(|(e, v)| {
            let var = v.map_or("", |v| self.var_name(v));
            format!("{}-{}", self.eq_name(e as u32), var)
        });
        pairs.collect::<Vec<_>>().join(" ")
    }

    /// Space-separated variable names.
    pub fn show_vars(&self, vars: &[u32]) -> String {
        let names = vars.iter().map(|&v| self.var_name(v));
        names.collect::<Vec<_>>().join(" ")
    }

    /// Space-separated equation names.
    pub fn show_eqs(&self, eqs: &[u32]) -> String {
        let names = eqs.iter().map(|&e| self.eq_name(e));
        names.collect::<Vec<_>>().join(" ")
    }
}

/// Checks the matching is consistent (both directions agree) and uses only incident pairs.
pub fn assert_valid(inc: &Incidence, m: &Matching) {
    for (e, v) in m.eq_to_var.iter().enumerate() {
        if let Some(v) = *v {
            assert!(inc.rows[e].contains(&v), "e{e} matched to absent v{v}");
            assert_eq!(m.var_to_eq[v as usize], Some(e as u32));
        }
    }
    for (v, e) in m.var_to_eq.iter().enumerate() {
        if let Some(e) = *e {
            assert_eq!(m.eq_to_var[e as usize], Some(v as u32));
        }
    }
}

/// Small deterministic pseudo-random generator (64-bit LCG) for generated test systems.
pub struct Lcg(pub u64);

impl Lcg {
    pub fn below(&mut self, n: u32) -> u32 {
        self.0 = self
            .0
            .wrapping_mul(6364136223846793005)
            .wrapping_add(1442695040888963407);
        ((self.0 >> 33) % n as u64) as u32
    }
}

impl Named {
    /// `"[e0: x] [e1 e2: y z]"`: blocks in order, each with its equations and variables.
    pub fn show_blocks(&self, blocks: &[super::blt::Block]) -> String {
        let shown = blocks
            .iter()
            .map(|b| format!("[{}: {}]", self.show_eqs(&b.eqs), self.show_vars(&b.vars)));
        shown.collect::<Vec<_>>().join(" ")
    }
}
