//! Scenario validation: every problem at once, each with its field path,
//! value and limit, e.g. `lines[1].length = -5: must be > 0 m`.

use std::fmt;

use super::{Buoy, CurrentKind, MotionKind, Scenario, WaveKind, FORMAT_VERSION};

/// Largest number of mooring lines.
pub const MAX_LINES: usize = 16;
/// Largest number of lumped masses on one line.
pub const MAX_MASSES_PER_LINE: usize = 1000;
/// The least buoy mass (kg) and moment of inertia (kg·m²): numbers, not
/// physics, so that no inverse or determinant of them overflows.
pub const MIN_BODY_INERTIA: f64 = 1e-100;
/// The heaviest buoy (kg).
pub const MAX_BUOY_MASS: f64 = 1e10;
/// Largest number of lumped masses over all lines.
pub const MAX_TOTAL_MASSES: usize = 4000;
/// Largest simulated duration (s).
pub const MAX_DURATION: f64 = 86_400.0;
/// Most components of an irregular sea.
pub const MAX_WAVE_COMPONENTS: usize = crate::physics::spectrum::MAX_COMPONENTS;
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
#[derive(Clone, Debug, PartialEq)]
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
/// far from 1 (5e-324, not 324 digits).
fn show(v: f64) -> String {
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
                show(v),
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
            self.push(path, show(v), format!("must be {op} {}{u}", show(lo)));
        } else if v > hi {
            self.push(path, show(v), format!("must be <= {}{u}", show(hi)));
        }
    }

    fn positive(&mut self, path: &str, v: f64, hi: f64, unit: &str) {
        self.range(path, v, 0.0, true, hi, unit);
    }

    fn non_negative(&mut self, path: &str, v: f64, hi: f64, unit: &str) {
        self.range(path, v, 0.0, false, hi, unit);
    }
}

fn unit_suffix(unit: &str) -> String {
    if unit.is_empty() {
        String::new()
    } else {
        format!(" {unit}")
    }
}

pub(super) fn validate(s: &Scenario) -> Result<(), Problems> {
    let mut c = Checker {
        problems: Vec::new(),
    };
    if s.version != FORMAT_VERSION {
        c.push(
            "version",
            s.version.to_string(),
            format!("this build reads format version {FORMAT_VERSION}"),
        );
    }

    let env = &s.environment;
    c.range(
        "environment.gravity",
        env.gravity,
        0.1,
        false,
        100.0,
        "m/s²",
    );
    c.range(
        "environment.water_density",
        env.water_density,
        1.0,
        false,
        2000.0,
        "kg/m³",
    );
    c.range("environment.depth", env.depth, 0.5, false, 10_000.0, "m");
    c.positive(
        "environment.seabed.stiffness",
        env.seabed.stiffness,
        1e12,
        "N/m",
    );
    c.non_negative(
        "environment.seabed.damping",
        env.seabed.damping,
        1e9,
        "N·s/m",
    );
    c.non_negative("environment.seabed.friction", env.seabed.friction, 10.0, "");
    c.range(
        "environment.seabed.friction_speed",
        env.seabed.friction_speed,
        1e-6,
        false,
        10.0,
        "m/s",
    );

    let w = &s.waves;
    if w.kind == WaveKind::Stokes2 {
        c.positive("waves.height", w.height, 100.0, "m");
        match (w.period, w.wavelength) {
            (Some(t), None) => c.range("waves.period", t, 0.5, false, 100.0, "s"),
            (None, Some(l)) => c.range("waves.wavelength", l, 0.5, false, 10_000.0, "m"),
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
        }
        c.finite("waves.phase", w.phase, "rad");
        c.non_negative("waves.ramp_time", w.ramp_time, MAX_DURATION, "s");
    }
    if w.kind.is_irregular() {
        c.positive("waves.significant_height", w.significant_height, 50.0, "m");
        c.range("waves.peak_period", w.peak_period, 1.0, false, 40.0, "s");
        if w.kind == WaveKind::Jonswap {
            c.range("waves.gamma", w.gamma, 1.0, false, 10.0, "");
        }
        if w.components < 1 || w.components > MAX_WAVE_COMPONENTS {
            c.push(
                "waves.components",
                w.components.to_string(),
                format!("must be between 1 and {MAX_WAVE_COMPONENTS}"),
            );
        }
        if w.seed > MAX_SEED {
            c.push(
                "waves.seed",
                w.seed.to_string(),
                format!("must be between 0 and {MAX_SEED} (2^53 − 1, exact in a web page)"),
            );
        }
        c.non_negative("waves.ramp_time", w.ramp_time, MAX_DURATION, "s");
    }

    let cur = &s.current;
    match cur.kind {
        CurrentKind::Uniform => c.range("current.speed", cur.speed, -10.0, false, 10.0, "m/s"),
        CurrentKind::Profile => {
            if cur.profile.is_empty() {
                c.push(
                    "current.profile",
                    "[]",
                    "a current profile needs at least one point",
                );
            }
            let mut last = f64::NEG_INFINITY;
            for (i, p) in cur.profile.iter().enumerate() {
                let path = format!("current.profile[{i}]");
                c.range(&format!("{path}.speed"), p.speed, -10.0, false, 10.0, "m/s");
                if c.finite(&format!("{path}.z"), p.z, "m") && p.z <= last {
                    c.push(
                        format!("{path}.z"),
                        show(p.z),
                        format!("heights must increase: must be > {} m", show(last)),
                    );
                }
                last = last.max(p.z);
            }
        }
    }

    let b = &s.buoy;
    c.range("buoy.diameter", b.diameter, 0.01, false, 1000.0, "m");
    c.range("buoy.height", b.height, 0.01, false, 1000.0, "m");
    // The floors keep 1/mass and the mass block's determinant in range:
    // any lighter buoy is as good as massless, and must say so.
    c.range(
        "buoy.mass",
        b.mass,
        MIN_BODY_INERTIA,
        false,
        MAX_BUOY_MASS,
        "kg",
    );
    if let Some(i) = b.inertia {
        c.range("buoy.inertia", i, MIN_BODY_INERTIA, false, 1e15, "kg·m²");
    }
    if let Some(gk) = b.gk {
        if b.height.is_finite() {
            c.range("buoy.gk", gk, 0.0, false, b.height, "m (the buoy's height)");
        }
    }
    if let Some(gm) = b.metacentric_height {
        c.range("buoy.metacentric_height", gm, -1000.0, false, 1000.0, "m");
    }
    c.non_negative("buoy.drag_sway", b.drag_sway, 100.0, "");
    c.non_negative("buoy.drag_heave", b.drag_heave, 100.0, "");
    for (i, row) in b.added_mass.iter().enumerate() {
        for (j, &a) in row.iter().enumerate() {
            c.range(
                &format!("buoy.added_mass[{i}][{j}]"),
                a,
                -1e10,
                false,
                1e10,
                "kg",
            );
        }
    }
    added_mass_is_physical(&mut c, b);
    c.non_negative("buoy.added_inertia", b.added_inertia, 1e15, "kg·m²");
    c.non_negative("buoy.heave_damping", b.heave_damping, 1e10, "N·s/m");
    c.non_negative("buoy.roll_damping", b.roll_damping, 1e12, "N·m·s/rad");
    c.range("buoy.position.x", b.position.x, -1e5, false, 1e5, "m");
    if let Some(z) = b.position.z {
        c.range("buoy.position.z", z, -1e5, false, 1e5, "m");
    }
    c.range(
        "buoy.position.theta",
        b.position.theta,
        -std::f64::consts::PI,
        false,
        std::f64::consts::PI,
        "rad",
    );
    if b.motion.kind == MotionKind::Prescribed {
        c.range(
            "buoy.motion.amplitude[0]",
            b.motion.amplitude[0],
            -1000.0,
            false,
            1000.0,
            "m",
        );
        c.range(
            "buoy.motion.amplitude[1]",
            b.motion.amplitude[1],
            -1000.0,
            false,
            1000.0,
            "m",
        );
        c.range(
            "buoy.motion.amplitude[2]",
            b.motion.amplitude[2],
            -1.5,
            false,
            1.5,
            "rad",
        );
        c.range("buoy.motion.period", b.motion.period, 0.1, false, 1e5, "s");
        c.finite("buoy.motion.phase", b.motion.phase, "rad");
    }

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
    let total: usize = s.lines.iter().map(|l| l.masses).sum();
    if total > MAX_TOTAL_MASSES {
        c.push(
            "lines",
            format!("{total} lumped masses in all"),
            format!("at most {MAX_TOTAL_MASSES} lumped masses over all lines"),
        );
    }
    for (i, l) in s.lines.iter().enumerate() {
        let p = |f: &str| format!("lines[{i}].{f}");
        c.range(
            &p("attachment[0]"),
            l.attachment[0],
            -1000.0,
            false,
            1000.0,
            "m",
        );
        c.range(
            &p("attachment[1]"),
            l.attachment[1],
            -1000.0,
            false,
            1000.0,
            "m",
        );
        c.range(&p("anchor[0]"), l.anchor[0], -1e5, false, 1e5, "m");
        // The seabed is z = 0: an anchor (and every point of its motion) on or above it.
        c.range(&p("anchor[1]"), l.anchor[1], 0.0, false, 1e5, "m");
        if l.anchor[1] >= 0.0 && l.anchor[1] < l.anchor_motion.amplitude[1].abs() {
            c.push(
                p("anchor_motion.amplitude[1]"),
                l.anchor_motion.amplitude[1].to_string(),
                format!(
                    "the far end would move {:.3} m below the seabed: at most anchor[1] = {} m",
                    l.anchor_motion.amplitude[1].abs() - l.anchor[1],
                    l.anchor[1]
                ),
            );
        }
        c.range(
            &p("anchor_motion.amplitude[0]"),
            l.anchor_motion.amplitude[0],
            -1000.0,
            false,
            1000.0,
            "m",
        );
        c.range(
            &p("anchor_motion.amplitude[1]"),
            l.anchor_motion.amplitude[1],
            -1000.0,
            false,
            1000.0,
            "m",
        );
        if l.anchor_motion.amplitude != [0.0, 0.0] {
            c.range(
                &p("anchor_motion.period"),
                l.anchor_motion.period,
                0.1,
                false,
                1e5,
                "s",
            );
            c.finite(&p("anchor_motion.phase"), l.anchor_motion.phase, "rad");
        }
        // Lower bounds well above underflow: the statics and the stiffness
        // scales multiply these together.
        c.range(&p("length"), l.length, 1e-3, false, 1e5, "m");
        c.range(&p("diameter"), l.diameter, 1e-6, false, 10.0, "m");
        c.range(
            &p("mass_per_length"),
            l.mass_per_length,
            1e-6,
            false,
            1e6,
            "kg/m",
        );
        c.range(&p("modulus"), l.modulus, 1e3, false, 1e13, "Pa");
        if l.masses < 1 || l.masses > MAX_MASSES_PER_LINE {
            c.push(
                p("masses"),
                l.masses.to_string(),
                format!("must be between 1 and {MAX_MASSES_PER_LINE}"),
            );
        }
        let unit = match l.damping.kind {
            super::DampingKind::Coefficient => "N·s/m",
            super::DampingKind::Ratio => "(ratio of critical)",
        };
        c.non_negative(&p("damping.value"), l.damping.value, 1e12, unit);
        c.non_negative(&p("cdn"), l.cdn, 100.0, "");
        c.non_negative(&p("cdt"), l.cdt, 100.0, "");
        c.non_negative(&p("can"), l.can, 100.0, "");
        c.non_negative(&p("cat"), l.cat, 100.0, "");
        if let Some(mbl) = l.breaking_load {
            c.positive(&p("breaking_load"), mbl, 1e10, "N");
        }
        if let Some(t) = l.break_time {
            c.non_negative(&p("break_time"), t, MAX_DURATION, "s");
        }
    }

    let sv = &s.solver;
    c.positive("solver.duration", sv.duration, MAX_DURATION, "s");
    c.range(
        "solver.output_interval",
        sv.output_interval,
        1e-4,
        false,
        3600.0,
        "s",
    );
    if sv.duration.is_finite() && sv.output_interval.is_finite() && sv.output_interval > 0.0 {
        let n = sv.duration / sv.output_interval;
        let per_output: usize = 4 + s
            .lines
            .iter()
            .map(|l| 3 * l.masses.min(MAX_MASSES_PER_LINE) + 5 + 24)
            .sum::<usize>();
        let recorded = (n + 1.0) * per_output as f64;
        if n > MAX_OUTPUTS {
            c.push(
                "solver.output_interval",
                show(sv.output_interval),
                format!("gives {n:.0} outputs over the duration: at most {MAX_OUTPUTS:.0}"),
            );
        } else if recorded > MAX_RECORDED {
            c.push(
                "solver.output_interval",
                show(sv.output_interval),
                format!("with these lines it records {recorded:.2e} numbers over the duration: at most {MAX_RECORDED:.1e}; lengthen the interval or shorten the duration"),
            );
        }
    }
    c.range("solver.rtol", sv.rtol, 1e-13, false, 0.1, "");
    c.range("solver.atol", sv.atol, 1e-13, false, 1.0, "");
    c.range("solver.max_step", sv.max_step, 1e-6, false, 100.0, "s");
    for (i, v) in sv.offset.iter().enumerate() {
        c.range(
            &format!("solver.offset[{i}]"),
            *v,
            -1e4,
            false,
            1e4,
            if i == 2 { "rad" } else { "m" },
        );
    }

    if c.problems.is_empty() {
        Ok(())
    } else {
        Err(Problems(c.problems))
    }
}

/// The buoy's translational mass matrix M0·I + [A] must be symmetric
/// positive definite: a kinetic energy ½ vᵀ(M0·I + [A])v > 0 for every
/// velocity v. Checked by its smaller eigenvalue, which neither overflows
/// nor underflows for any valid mass.
fn added_mass_is_physical(c: &mut Checker, b: &Buoy) {
    let a = b.added_mass;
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
            c.push(
                format!("buoy.added_mass[{i}][{j}]"),
                show(a[i][j]),
                format!(
                    "must equal buoy.added_mass[{k}][{l}] = {} kg: the added-mass matrix is symmetric",
                    show(a[k][l])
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
        let err = s.validate().unwrap_err();
        let text = err.to_string();
        assert!(
            text.contains("lines[0].length = -5: must be >= 0.001 m"),
            "{text}"
        );
        assert!(text.contains("lines[1].length = -5"), "{text}");
        assert!(
            text.contains("lines[1].masses = 0: must be between 1 and 1000"),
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
        let text = s.validate().unwrap_err().to_string();
        assert!(text.contains("solver.output_interval = 0.5: with these lines it records 2.09e9 numbers over the duration: at most 2.5e7"), "{text}");
        s.solver.output_interval = 100.0;
        assert!(s.validate().is_ok());
    }

    #[test]
    fn unknown_fields_are_rejected() {
        let err = Scenario::from_json(r#"{"buoy": {"diamter": 3}}"#).unwrap_err();
        assert!(err.to_string().contains("unknown field `diamter`"), "{err}");
    }

    #[test]
    fn empty_object_is_the_default_scenario() {
        assert_eq!(Scenario::from_json("{}").unwrap(), Scenario::default());
    }
}
