//! Fuzz target: any text through `Report::parse_source` and the diagnostics renderer.
//! Reads only the input; changes nothing.
#![no_main]

use hydrosim::diagnostics::Report;
use libfuzzer_sys::fuzz_target;

fuzz_target!(|data: &[u8]| {
    let text = String::from_utf8_lossy(data);
    let mut report = Report::new();
    report.parse_source("fuzz.mo", &text);
    let _ = report.render();
});
