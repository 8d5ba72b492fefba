//! Share links: a scenario carried in the page's URL fragment as
//! `#s=<payload>`, the payload being its compact JSON in unpadded base64url.
//! A link is untrusted input from anyone, so [`decode`] checks its length,
//! alphabet and encoding before the scenario's own parsing and validation,
//! and every failure names what was wrong.

use base64::engine::general_purpose::URL_SAFE_NO_PAD;
use base64::Engine;

use super::{Scenario, ScenarioError};

/// Longest payload accepted (characters): 48 KiB, far above any scenario
/// within the limits that a person would share, small enough for every
/// browser's address bar.
pub const MAX_LINK_CHARS: usize = 48 * 1024;

#[derive(Debug, thiserror::Error)]
pub enum ShareError {
    #[error("the link is {0} characters long, more than the limit of {MAX_LINK_CHARS}")]
    TooLong(usize),
    #[error("the link is empty")]
    Empty,
    #[error("the link contains {0:?} at position {1}, a character share links never have")]
    BadCharacter(char, usize),
    #[error("the link is cut short or garbled (not base64url: {0})")]
    Base64(String),
    #[error("the link does not hold text (its bytes are not UTF-8)")]
    NotText,
    #[error(transparent)]
    Scenario(#[from] ScenarioError),
}

/// The payload of a share link for `scenario`.
pub fn encode(scenario: &Scenario) -> String {
    // Through a JSON value, as `Scenario::to_json`: the same text.
    let json = serde_json::to_value(scenario)
        .expect("a scenario always serialises")
        .to_string();
    URL_SAFE_NO_PAD.encode(json)
}

/// The scenario a payload carries, parsed and its numbers checked (the
/// model's checks are [`crate::check`]'s).
pub fn decode(payload: &str) -> Result<Scenario, ShareError> {
    decode_text(payload).and_then(|json| Ok(Scenario::from_json_fields(&json)?))
}

/// The JSON text a payload carries, not yet parsed.
pub fn decode_text(payload: &str) -> Result<String, ShareError> {
    let chars = payload.chars().count();
    if chars > MAX_LINK_CHARS {
        return Err(ShareError::TooLong(chars));
    }
    if payload.is_empty() {
        return Err(ShareError::Empty);
    }
    if let Some((i, c)) = payload
        .chars()
        .enumerate()
        .find(|(_, c)| !(c.is_ascii_alphanumeric() || *c == '-' || *c == '_'))
    {
        return Err(ShareError::BadCharacter(c, i));
    }
    let bytes = URL_SAFE_NO_PAD
        .decode(payload)
        .map_err(|e| ShareError::Base64(e.to_string()))?;
    String::from_utf8(bytes).map_err(|_| ShareError::NotText)
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::scenario::preset;

    #[test]
    fn every_preset_survives_a_round_trip() {
        for name in crate::scenario::preset_names() {
            let s = preset(name).unwrap();
            let link = encode(&s);
            assert!(
                link.len() < MAX_LINK_CHARS / 4,
                "{name}: {} characters",
                link.len()
            );
            assert_eq!(decode(&link).unwrap(), s, "{name}");
        }
    }

    #[test]
    fn hostile_links_are_refused_with_their_reason() {
        let good = encode(&preset("report-test").unwrap());
        let cases: Vec<(String, &str)> = vec![
            (String::new(), "empty"),
            ("a".repeat(MAX_LINK_CHARS + 1), "more than the limit of 49152"),
            (format!("{good}%3C"), "'%' at position"),
            // 4k + 1 characters: no base64 text is that long.
            (good[..good.len() - good.len() % 4 - 3].to_string(), "cut short or garbled"),
            (good[..(good.len() / 2) & !3].to_string(), "not a valid scenario file"),
            (URL_SAFE_NO_PAD.encode([0xff, 0xfe, 0x00]), "not UTF-8"),
            (URL_SAFE_NO_PAD.encode(r#"{"version": 1, "solver": {"duration": -1}}"#), "solver.duration"),
            (URL_SAFE_NO_PAD.encode("[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[["), "not a valid scenario file"),
        ];
        for (link, want) in cases {
            let e = decode(&link).expect_err("refused").to_string();
            assert!(e.contains(want), "{:.60}: {e}", link);
        }
    }
}
