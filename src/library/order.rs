//! The order of a package's members.
//!
//! Reads the text of a `package.order` file (one name a line) and the members found in
//! `package.mo` and in the directory. Produces the members in order: the names the file
//! lists first, as listed; then the rest as given (classes of `package.mo` in the order they
//! are written, then files and directories sorted by name). Also produces the lines that name
//! nothing, or a name listed before.

use crate::syntax::ast::{FileId, Span};

/// One non-blank line of `package.order`: a name and where it is written.
#[derive(Clone, Debug, PartialEq)]
pub(crate) struct OrderEntry {
    pub name: String,
    pub span: Span,
}

/// A problem with one line of `package.order`.
#[derive(Debug, PartialEq)]
pub(crate) enum OrderProblem {
    /// Names no member (and is not one of the `also_known` names, e.g. constants).
    Missing(OrderEntry),
    /// Names a member listed on an earlier line (`Span`).
    Twice(OrderEntry, Span),
}

/// The names of `package.order`: each line trimmed, blank lines skipped.
pub(crate) fn parse_order(text: &str, file: FileId) -> Vec<OrderEntry> {
    let mut entries = Vec::new();
    let mut start = 0;
    for line in text.split_inclusive('\n') {
        let trimmed = line.trim();
        if !trimmed.is_empty() {
            let offset = start + (line.len() - line.trim_start().len());
            entries.push(OrderEntry {
                name: trimmed.to_string(),
                span: Span::new(file, offset, offset + trimmed.len()),
            });
        }
        start += line.len();
    }
    entries
}

/// Puts `members` (name, item) in the order of `listed`, the unlisted ones after them in the
/// order given. A listed name that is neither a member nor in `also_known` is a problem.
pub(crate) fn arrange<T>(
    listed: &[OrderEntry],
    members: Vec<(String, T)>,
    also_known: &[String],
) -> (Vec<(String, T)>, Vec<OrderProblem>) {
    let mut slots: Vec<Option<(String, T)>> = members.into_iter().map(Some).collect();
    let mut ordered = Vec::with_capacity(slots.len());
    let mut problems = Vec::new();
    for (i, entry) in listed.iter().enumerate() {
        if let Some(first) = listed[..i].iter().find(|e| e.name == entry.name) {
            problems.push(OrderProblem::Twice(entry.clone(), first.span));
            continue;
        }
        let slot = slots
            .iter_mut()
            .find(|s| s.as_ref().is_some_and(|(name, _)| *name == entry.name));
        match slot {
            Some(slot) => ordered.extend(slot.take()),
            None if also_known.contains(&entry.name) => {}
            None => problems.push(OrderProblem::Missing(entry.clone())),
        }
    }
    ordered.extend(slots.into_iter().flatten());
    (ordered, problems)
}

#[cfg(test)]
mod tests {
    use super::*;

    fn names<T>(members: &[(String, T)]) -> Vec<&str> {
        members.iter().map(|(n, _)| n.as_str()).collect()
    }

    fn members(names: &[&str]) -> Vec<(String, usize)> {
        names
            .iter()
            .enumerate()
            .map(|(i, n)| (n.to_string(), i))
            .collect()
    }

    #[test]
    fn lines_are_trimmed_blank_lines_skipped_and_spans_point_at_the_name() {
        let text = "A\n\n  B  \r\nC";
        let entries = parse_order(text, 7);
        let got: Vec<(&str, &str)> = entries
            .iter()
            .map(|e| (e.name.as_str(), &text[e.span.range()]))
            .collect();
        assert_eq!(got, [("A", "A"), ("B", "B"), ("C", "C")]);
        assert_eq!(entries[1].span.file, 7);
    }

    #[test]
    fn listed_names_come_first_then_the_rest_in_the_given_order() {
        let listed = parse_order("C\nA\n", 0);
        let (ordered, problems) = arrange(&listed, members(&["A", "B", "C", "D"]), &[]);
        assert_eq!(names(&ordered), ["C", "A", "B", "D"]);
        assert_eq!(ordered[0].1, 2, "items travel with their names");
        assert!(problems.is_empty());
    }

    #[test]
    fn unknown_names_are_missing_unless_known_otherwise_and_repeats_are_reported() {
        let text = "A\nNope\ng\nA\n";
        let listed = parse_order(text, 0);
        let (ordered, problems) = arrange(&listed, members(&["B", "A"]), &["g".to_string()]);
        assert_eq!(names(&ordered), ["A", "B"]);
        assert_eq!(problems.len(), 2);
        let OrderProblem::Missing(missing) = &problems[0] else {
            panic!("{problems:?}");
        };
        assert_eq!(missing.name, "Nope");
        let OrderProblem::Twice(again, first) = &problems[1] else {
            panic!("{problems:?}");
        };
        assert_eq!((again.span.start, first.start), (9, 0));
    }
}
