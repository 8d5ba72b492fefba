//! Share links: any text after `#s=` either is refused with a message or
//! decodes to a valid scenario whose own link decodes to it again. The bytes
//! are tried both as the link itself and as the JSON a well-formed link
//! carries, so that the fuzzer reaches the scenario parser through it.
#![no_main]

use base64::engine::general_purpose::URL_SAFE_NO_PAD;
use base64::Engine;
use libfuzzer_sys::fuzz_target;
use moorlab::scenario::share;

fn check(payload: &str) {
    match share::decode(payload) {
        Ok(s) => assert_eq!(share::decode(&share::encode(&s)).expect("its own link decodes"), s),
        Err(e) => assert!(!e.to_string().is_empty()),
    }
}

fuzz_target!(|data: &[u8]| {
    if let Ok(text) = std::str::from_utf8(data) {
        check(text);
    }
    check(&URL_SAFE_NO_PAD.encode(data));
});
