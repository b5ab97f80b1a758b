//! Choosing result columns by glob patterns (`--vars 'vol.*,p[*]'`). Reads names only.

/// Whether `name` matches `pattern`, where `*` matches any run of characters (also none)
/// and `?` any one character; everything else matches itself (so `p[3]` is literal).
pub fn matches_glob(pattern: &str, name: &str) -> bool {
    let (p, n): (Vec<char>, Vec<char>) = (pattern.chars().collect(), name.chars().collect());
    let (mut i, mut j) = (0, 0);
    let mut star: Option<(usize, usize)> = None;
    while j < n.len() {
        if i < p.len() && (p[i] == '?' || p[i] == n[j]) {
            i += 1;
            j += 1;
        } else if i < p.len() && p[i] == '*' {
            star = Some((i, j));
            i += 1;
        } else if let Some((si, sj)) = star {
            i = si + 1;
            j = sj + 1;
            star = Some((si, sj + 1));
        } else {
            return false;
        }
    }
    p[i..].iter().all(|c| *c == '*')
}

/// The indices of the names any pattern matches, in the names' order; all names when there
/// are no patterns. Patterns that match nothing are returned as the second value.
pub fn select_columns(names: &[String], patterns: &[String]) -> (Vec<usize>, Vec<String>) {
    if patterns.is_empty() {
        return ((0..names.len()).collect(), Vec::new());
    }
    let selected = (0..names.len())
        .filter(|i| patterns.iter().any(|p| matches_glob(p, &names[*i])))
        .collect();
    let unmatched = patterns
        .iter()
        .filter(|p| !names.iter().any(|n| matches_glob(p, n)))
        .cloned()
        .collect();
    (selected, unmatched)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn globs() {
        assert!(matches_glob("vol.*", "vol.port.p"));
        assert!(matches_glob("*.p", "vol.port.p"));
        assert!(!matches_glob("*.p", "vol.port.q"));
        assert!(matches_glob("p[3]", "p[3]"));
        assert!(matches_glob("p[?]", "p[3]"));
        assert!(!matches_glob("p[?]", "p[13]"));
        assert!(matches_glob("*", ""));
        assert!(matches_glob("a*b*c", "aXXbYc"));
    }

    #[test]
    fn selection_keeps_name_order_and_reports_unmatched() {
        let names: Vec<String> = ["x", "v", "p_A"].iter().map(|s| s.to_string()).collect();
        let (sel, unmatched) = select_columns(&names, &["p*".into(), "x".into(), "zz".into()]);
        assert_eq!(sel, vec![0, 2]);
        assert_eq!(unmatched, vec!["zz".to_string()]);
    }
}
