//! MoorDyn v2 files: any text read onto a preset either is refused with a
//! message or gives a valid scenario that survives a round trip through an
//! export and an import.
#![no_main]

use libfuzzer_sys::fuzz_target;
use moorlab::moordyn::{export, import};
use moorlab::scenario::preset;

fuzz_target!(|data: &[u8]| {
    let Ok(text) = std::str::from_utf8(data) else { return };
    let base = preset("report-test").expect("preset exists");
    match import(text, &base, [10.0, 50.0]) {
        Ok((s, _)) => {
            assert!(s.validate().is_ok());
            let again = export(&s, [10.0, 50.0, 0.0]);
            let (back, _) = import(&again, &s, [10.0, 50.0]).expect("an exported file imports");
            assert_eq!(back.lines.len(), s.lines.len());
        }
        Err(e) => assert!(!e.to_string().is_empty()),
    }
});
