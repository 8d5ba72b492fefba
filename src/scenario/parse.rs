//! Reading a scenario's JSON text, strictly: an object wherever the format
//! has named fields (serde would also take an array of the fields in
//! order, which silently sets them by position), and every error named by
//! its field path, not only by a line and column.

use serde::Deserialize;
use serde_json::Value;

use super::{schema, CurrentPoint, Scenario};

/// Parses a scenario (not yet validated). A leading UTF-8 byte-order mark,
/// as some editors write, is skipped.
pub fn parse(text: &str) -> Result<Scenario, String> {
    let text = text.strip_prefix('\u{feff}').unwrap_or(text);
    // The JSON first, its errors (a number out of range, say) named by path.
    let mut de = serde_json::Deserializer::from_str(text);
    let value: Value = serde_path_to_error::deserialize(&mut de).map_err(|e| {
        let path = e.path().to_string();
        let inner = e.into_inner();
        match named(&path) {
            Some(path) if !inner.is_eof() => format!("{path}: {}", plain_words(&inner)),
            _ => syntax_error(&inner),
        }
    })?;
    de.end().map_err(|e| syntax_error(&e))?;
    from_value(value)
}

/// A scenario from parsed JSON: its shape checked (objects where the format
/// has fields), then its types, each error named by its field path. The
/// one typed reading of a scenario (the sweep's cases use it too), so that
/// the page's module holds one copy of it.
pub fn from_value(mut value: Value) -> Result<Scenario, String> {
    super::line_types::fill_in(&mut value)?;
    if let Some(problem) = shape_problem(&value, &reference(), "") {
        return Err(problem);
    }
    // serde's first error, named by the schema: the field it is at.
    Scenario::deserialize(&value).map_err(|e| {
        let what = plain_words(&e);
        match schema::mismatch(&value) {
            Some(path) if !path.is_empty() => format!("{path}: {what}"),
            _ => what,
        }
    })
}

/// A field path, or None at the top.
fn named(path: &str) -> Option<&str> {
    (!path.is_empty() && path != ".").then_some(path)
}

/// A JSON syntax error, with where it is.
fn syntax_error(e: &serde_json::Error) -> String {
    if e.is_eof() && e.line() == 1 && e.column() == 0 {
        return "the file is empty: a scenario is a JSON object, e.g. {}".into();
    }
    format!("{}", e)
}

/// serde's message in the format's words, keeping its line and column.
fn plain_words(e: &serde_json::Error) -> String {
    let words = e.to_string();
    let mut out = words;
    for (from, to) in [
        ("expected f64", "expected a number"),
        ("expected u32", "expected a whole number"),
        ("expected usize", "expected a whole number"),
        ("expected a string", "expected a string (text in quotes)"),
        ("expected a boolean", "expected true or false"),
        ("invalid type: floating point", "invalid type: the number"),
        ("invalid type: integer", "invalid type: the number"),
    ] {
        out = out.replace(from, to);
    }
    out
}

/// The scenario's shape: the default, with one of every list's element, so
/// that every object of the format appears.
fn reference() -> Value {
    let mut s = Scenario::default();
    s.current.profile.push(CurrentPoint { z: 0.0, speed: 0.0 });
    serde_json::to_value(&s).expect("a scenario always serialises")
}

/// The first place where `value` has an array where `shape` has an object,
/// as a message naming the field path.
fn shape_problem(value: &Value, shape: &Value, path: &str) -> Option<String> {
    match (value, shape) {
        (Value::Array(_), Value::Object(_)) => Some(format!(
            "{}: expected an object ({{ \"field\": value, … }}), found an array: fields are set by name, not by position",
            if path.is_empty() { "the scenario" } else { path }
        )),
        (Value::Object(fields), Value::Object(known)) => fields.iter().find_map(|(k, v)| {
            let sub = if path.is_empty() { k.clone() } else { format!("{path}.{k}") };
            known.get(k).and_then(|s| shape_problem(v, s, &sub))
        }),
        (Value::Array(items), Value::Array(like)) => {
            items.iter().enumerate().find_map(|(i, v)| {
                // A list's elements all have its first's shape; a fixed
                // array's each its own.
                let s = like.get(i).or(like.first())?;
                shape_problem(v, s, &format!("{path}[{i}]"))
            })
        }
        _ => None,
    }
}

#[cfg(test)]
mod tests {
    use super::parse;

    fn refused(text: &str) -> String {
        parse(text).expect_err(text)
    }

    #[test]
    fn arrays_for_objects_are_refused_by_path() {
        assert!(refused("[]").starts_with("the scenario: expected an object"));
        assert!(refused(r#"{"buoy":[0.5,0.5,100]}"#).starts_with("buoy: expected an object"));
        let e = refused(r#"{"lines":[["L",[0,0],[0,0],{},61]]}"#);
        assert!(e.starts_with("lines[0]: expected an object"), "{e}");
        let e = refused(r#"{"lines":[{}, {"anchor_motion": [1, 2]}]}"#);
        assert!(
            e.starts_with("lines[1].anchor_motion: expected an object"),
            "{e}"
        );
    }

    #[test]
    fn type_errors_name_the_field() {
        let e = refused(r#"{"lines":[{"length":"x"}]}"#);
        assert!(
            e.starts_with("lines[0].length: invalid type: string \"x\", expected a number"),
            "{e}"
        );
        let e = refused(r#"{"buoy":{"mass":null}}"#);
        assert!(
            e.starts_with("buoy.mass: invalid type: null, expected a number"),
            "{e}"
        );
        let e = refused(r#"{"solver":{"integrator":"euler"}}"#);
        assert!(
            e.starts_with("solver.integrator: unknown variant `euler`"),
            "{e}"
        );
        assert!(refused("").contains("empty"));
        let e = refused(r#"{"solver":{"duration":1e400}}"#);
        assert!(e.starts_with("solver.duration: number out of range"), "{e}");
        let e = refused(r#"{"solver":{"duration":1"#);
        assert!(e.contains("EOF while parsing"), "{e}");
    }

    #[test]
    fn lengths_options_and_unknown_fields_are_named_too() {
        for (text, start) in [
            (
                r#"{"lines":[{"attachment":[0,1,2]}]}"#,
                "lines[0].attachment: invalid length 3",
            ),
            (
                r#"{"buoy":{"added_mass":[[0,0]]}}"#,
                "buoy.added_mass: invalid length 1",
            ),
            (
                r#"{"lines":[{}, {"damping":{"kind":"viscous"}}]}"#,
                "lines[1].damping.kind: unknown variant `viscous`",
            ),
            (
                r#"{"current":{"profile":[{"z":1,"u":2}]}}"#,
                "current.profile: unknown field `u`",
            ),
            (
                r#"{"buoy":{"position":{"x":"far"}}}"#,
                "buoy.position.x: invalid type: string \"far\"",
            ),
            (
                r#"{"waves":{"seed":-1}}"#,
                "waves.seed: invalid value: integer `-1`",
            ),
            (
                r#"{"solver":{"offset":[0,0,true]}}"#,
                "solver.offset[2]: invalid type: boolean",
            ),
        ] {
            let e = refused(text);
            assert!(e.starts_with(start), "{text}: {e}");
        }
    }

    #[test]
    fn a_byte_order_mark_is_skipped() {
        assert!(parse("\u{feff}{}").is_ok());
    }
}
