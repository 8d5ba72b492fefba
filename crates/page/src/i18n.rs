//! The page's languages. Every user-facing string is written in English
//! where it is made (the page's HTML and script, the schema, the lessons,
//! the captions, the plots, the solver's messages); a language's catalogue
//! (`i18n/<language>.json`, one file per language, English → that language)
//! gives each its translation. An entry is a whole string, or a template
//! whose `{name}` parts stand for what varies: a number (written the
//! language's way), a name, or another string of the catalogue, itself
//! translated.

use std::collections::HashMap;

use serde::Deserialize;

/// The languages the page offers: code, and its own name for itself.
pub const LANGUAGES: [(&str, &str); 2] = [("en", "English"), ("fr", "Français")];

/// The catalogues' files, by language (English needs none).
const FILES: [(&str, &str); 1] = [("fr", include_str!("../../../i18n/fr.json"))];

#[derive(Deserialize)]
#[serde(deny_unknown_fields)]
struct File {
    language: String,
    /// The decimal separator.
    decimal: String,
    strings: HashMap<String, String>,
}

/// One template: its English pieces between the `{…}` parts, and the
/// translation with the parts' names.
struct Template {
    pieces: Vec<String>,
    names: Vec<String>,
    translation: String,
}

/// A language's catalogue.
pub struct Catalogue {
    decimal: String,
    exact: HashMap<String, String>,
    /// Longest literal text first: the most specific template wins.
    templates: Vec<Template>,
}

/// A template's English split at its parts: (pieces, names); a string
/// without parts is one piece.
fn split(template: &str) -> (Vec<String>, Vec<String>) {
    let mut pieces = vec![String::new()];
    let mut names = Vec::new();
    let mut rest = template;
    while let Some(open) = rest.find('{') {
        let Some(close) = rest[open..].find('}') else {
            break;
        };
        pieces.last_mut().expect("a piece").push_str(&rest[..open]);
        names.push(rest[open + 1..open + close].to_string());
        pieces.push(String::new());
        rest = &rest[open + close + 1..];
    }
    pieces.last_mut().expect("a piece").push_str(rest);
    (pieces, names)
}

impl Catalogue {
    /// The catalogue of `language`; None for English and for a language
    /// the page does not have.
    pub fn of(language: &str) -> Option<Catalogue> {
        let (_, text) = FILES.iter().find(|(l, _)| *l == language)?;
        let file: File = serde_json::from_str(text).expect("the catalogue parses");
        debug_assert_eq!(file.language, language);
        let mut exact = HashMap::new();
        let mut templates = Vec::new();
        for (english, translation) in file.strings {
            let (pieces, names) = split(&english);
            if names.is_empty() {
                exact.insert(english, translation);
            } else {
                templates.push(Template {
                    pieces,
                    names,
                    translation,
                });
            }
        }
        templates
            .sort_by_key(|t| std::cmp::Reverse(t.pieces.iter().map(String::len).sum::<usize>()));
        Some(Catalogue {
            decimal: file.decimal,
            exact,
            templates,
        })
    }

    /// The translation of `text` (its surrounding white space kept), or
    /// None when the catalogue has no entry for it.
    /// Runs of white space inside it count as one space (as HTML shows them).
    pub fn translate(&self, text: &str) -> Option<String> {
        let core = text.trim();
        if core.is_empty() {
            return None;
        }
        let start = text.find(core).unwrap_or(0);
        let words = core.split_whitespace().collect::<Vec<_>>().join(" ");
        let found = self.translate_core(&words, 0).or_else(|| {
            // Numbers and units alone: the numbers written the language's way.
            let numbers = self.localise(&words);
            (is_inert(&words) && numbers != words).then_some(numbers)
        })?;
        Some(format!(
            "{}{found}{}",
            &text[..start],
            &text[start + core.len()..]
        ))
    }

    fn translate_core(&self, text: &str, depth: usize) -> Option<String> {
        if let Some(t) = self.exact.get(text) {
            return Some(t.clone());
        }
        if depth > 4 {
            return None;
        }
        for t in &self.templates {
            if let Some(parts) = matches(&t.pieces, text) {
                let mut out = t.translation.clone();
                for (name, value) in t.names.iter().zip(parts) {
                    let value = self.part(value, depth);
                    out = out.replace(&format!("{{{name}}}"), &value);
                }
                return Some(out);
            }
        }
        // Clauses joined by "; " or sentences, each run of them in the catalogue.
        for joint in ["; ", ". "] {
            if text.contains(joint) {
                return self.runs(&text.split(joint).collect::<Vec<_>>(), joint, depth);
            }
        }
        None
    }

    /// `parts` joined by `joint`, translated run by run: the longest run
    /// that is a whole entry of the catalogue (a meaning with clauses of
    /// its own), else the shortest that a template or entry takes (so that
    /// a template's part does not swallow the clauses after it); a part
    /// without words is kept as it is.
    fn runs(&self, parts: &[&str], joint: &str, depth: usize) -> Option<String> {
        let mut out = Vec::new();
        let mut i = 0;
        while i < parts.len() {
            let run = |j: usize| parts[i..j].join(joint);
            let whole = (i + 1..=parts.len())
                .rev()
                .find_map(|j| self.exact.get(&run(j)).map(|t| (j, t.clone())));
            let found = whole.or_else(|| {
                (i + 1..=parts.len())
                    .find_map(|j| self.translate_core(&run(j), depth + 1).map(|t| (j, t)))
            });
            match found {
                Some((j, t)) => {
                    out.push(t);
                    i = j;
                }
                None if is_inert(parts[i]) => {
                    out.push(self.localise(parts[i]));
                    i += 1;
                }
                None => return None,
            }
        }
        Some(out.join(joint))
    }

    /// The numbers in `text` (one without words) written the language's way.
    fn localise(&self, text: &str) -> String {
        let chars: Vec<char> = text.chars().collect();
        let digit = |k: usize| chars.get(k).is_some_and(char::is_ascii_digit);
        let mut out = String::with_capacity(text.len());
        for (k, &c) in chars.iter().enumerate() {
            if c == '.' && k > 0 && digit(k - 1) && digit(k + 1) {
                out.push_str(&self.decimal);
            } else {
                out.push(c);
            }
        }
        out
    }

    /// A template's part: a number written the language's way, a string
    /// of the catalogue translated, anything else (a name, a path) kept.
    fn part(&self, value: &str, depth: usize) -> String {
        self.translate_core(value, depth + 1)
            .unwrap_or_else(|| self.localise(value))
    }

    /// Whether `text` is a translation this catalogue gives (so that it
    /// is not asked for again).
    pub fn is_translation(&self, text: &str) -> bool {
        let core = text.trim();
        self.exact.values().any(|v| v == core)
    }
}

/// The parts of `text` that fill a template's pieces in order, the
/// shortest that fit (every part non-empty); None if it does not fit.
fn matches<'a>(pieces: &[String], text: &'a str) -> Option<Vec<&'a str>> {
    let rest = text.strip_prefix(pieces[0].as_str())?;
    fill(&pieces[1..], rest)
}

fn fill<'a>(pieces: &[String], text: &'a str) -> Option<Vec<&'a str>> {
    let Some((piece, later)) = pieces.split_first() else {
        return text.is_empty().then(Vec::new);
    };
    if later.is_empty() {
        // The last part runs to the piece that ends the text.
        let part = text.strip_suffix(piece.as_str())?;
        return (!part.is_empty()).then(|| vec![part]);
    }
    let mut from = 1;
    while let Some(at) = text.get(from..).and_then(|t| t.find(piece.as_str())) {
        let split = from + at;
        // A part before the last is a value or a name, not a clause of
        // its own ("line {n}: {message}" is not "line {id} has …").
        if text[..split].contains(": ") {
            return None;
        }
        if let Some(mut rest) = fill(later, &text[split + piece.len()..]) {
            rest.insert(0, &text[..split]);
            return Some(rest);
        }
        from = split + 1;
        while !text.is_char_boundary(from) {
            from += 1;
        }
    }
    None
}

/// A number as the page writes one: digits, a sign, a point, an exponent.
pub fn is_number(text: &str) -> bool {
    let t = text.trim_start_matches(['−', '-', '+']);
    !t.is_empty()
        && t.parse::<f64>().is_ok()
        && t.chars()
            .next()
            .is_some_and(|c| c.is_ascii_digit() || c == '.')
}

/// Units and symbols that read the same in every language the page has.
const UNITS: [&str; 23] = [
    "m", "s", "kN", "N", "t", "kg", "mm", "Pa", "rad", "Hz", "fps", "m/s", "m²", "m³", "kg/m",
    "N/m", "N·s/m", "kg·m²", "N·m", "min", "Moorlab", "WebGL2", "WebGPU",
];

/// Whether `text` needs no translation: no word of three letters or
/// more that is not a unit or a name the page keeps.
pub fn is_inert(text: &str) -> bool {
    text.split(|c: char| {
        !(c.is_alphabetic() || c == '/' || c == '²' || c == '³' || c == '·' || c.is_ascii_digit())
    })
    .filter(|w| w.chars().filter(|c| c.is_alphabetic()).count() >= 3)
    .all(|w| UNITS.contains(&w) || w.chars().any(|c| c.is_ascii_digit()))
}

#[cfg(test)]
mod tests {
    use super::*;

    fn fr() -> Catalogue {
        Catalogue::of("fr").unwrap()
    }

    #[test]
    fn a_template_fills_its_parts_numbers_the_language_s_way_and_names_translated() {
        let c = fr();
        assert_eq!(
            c.translate("snap load on east chain: 112 kN, 3.6× the mean")
                .as_deref(),
            Some("choc de tension sur chaîne est : 112 kN, 3,6× la moyenne")
        );
        // A name the catalogue does not have is kept.
        assert_eq!(
            c.translate("Mooring 7 went slack").as_deref(),
            Some("Mooring 7 se détend")
        );
        // White space around is kept; inside, it is one space, as HTML shows it.
        assert_eq!(
            c.translate("\n   Lessons  ").as_deref(),
            Some("\n   Leçons  ")
        );
    }

    #[test]
    fn clauses_and_sentences_are_translated_by_their_longest_known_runs() {
        let c = fr();
        let t = c
            .translate("waves.height = -1: must be > 0 m; buoy.mass = 0: must be > 0 kg")
            .unwrap();
        assert_eq!(
            t,
            "waves.height = -1 : doit être > 0 m; buoy.mass = 0 : doit être > 0 kg"
        );
        assert_eq!(c.translate("12.5 m · 3 s").as_deref(), Some("12,5 m · 3 s"));
        assert_eq!(c.translate("an English sentence nobody wrote down"), None);
    }

    #[test]
    fn every_entry_keeps_its_parts() {
        let file: File = serde_json::from_str(FILES[0].1).unwrap();
        for (english, translation) in &file.strings {
            let (_, names) = split(english);
            for n in &names {
                assert!(
                    translation.contains(&format!("{{{n}}}")),
                    "{english:?}: {translation:?} lacks {{{n}}}"
                );
            }
            let (_, theirs) = split(translation);
            assert_eq!(theirs.len(), names.len(), "{english:?} → {translation:?}");
        }
    }

    #[test]
    fn units_numbers_and_symbols_need_no_translation() {
        assert!(is_inert("12.5 kN"));
        assert!(is_inert("t = 3.0 s"));
        assert!(is_inert("WebGL2"));
        assert!(!is_inert("line 1"));
        assert!(is_number("−3.5") && is_number("1e-3") && !is_number("e3"));
    }
}
