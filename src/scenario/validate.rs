//! Scenario validation by its numbers: every problem at once, each with its
//! field path, value and limit, e.g. `lines[1].length = -5: must be > 0 m`.

use std::fmt;

use serde_json::Value;

use super::path::FieldPath;
use super::schema::{self, Kind, Limit};
use super::{Buoy, CurrentKind, Scenario, WaveKind};

/// Largest number of mooring lines.
pub const MAX_LINES: usize = 16;
/// Largest number of lumped masses on one line.
pub const MAX_MASSES_PER_LINE: usize = 4000;
/// The least buoy mass (kg) and moment of inertia (kg·m²): numbers, not
/// physics, so that no inverse or determinant of them overflows.
pub const MIN_BODY_INERTIA: f64 = 1e-100;
/// The heaviest buoy (kg).
pub const MAX_BUOY_MASS: f64 = 1e10;
/// Largest number of lumped masses over all lines.
pub const MAX_TOTAL_MASSES: usize = 8000;
/// The closest relative tolerance a step's axial forces can be held to
/// (`solver.tension_rtol`). A stiff segment's force is its stiffness times
/// a stretch thousands of times smaller than its length, which loses
/// digits to rounding: held to 1e-9, `slack-chain` under Dormand–Prince
/// could not step past a snap at 114.7 s (the step fell to 1e-10 s); held
/// to 1e-7 it runs.
pub const MIN_TENSION_RTOL: f64 = 1e-7;
/// Largest simulated duration (s).
pub const MAX_DURATION: f64 = 86_400.0;
/// Points in one tension–strain table (MoorDyn takes 30).
pub const MAX_TABLE_POINTS: usize = 100;
/// Most components of an irregular sea.
pub const MAX_WAVE_COMPONENTS: usize = 500;
/// Largest seed: integers beyond 2^53 are not exact in JavaScript.
pub const MAX_SEED: u64 = (1 << 53) - 1;
/// Largest number of recorded output times.
pub const MAX_OUTPUTS: f64 = 1.0e6;
/// Largest number of numbers recorded over a run (outputs × numbers per
/// output: every point's position and every segment's tension, as f32, plus
/// a dozen f64 series per line): about 200 MB, so that the page stays well
/// inside its memory.
pub const MAX_RECORDED: f64 = 2.5e7;

/// One thing wrong with a scenario.
#[derive(Clone, Debug, PartialEq, serde::Serialize)]
pub struct Problem {
    /// Field path, e.g. `lines[1].length`.
    pub path: String,
    /// The offending value as written.
    pub value: String,
    /// What it must be, with its unit.
    pub message: String,
}

impl fmt::Display for Problem {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        write!(f, "{} = {}: {}", self.path, self.value, self.message)
    }
}

/// Every problem found in a scenario.
#[derive(Clone, Debug, PartialEq, Default)]
pub struct Problems(pub Vec<Problem>);

impl fmt::Display for Problems {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        for (i, p) in self.0.iter().enumerate() {
            if i > 0 {
                writeln!(f)?;
            }
            write!(f, "{p}")?;
        }
        Ok(())
    }
}

impl std::error::Error for Problems {}

struct Checker {
    problems: Vec<Problem>,
}

/// A number as the user would write it: plain, or in exponent form when
/// far from 1 (5e-324, not 324 digits) — for messages and tables alike.
pub fn number_text(v: f64) -> String {
    if v.is_nan() {
        "NaN".into()
    } else if v != 0.0 && v.is_finite() && !(1e-6..1e15).contains(&v.abs()) {
        format!("{v:e}")
    } else {
        format!("{v}")
    }
}

impl Checker {
    fn push(
        &mut self,
        path: impl Into<String>,
        value: impl Into<String>,
        message: impl Into<String>,
    ) {
        self.problems.push(Problem {
            path: path.into(),
            value: value.into(),
            message: message.into(),
        });
    }

    fn finite(&mut self, path: &str, v: f64, unit: &str) -> bool {
        if v.is_finite() {
            true
        } else {
            self.push(
                path,
                number_text(v),
                format!("must be a finite number{}", unit_suffix(unit)),
            );
            false
        }
    }

    /// `lo < v <= hi` (`lo_open`) or `lo <= v <= hi`.
    fn range(&mut self, path: &str, v: f64, lo: f64, lo_open: bool, hi: f64, unit: &str) {
        if !self.finite(path, v, unit) {
            return;
        }
        let u = unit_suffix(unit);
        let below = if lo_open { v <= lo } else { v < lo };
        if below {
            let op = if lo_open { ">" } else { ">=" };
            self.push(
                path,
                number_text(v),
                format!("must be {op} {}{u}", number_text(lo)),
            );
        } else if v > hi {
            self.push(
                path,
                number_text(v),
                format!("must be <= {}{u}", number_text(hi)),
            );
        }
    }

    /// Within `min` and `max` (the lower limit given as a value).
    fn number(&mut self, path: &str, v: f64, min: Bound, max: Bound, unit: &str) {
        if !self.finite(path, v, unit) {
            return;
        }
        let u = unit_suffix(unit);
        let limit = |b: Bound| match b.field {
            Some(field) => format!("{}{u} ({field})", number_text(b.value)),
            None => format!("{}{u}", number_text(b.value)),
        };
        let below = if min.strict {
            v <= min.value
        } else {
            v < min.value
        };
        let above = if max.strict {
            v >= max.value
        } else {
            v > max.value
        };
        if below && min.value.is_finite() {
            let op = if min.strict { ">" } else { ">=" };
            self.push(path, number_text(v), format!("must be {op} {}", limit(min)));
        } else if above && max.value.is_finite() {
            let op = if max.strict { "<" } else { "<=" };
            self.push(path, number_text(v), format!("must be {op} {}", limit(max)));
        }
    }
}

fn unit_suffix(unit: &str) -> String {
    if unit.is_empty() {
        String::new()
    } else {
        format!(" {unit}")
    }
}

/// Every problem of `s`'s numbers; with `records`, also what a run would
/// record beyond its limits (statics record nothing). What only the model
/// can say is `crate::check`'s.
pub(super) fn fields(s: &Scenario, records: bool) -> Result<(), Problems> {
    let mut c = Checker {
        problems: Vec::new(),
    };
    let root = serde_json::to_value(s).expect("a scenario always serialises");
    check_fields(&mut c, &root);
    optional_numbers_are_finite(&mut c, s);

    let w = &s.waves;
    if w.kind == WaveKind::Stokes2 {
        match (w.period, w.wavelength) {
            (Some(_), Some(_)) => c.push(
                "waves.wavelength",
                "given with waves.period",
                "give the period or the wavelength, not both",
            ),
            (None, None) => c.push(
                "waves.period",
                "null",
                "a regular wave needs a period (s) or a wavelength (m)",
            ),
            _ => {}
        }
    }
    if s.current.kind == CurrentKind::Profile {
        current_profile(&mut c, &s.current.profile);
    }
    for (i, l) in s.lines.iter().enumerate() {
        tension_strain(
            &mut c,
            &format!("lines[{i}].tension_strain"),
            &l.tension_strain,
        );
        for (j, sec) in l.sections.iter().enumerate() {
            let path = format!("lines[{i}].sections[{j}].tension_strain");
            tension_strain(&mut c, &path, &sec.tension_strain);
        }
    }
    added_mass_is_physical(&mut c, &s.buoy);
    sway_roll_coupling_is_physical(&mut c, &s.buoy);
    line_counts(&mut c, s);
    for (i, l) in s.lines.iter().enumerate() {
        // The seabed is z = 0: every point of the far end's motion on or above it.
        let reach = l.anchor_motion.amplitude[1].abs();
        if l.anchor[1] >= 0.0 && l.anchor[1] < reach {
            c.push(
                format!("lines[{i}].anchor_motion.amplitude[1]"),
                number_text(l.anchor_motion.amplitude[1]),
                format!(
                    "the far end would move {:.3} m below the seabed: at most anchor[1] = {} m",
                    reach - l.anchor[1],
                    number_text(l.anchor[1])
                ),
            );
        }
    }
    attachments_on_the_hull(&mut c, s);
    line_types_with_diameters(&mut c, s);
    explicit_steps_resolve_the_heave(&mut c, s);
    if records {
        recorded_outputs(&mut c, s);
    }
    if c.problems.is_empty() {
        Ok(())
    } else {
        Err(Problems(c.problems))
    }
}

/// Every field of the schema that matters here, against its range.
fn check_fields(c: &mut Checker, root: &Value) {
    for f in schema::FIELDS {
        let path = FieldPath::parse(f.path).expect("schema paths parse");
        for (concrete, line, v) in path.values(root) {
            if !f.when.holds(root, line) || (v.is_null() && f.null.is_some()) {
                continue;
            }
            match f.kind {
                // A number that serialised as null was not finite.
                Kind::Number { min, max } => {
                    let (Some(min), Some(max)) = (bound(root, min), bound(root, max)) else {
                        continue;
                    };
                    c.number(&concrete, v.as_f64().unwrap_or(f64::NAN), min, max, f.unit);
                }
                Kind::Integer { min, max } => {
                    let n = v.as_u64();
                    if !n.is_some_and(|n| (min..=max).contains(&n)) {
                        let value = n.map_or_else(|| v.to_string(), |n| n.to_string());
                        let message = if min == max {
                            format!("must be {min}")
                        } else {
                            format!("must be between {min} and {max}")
                        };
                        c.push(concrete, value, message);
                    }
                }
                // An enum's options are serde's to check; a name's here.
                Kind::Choice { options } => {
                    if let Some(t) = v.as_str().filter(|t| !options.iter().any(|o| o.0 == *t)) {
                        let names: Vec<_> = options.iter().map(|o| o.0).collect();
                        c.push(
                            concrete,
                            format!("{t:?}"),
                            format!("must be one of {}", names.join(", ")),
                        );
                    }
                }
                Kind::Text | Kind::Profile | Kind::TensionStrain => {}
            }
        }
    }
}

/// A limit of a number as validation applies it.
#[derive(Clone, Copy)]
struct Bound {
    value: f64,
    /// The value may not equal it.
    strict: bool,
    /// The field whose value it is.
    field: Option<&'static str>,
}

/// A schema limit in numbers (infinite for none); `None` while the field
/// it refers to is itself not a finite number (reported on its own).
fn bound(root: &Value, limit: Limit) -> Option<Bound> {
    let at = |value| Bound {
        value,
        strict: false,
        field: None,
    };
    Some(match limit {
        // No limit: NaN compares false, and is skipped.
        Limit::None => at(f64::NAN),
        Limit::At(v) => at(v),
        Limit::Beyond(v) => Bound {
            strict: true,
            ..at(v)
        },
        Limit::Field(other) => {
            let v = FieldPath::parse(other)
                .ok()?
                .values(root)
                .first()?
                .2
                .as_f64()?;
            Bound {
                field: Some(other),
                ..at(v)
            }
        }
    })
}

/// Optional numbers, when given, are finite (serialised, a non-finite
/// number reads as null: as if not given).
fn optional_numbers_are_finite(c: &mut Checker, s: &Scenario) {
    let b = &s.buoy;
    let mut given = vec![
        ("waves.period".to_string(), s.waves.period),
        ("waves.wavelength".into(), s.waves.wavelength),
        ("buoy.inertia".into(), b.inertia),
        ("buoy.gk".into(), b.gk),
        ("buoy.metacentric_height".into(), b.metacentric_height),
        ("buoy.position.z".into(), b.position.z),
    ];
    for (i, l) in s.lines.iter().enumerate() {
        given.push((format!("lines[{i}].breaking_load"), l.breaking_load));
        given.push((format!("lines[{i}].break_time"), l.break_time));
    }
    for (path, v) in given {
        if let Some(v) = v.filter(|v| !v.is_finite()) {
            let unit = schema::field_of(&path).map_or("", |f| f.unit);
            c.finite(&path, v, unit);
        }
    }
}

fn current_profile(c: &mut Checker, profile: &[super::CurrentPoint]) {
    if profile.is_empty() {
        c.push(
            "current.profile",
            "[]",
            "a current profile needs at least one point",
        );
    }
    let mut last = f64::NEG_INFINITY;
    for (i, p) in profile.iter().enumerate() {
        let path = format!("current.profile[{i}]");
        c.range(&format!("{path}.speed"), p.speed, -10.0, false, 10.0, "m/s");
        if c.finite(&format!("{path}.z"), p.z, "m") && p.z <= last {
            c.push(
                format!("{path}.z"),
                number_text(p.z),
                format!("heights must increase: must be > {} m", number_text(last)),
            );
        }
        last = last.max(p.z);
    }
}

/// A tension–strain table, when given, rises strictly from (0, 0): a slack
/// rope carries nothing and each strain has one tension.
fn tension_strain(c: &mut Checker, path: &str, table: &Option<Vec<super::StrainPoint>>) {
    let Some(points) = table else { return };
    if !(2..=MAX_TABLE_POINTS).contains(&points.len()) {
        c.push(
            path,
            format!("{} points", points.len()),
            format!("a tension–strain table needs 2 to {MAX_TABLE_POINTS} points"),
        );
        return;
    }
    let mut last = (f64::NEG_INFINITY, f64::NEG_INFINITY);
    for (k, p) in points.iter().enumerate() {
        let at = format!("{path}[{k}]");
        let strain_ok = c.finite(&format!("{at}.strain"), p.strain, "");
        let tension_ok = c.finite(&format!("{at}.tension"), p.tension, "N");
        if !(strain_ok && tension_ok) {
            return;
        }
        if k == 0 && (p.strain != 0.0 || p.tension != 0.0) {
            c.push(
                at,
                format!("{}:{}", number_text(p.strain), number_text(p.tension)),
                "the table starts at 0:0 (a rope at zero strain carries no tension)",
            );
            return;
        }
        c.range(&format!("{at}.strain"), p.strain, 0.0, false, 1.0, "");
        c.range(&format!("{at}.tension"), p.tension, 0.0, false, 1e10, "N");
        if k > 0 && (p.strain <= last.0 || p.tension <= last.1) {
            c.push(
                at,
                format!("{}:{}", number_text(p.strain), number_text(p.tension)),
                format!(
                    "strain and tension must both rise past the point before, {}:{} N",
                    number_text(last.0),
                    number_text(last.1)
                ),
            );
            return;
        }
        last = (p.strain, p.tension);
    }
}

fn line_counts(c: &mut Checker, s: &Scenario) {
    if s.lines.is_empty() {
        c.push("lines", "[]", "at least one mooring line is needed");
    }
    if s.lines.len() > MAX_LINES {
        c.push(
            "lines",
            format!("{} lines", s.lines.len()),
            format!("at most {MAX_LINES} lines"),
        );
    }
    for (i, l) in s.lines.iter().enumerate() {
        let n = l.total_masses();
        if !l.sections.is_empty() && n > MAX_MASSES_PER_LINE {
            c.push(
                format!("lines[{i}].sections"),
                format!("{n} lumped masses on the line"),
                format!("at most {MAX_MASSES_PER_LINE} on one line, every section's and joint's together"),
            );
        }
        let length = l.total_length();
        for (j, p) in l.points.iter().enumerate() {
            if p.at.is_finite() && (p.at <= 0.0 || p.at >= length) {
                c.push(
                    format!("lines[{i}].points[{j}].at"),
                    number_text(p.at),
                    format!(
                        "must lie strictly between the anchor (0 m) and the fairlead ({} m along the line)",
                        number_text(length)
                    ),
                );
            }
        }
    }
    let total: usize = s.lines.iter().map(|l| l.total_masses()).sum();
    if total > MAX_TOTAL_MASSES {
        c.push(
            "lines",
            format!("{total} lumped masses in all"),
            format!("at most {MAX_TOTAL_MASSES} lumped masses over all lines"),
        );
    }
}

/// The shortest heave period Dormand–Prince is asked to step (s): a
/// lighter buoy takes it millions of steps a simulated second, or none.
const SHORTEST_EXPLICIT_HEAVE: f64 = 1e-3;

/// A free buoy so light that it heaves faster than Dormand–Prince can
/// step (in "auto" too, which starts with it) is refused, with the mass
/// that would do and the integrator that steps it: period
/// 2π √((M0 + Azz) / ρ g A_wp).
fn explicit_steps_resolve_the_heave(c: &mut Checker, s: &Scenario) {
    let b = &s.buoy;
    let free = b.motion.kind == super::MotionKind::Free;
    if !free || s.solver.integrator == super::IntegratorKind::Rosenbrock {
        return;
    }
    let env = &s.environment;
    let stiffness =
        env.water_density * env.gravity * std::f64::consts::PI * b.diameter * b.diameter / 4.0;
    let added = b.added_mass[1][1].unwrap_or(0.0).max(0.0);
    let period = std::f64::consts::TAU * ((b.mass + added) / stiffness).sqrt();
    if stiffness > 0.0 && period < SHORTEST_EXPLICIT_HEAVE {
        let least = stiffness * (SHORTEST_EXPLICIT_HEAVE / std::f64::consts::TAU).powi(2) - added;
        c.push(
            "buoy.mass",
            number_text(b.mass),
            format!(
                "so light a buoy heaves with a period of {period:.3e} s, shorter than Dormand–Prince (solver.integrator \"auto\" or \"dopri5\") can step ({SHORTEST_EXPLICIT_HEAVE} s): give at least {:.3} kg, or use solver.integrator = \"rosenbrock\"",
                least.max(0.0)
            ),
        );
    }
}

/// A line type is named with the nominal diameter it is ordered by, and
/// a nominal diameter only with a line type.
fn line_types_with_diameters(c: &mut Checker, s: &Scenario) {
    for (i, l) in s.lines.iter().enumerate() {
        let sections = l.sections.iter().enumerate();
        let named = std::iter::once((format!("lines[{i}]"), &l.line_type, l.nominal_diameter))
            .chain(sections.map(|(j, s)| {
                (
                    format!("lines[{i}].sections[{j}]"),
                    &s.line_type,
                    s.nominal_diameter,
                )
            }));
        for (path, line_type, d) in named {
            match (line_type, d) {
                (Some(t), None) => c.push(
                    format!("{path}.nominal_diameter"),
                    "null",
                    format!("line_type {t:?} needs the nominal diameter it is ordered by (m)"),
                ),
                (None, Some(d)) => c.push(
                    format!("{path}.nominal_diameter"),
                    number_text(d),
                    "given without a line_type",
                ),
                _ => {}
            }
        }
    }
}

/// A fairlead lies on the hull, or on a bracket no longer than the hull's
/// largest dimension: further off it is a typing error (or a MoorDyn
/// file's global point read against another buoy), not a buoy.
fn attachments_on_the_hull(c: &mut Checker, s: &Scenario) {
    let b = &s.buoy;
    let gk = b.gk.unwrap_or(0.5 * b.height);
    let reach = b.diameter.max(b.height);
    for (i, l) in s.lines.iter().enumerate() {
        let [p1, p2] = l.attachment;
        let across = (p1.abs() - 0.5 * b.diameter).max(0.0);
        let along = (-gk - p2).max(p2 - (b.height - gk)).max(0.0);
        let off = across.hypot(along);
        if off > reach {
            c.push(
                format!("lines[{i}].attachment"),
                format!("[{}, {}]", number_text(p1), number_text(p2)),
                format!(
                    "the fairlead lies {off:.3} m outside the buoy's hull (a {} m × {} m cylinder with G {} m above its base): at most {} m, the hull's largest dimension. Attachments are in the body frame, from G",
                    number_text(b.diameter),
                    number_text(b.height),
                    number_text(gk),
                    number_text(reach)
                ),
            );
        }
    }
}

/// What a run would record must fit in memory.
fn recorded_outputs(c: &mut Checker, s: &Scenario) {
    let sv = &s.solver;
    if !(sv.duration.is_finite() && sv.output_interval.is_finite() && sv.output_interval > 0.0) {
        return;
    }
    let n = sv.duration / sv.output_interval;
    let per_output: usize = 4 + s
        .lines
        .iter()
        .map(|l| 3 * l.total_masses().min(MAX_MASSES_PER_LINE) + 5 + 24)
        .sum::<usize>();
    let recorded = (n + 1.0) * per_output as f64;
    if n > MAX_OUTPUTS {
        c.push(
            "solver.output_interval",
            number_text(sv.output_interval),
            format!("gives {n:.0} outputs over the duration: at most {MAX_OUTPUTS:.0}"),
        );
    } else if recorded > MAX_RECORDED {
        c.push(
            "solver.output_interval",
            number_text(sv.output_interval),
            format!("with these lines it records {recorded:.2e} numbers over the duration: at most {MAX_RECORDED:.1e}; lengthen the interval or shorten the duration"),
        );
    }
}

/// The buoy's translational mass matrix M0·I + [A] must be symmetric
/// positive definite: a kinetic energy ½ vᵀ(M0·I + [A])v > 0 for every
/// velocity v. Checked by its smaller eigenvalue, which neither overflows
/// nor underflows for any valid mass. A blank entry is estimated: zero off
/// the diagonal, positive on it, where zero is the case to check.
fn added_mass_is_physical(c: &mut Checker, b: &Buoy) {
    let a = b.added_mass.map(|row| row.map(|v| v.unwrap_or(0.0)));
    // An invalid mass is reported on its own.
    let mass_valid = (MIN_BODY_INERTIA..=MAX_BUOY_MASS).contains(&b.mass);
    if !a.iter().flatten().all(|v| v.is_finite()) || !mass_valid {
        return;
    }
    let off = 0.5 * (a[0][1] + a[1][0]);
    let scale = a.iter().flatten().fold(b.mass.abs(), |s, v| s.max(v.abs()));
    if (a[0][1] - a[1][0]).abs() > 1e-9 * scale {
        // Beside each of the two entries, naming the other.
        for ((i, j), (k, l)) in [((0, 1), (1, 0)), ((1, 0), (0, 1))] {
            let other = b.added_mass[k][l].map_or("blank (estimated as 0)".to_string(), |v| {
                format!("{} kg", number_text(v))
            });
            c.push(
                format!("buoy.added_mass[{i}][{j}]"),
                number_text(a[i][j]),
                format!(
                    "must equal buoy.added_mass[{k}][{l}] = {other}: the added-mass matrix is symmetric"
                ),
            );
        }
        return;
    }
    let (m00, m11) = (b.mass + a[0][0], b.mass + a[1][1]);
    let smallest = 0.5 * (m00 + m11) - (0.5 * (m00 - m11)).hypot(off);
    if smallest.is_nan() || smallest <= 0.0 {
        c.push(
            "buoy.added_mass",
            format!("{a:?}"),
            format!(
                "buoy.mass·I + added_mass must be positive definite: its smaller eigenvalue is {smallest:.4e} kg"
            ),
        );
    }
}

/// A given sway–roll added mass keeps the body's sway–roll mass block
/// `[[M0 + Axx, A], [A, I3 + Ia]]` positive definite: `A² < (M0 + Axx)(I3 + Ia)`,
/// with a blank added inertia taken as 0 (an estimate is positive) and a
/// blank Axx too.
fn sway_roll_coupling_is_physical(c: &mut Checker, b: &Buoy) {
    let Some(coupling) = b.sway_roll_added_mass.filter(|v| v.is_finite()) else {
        return;
    };
    let inertia = b
        .inertia
        .unwrap_or(b.mass * (b.diameter * b.diameter / 16.0 + b.height * b.height / 12.0));
    let sway = b.mass + b.added_mass[0][0].unwrap_or(0.0);
    let roll = inertia + b.added_inertia.unwrap_or(0.0);
    let bound = (sway * roll).sqrt();
    if sway > 0.0 && roll > 0.0 && bound.is_finite() && coupling.abs() >= bound {
        c.push(
            "buoy.sway_roll_added_mass",
            number_text(coupling),
            format!(
                "is as large as √((M0 + Axx)(I3 + added inertia)) = {bound:.4e} kg·m or larger: it must be smaller in size, for the buoy's kinetic energy to be positive in every motion"
            ),
        );
    }
}

#[cfg(test)]
mod tests {
    use crate::scenario::Scenario;

    #[test]
    fn reports_every_problem_with_path_value_and_limit() {
        let mut s = Scenario::default();
        s.lines[0].length = -5.0;
        s.buoy.mass = f64::NAN;
        s.lines.push(s.lines[0].clone());
        s.lines[1].masses = 0;
        let err = s.validate_fields().unwrap_err();
        let text = err.to_string();
        assert!(
            text.contains("lines[0].length = -5: must be >= 0.001 m"),
            "{text}"
        );
        assert!(text.contains("lines[1].length = -5"), "{text}");
        assert!(
            text.contains("lines[1].masses = 0: must be between 1 and 4000"),
            "{text}"
        );
        assert!(
            text.contains("buoy.mass = NaN: must be a finite number kg"),
            "{text}"
        );
        assert_eq!(err.0.len(), 4);
    }

    #[test]
    fn a_run_that_would_record_too_much_is_refused_with_the_limit() {
        let mut s = Scenario::default();
        s.lines = vec![s.lines[0].clone(); 4];
        s.lines.iter_mut().for_each(|l| l.masses = 1000);
        s.solver.duration = 86_400.0;
        s.solver.output_interval = 0.5;
        // 4 × (3 × 1000 + 29) + 4 = 12 120 numbers per output, 172 801 outputs.
        let text = s.validate_fields().unwrap_err().to_string();
        assert!(text.contains("solver.output_interval = 0.5: with these lines it records 2.09e9 numbers over the duration: at most 2.5e7"), "{text}");
        s.solver.output_interval = 100.0;
        assert!(s.validate_fields().is_ok());
    }

    #[test]
    fn a_tension_strain_table_rises_strictly_from_zero_within_its_limits() {
        use crate::scenario::{Section, StrainPoint};
        let table = |points: &[(f64, f64)]| {
            Some(
                points
                    .iter()
                    .map(|&(strain, tension)| StrainPoint { strain, tension })
                    .collect(),
            )
        };
        let mut s = Scenario::default();
        s.lines[0].tension_strain = table(&[(0.0, 0.0), (0.01, 1e5), (0.03, 5e5)]);
        s.lines[0].sections = vec![Section::default()];
        assert!(s.validate_fields().is_ok());
        let cases: [(&[(f64, f64)], &str); 6] = [
            (&[(0.0, 0.0)], "lines[0].sections[0].tension_strain = 1 points: a tension–strain table needs 2 to 100 points"),
            (&[(0.0, 5.0), (0.1, 6.0)], "lines[0].sections[0].tension_strain[0] = 0:5: the table starts at 0:0"),
            (&[(0.0, 0.0), (0.1, 5.0), (0.1, 6.0)], "lines[0].sections[0].tension_strain[2] = 0.1:6: strain and tension must both rise past the point before, 0.1:5 N"),
            (&[(0.0, 0.0), (0.1, 5.0), (0.2, 5.0)], "tension_strain[2] = 0.2:5: strain and tension must both rise"),
            (&[(0.0, 0.0), (1.5, 5.0)], "lines[0].sections[0].tension_strain[1].strain = 1.5: must be <= 1"),
            (&[(0.0, 0.0), (0.1, f64::INFINITY)], "lines[0].sections[0].tension_strain[1].tension = inf: must be a finite number N"),
        ];
        for (points, message) in cases {
            s.lines[0].sections[0].tension_strain = table(points);
            let text = s.validate_fields().unwrap_err().to_string();
            assert!(text.contains(message), "{text}");
        }
    }

    #[test]
    fn unknown_fields_are_rejected() {
        let err = Scenario::from_json_fields(r#"{"buoy": {"diamter": 3}}"#).unwrap_err();
        assert!(err.to_string().contains("unknown field `diamter`"), "{err}");
    }

    #[test]
    fn empty_object_is_the_default_scenario() {
        assert_eq!(
            Scenario::from_json_fields("{}").unwrap(),
            Scenario::default()
        );
    }
}
