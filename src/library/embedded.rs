//! The shipped `stdlib/` and `models/` trees, compiled into the binary.
//!
//! Reads nothing at run time: `build.rs` lists the trees' `*.mo` and `package.order` files
//! and `include_str!`s them. Produces the list of (path relative to the crate, text) pairs,
//! sorted by path, `/`-separated.

include!(concat!(env!("OUT_DIR"), "/embedded_library.rs"));

/// The embedded files, e.g. `("models/Examples/package.mo", "within;\npackage Examples ...")`.
pub fn files() -> &'static [(&'static str, &'static str)] {
    FILES
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn the_examples_package_is_embedded_sorted_and_mo_or_order_only() {
        let paths: Vec<&str> = files().iter().map(|(p, _)| *p).collect();
        assert!(paths.contains(&"models/Examples/package.mo"));
        assert!(paths.contains(&"models/Examples/package.order"));
        assert!(paths.contains(&"models/Examples/GasSpringMass.mo"));
        assert!(!paths.iter().any(|p| p.ends_with("README.md")));
        assert!(paths.windows(2).all(|w| w[0] < w[1]), "{paths:?}");
        let (_, text) = files()
            .iter()
            .find(|(p, _)| *p == "models/Examples/GasSpringMass.mo")
            .unwrap();
        assert!(text.contains("model GasSpringMass"));
    }
}
