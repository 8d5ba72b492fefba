//! Scenario files and form drafts: any text given to `Scenario::from_json`
//! either is refused with an error or is a valid scenario that survives a
//! round trip exactly and builds its system, whose forces are finite.
#![no_main]

use libfuzzer_sys::fuzz_target;
use moorlab::physics::System;
use moorlab::Scenario;

fuzz_target!(|data: &[u8]| {
    let Ok(text) = std::str::from_utf8(data) else { return };
    let Ok(scenario) = Scenario::from_json(text) else { return };
    let again = Scenario::from_json(&scenario.to_json()).expect("a valid scenario parses again");
    assert_eq!(again, scenario, "round trip");
    let mut system = System::new(&scenario);
    let guess = moorlab::solve::initial_guess(&system, system.nominal_pose());
    let mut dx = vec![0.0; guess.len()];
    system.derivatives(0.0, &guess, &mut dx);
    assert!(dx.iter().all(|v| v.is_finite()), "finite forces at the first guess");
});
