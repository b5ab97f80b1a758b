//! docs/language.md, the table of what hydrosim does with each chapter of the Modelica
//! specification, is kept true in its error-code column: every code the page names exists
//! in the error catalogue, and every instantiation code (E04xx) of the catalogue is named.

use hydrosim::diagnostics::catalogue::CATALOGUE;

fn page() -> String {
    let path = concat!(env!("CARGO_MANIFEST_DIR"), "/docs/language.md");
    std::fs::read_to_string(path).expect("docs/language.md")
}

/// The number of the code `E` + four digits at byte `i` of `text`, if there is one.
fn code_at(text: &str, i: usize) -> Option<u32> {
    let digits = text.get(i + 1..i + 5)?;
    let is_code = text.as_bytes()[i] == b'E' && digits.bytes().all(|b| b.is_ascii_digit());
    if is_code { digits.parse().ok() } else { None }
}

/// Every code `E` + four digits in `text`, with ranges such as `E0101-E0117` expanded.
fn codes_named(text: &str) -> Vec<String> {
    let mut out = Vec::new();
    let mut i = 0;
    while i < text.len() {
        let Some(first) = code_at(text, i) else {
            i += 1;
            continue;
        };
        let range_end = (text.get(i + 5..i + 6) == Some("-"))
            .then(|| code_at(text, i + 6))
            .flatten();
        let last = range_end.unwrap_or(first);
        out.extend((first..=last).map(|c| format!("E{c:04}")));
        i += if range_end.is_some() { 11 } else { 5 };
    }
    out
}

#[test]
fn every_code_the_page_names_is_in_the_catalogue() {
    let known: Vec<&str> = CATALOGUE.iter().map(|e| e.code).collect();
    let named = codes_named(&page());
    assert!(named.len() > 60, "the page names codes: {named:?}");
    let unknown: Vec<&String> = named
        .iter()
        .filter(|c| !known.contains(&c.as_str()))
        .collect();
    assert!(
        unknown.is_empty(),
        "codes not in the catalogue: {unknown:?}"
    );
}

#[test]
fn every_instantiation_code_of_the_catalogue_is_on_the_page() {
    let named = codes_named(&page());
    let missing: Vec<&str> = (CATALOGUE.iter().map(|e| e.code))
        .filter(|c| c.starts_with("E04") && !named.iter().any(|n| n == c))
        .collect();
    assert!(
        missing.is_empty(),
        "E04xx codes not on docs/language.md: {missing:?}"
    );
}

#[test]
fn ranges_are_read_as_every_code_between_their_ends() {
    assert_eq!(
        codes_named("E0318-E0321"),
        ["E0318", "E0319", "E0320", "E0321"]
    );
    assert_eq!(
        codes_named("E0329/E0425 and E0001"),
        ["E0329", "E0425", "E0001"]
    );
}
