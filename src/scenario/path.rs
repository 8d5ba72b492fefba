//! Field paths into a scenario's JSON — `buoy.mass`, `lines[0].length`,
//! `buoy.added_mass[0][1]`, `lines[*].length` for every line — the one
//! grammar that validation messages, the schema, sweeps and the page use.

use serde_json::Value;

/// One step of a path.
#[derive(Clone, Debug, PartialEq, Eq)]
pub enum Key {
    /// A field of an object.
    Name(String),
    /// An element of an array.
    Index(usize),
    /// Every element of an array (`[*]`).
    Every,
}

/// A parsed field path.
#[derive(Clone, Debug, PartialEq, Eq)]
pub struct FieldPath(pub Vec<Key>);

impl FieldPath {
    /// Parses `a.b[2].c` or `a[*].b`; the error names the path.
    pub fn parse(text: &str) -> Result<FieldPath, String> {
        let mut keys = Vec::new();
        for piece in text.split('.') {
            let (name, rest) = piece.split_once('[').unwrap_or((piece, ""));
            if name.is_empty() && (rest.is_empty() || keys.is_empty()) {
                return Err(format!(
                    "{text:?} is not a field path (e.g. lines[0].length)"
                ));
            }
            if !name.is_empty() {
                keys.push(Key::Name(name.to_string()));
            }
            for index in rest.split('[').filter(|s| !s.is_empty()) {
                let index = index
                    .strip_suffix(']')
                    .ok_or_else(|| format!("{text:?}: unclosed ["))?;
                keys.push(match index {
                    "*" => Key::Every,
                    _ => Key::Index(
                        index
                            .parse()
                            .map_err(|_| format!("{text:?}: {index:?} is not an index"))?,
                    ),
                });
            }
        }
        Ok(FieldPath(keys))
    }

    /// Whether this (concrete or `[*]`) path falls under `pattern`, where
    /// `[*]` in the pattern stands for any index.
    pub fn falls_under(&self, pattern: &FieldPath) -> bool {
        self.0.len() == pattern.0.len()
            && self.0.iter().zip(&pattern.0).all(|(k, p)| match (k, p) {
                (Key::Index(_) | Key::Every, Key::Every) => true,
                _ => k == p,
            })
    }

    /// This path's first `pattern.len()` keys with an index replaced by
    /// `[*]` where the pattern has `[*]`, to compare with the pattern's
    /// own first keys.
    pub fn generic(&self, pattern: &FieldPath) -> FieldPath {
        FieldPath(
            self.0
                .iter()
                .zip(&pattern.0)
                .map(|(k, p)| match (k, p) {
                    (Key::Index(_), Key::Every) => Key::Every,
                    _ => k.clone(),
                })
                .collect(),
        )
    }

    /// Every value the path reaches in `root`, with its concrete path
    /// (`[*]` expanded) and the first index taken for a `[*]` (the line).
    pub fn values<'a>(&self, root: &'a Value) -> Vec<(String, Option<usize>, &'a Value)> {
        let mut found = Vec::new();
        collect(root, &self.0, String::new(), None, &mut found);
        found
    }

    /// Sets the number at this path (at every element for `[*]`) in `root`;
    /// a null (an optional number left blank) may be set too. `text` is the
    /// path as the user wrote it, for messages.
    pub fn set_number(&self, root: &mut Value, value: f64, text: &str) -> Result<(), String> {
        // Whole values as integers, so that counts (masses, components) take them.
        let number = if value.fract() == 0.0 && value.abs() < 9.0e15 {
            serde_json::Number::from(value as i64)
        } else {
            serde_json::Number::from_f64(value)
                .ok_or_else(|| format!("{value} is not a finite number"))?
        };
        set(root, &self.0, &Value::Number(number), text)
    }
}

impl std::fmt::Display for FieldPath {
    /// `a.b[2].c`, as parsed.
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        for (i, k) in self.0.iter().enumerate() {
            match k {
                Key::Name(n) if i == 0 => write!(f, "{n}")?,
                Key::Name(n) => write!(f, ".{n}")?,
                Key::Index(j) => write!(f, "[{j}]")?,
                Key::Every => write!(f, "[*]")?,
            }
        }
        Ok(())
    }
}

fn collect<'a>(
    v: &'a Value,
    keys: &[Key],
    path: String,
    line: Option<usize>,
    found: &mut Vec<(String, Option<usize>, &'a Value)>,
) {
    let Some((first, rest)) = keys.split_first() else {
        found.push((path, line, v));
        return;
    };
    match (first, v) {
        (Key::Name(name), Value::Object(map)) => {
            if let Some(child) = map.get(name) {
                let sub = if path.is_empty() {
                    name.clone()
                } else {
                    format!("{path}.{name}")
                };
                collect(child, rest, sub, line, found);
            }
        }
        (Key::Index(i), Value::Array(items)) => {
            if let Some(child) = items.get(*i) {
                collect(child, rest, format!("{path}[{i}]"), line, found);
            }
        }
        (Key::Every, Value::Array(items)) => {
            for (i, child) in items.iter().enumerate() {
                let line = line.or(Some(i));
                collect(child, rest, format!("{path}[{i}]"), line, found);
            }
        }
        _ => {}
    }
}

fn set(v: &mut Value, keys: &[Key], value: &Value, text: &str) -> Result<(), String> {
    let Some((first, rest)) = keys.split_first() else {
        return match v {
            Value::Number(_) | Value::Null => {
                *v = value.clone();
                Ok(())
            }
            _ => Err(format!("{text} is not a number field")),
        };
    };
    match (first, v) {
        (Key::Name(name), Value::Object(map)) => {
            let child = map
                .get_mut(name)
                .ok_or_else(|| format!("{text}: the scenario has no field {name:?}"))?;
            set(child, rest, value, text)
        }
        (Key::Index(i), Value::Array(items)) => {
            let n = items.len();
            let child = items
                .get_mut(*i)
                .ok_or_else(|| format!("{text}: index {i} is past the end ({n} items)"))?;
            set(child, rest, value, text)
        }
        (Key::Every, Value::Array(items)) => items
            .iter_mut()
            .try_for_each(|child| set(child, rest, value, text)),
        _ => Err(format!("{text} does not name a number in the scenario")),
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn parses_names_indices_and_every() {
        let p = FieldPath::parse("buoy.added_mass[0][1]").unwrap();
        assert_eq!(
            p.0,
            vec![
                Key::Name("buoy".into()),
                Key::Name("added_mass".into()),
                Key::Index(0),
                Key::Index(1)
            ]
        );
        let every = FieldPath::parse("lines[*].length").unwrap();
        assert!(FieldPath::parse("lines[3].length")
            .unwrap()
            .falls_under(&every));
        assert!(!FieldPath::parse("lines[3].diameter")
            .unwrap()
            .falls_under(&every));
        for bad in ["", ".a", "a..b", "a[1", "a[x]", "[0]"] {
            assert!(FieldPath::parse(bad).is_err(), "{bad}");
        }
    }

    #[test]
    fn reaches_and_sets_every_element() {
        let mut v = serde_json::json!({"lines": [{"length": 1.0}, {"length": 2.0}]});
        let p = FieldPath::parse("lines[*].length").unwrap();
        let got: Vec<_> = p
            .values(&v)
            .into_iter()
            .map(|(path, line, v)| (path, line, v.as_f64()))
            .collect();
        assert_eq!(
            got,
            vec![
                ("lines[0].length".into(), Some(0), Some(1.0)),
                ("lines[1].length".into(), Some(1), Some(2.0))
            ]
        );
        p.set_number(&mut v, 7.0, "lines[*].length").unwrap();
        assert_eq!(v["lines"][1]["length"], 7);
        let missing = FieldPath::parse("lines[5].length").unwrap();
        let err = missing.set_number(&mut v, 1.0, "lines[5].length");
        assert_eq!(
            err.unwrap_err(),
            "lines[5].length: index 5 is past the end (2 items)"
        );
    }
}
