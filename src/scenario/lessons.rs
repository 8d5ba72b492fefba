//! The page's lessons: a scenario each, a one-line description, and at
//! most six controls — numeric fields of the schema over a range a learner
//! can explore without reaching a scenario that cannot run.

use serde::Serialize;

use super::path::FieldPath;
use super::schema;
use super::{preset, PointBody, Scenario, WaveKind};

/// One control: a numeric field over a range.
#[derive(Clone, Copy, Debug, PartialEq, Serialize)]
pub struct Control {
    /// The field's path (`lines[*]` for every line).
    pub path: &'static str,
    pub label: &'static str,
    pub min: f64,
    pub max: f64,
    pub step: f64,
    /// Values marked on the slider.
    pub ticks: &'static [f64],
}

/// A lesson, as the page takes it.
#[derive(Clone, Debug, PartialEq, Serialize)]
pub struct Lesson {
    pub id: &'static str,
    pub title: &'static str,
    /// What to watch for, in a sentence.
    pub description: &'static str,
    pub controls: Vec<ControlInfo>,
    pub scenario: Scenario,
}

/// A control with its field's unit (from the schema) and its value in
/// the lesson's scenario (the first line's, for every line's field).
#[derive(Clone, Debug, PartialEq, Serialize)]
pub struct ControlInfo {
    #[serde(flatten)]
    pub control: Control,
    pub unit: &'static str,
    pub value: f64,
}

/// A control of `path` over `range` (min, max, step), `ticks` marked.
pub(crate) const fn control(
    path: &'static str,
    label: &'static str,
    range: [f64; 3],
    ticks: &'static [f64],
) -> Control {
    Control {
        path,
        label,
        min: range[0],
        max: range[1],
        step: range[2],
        ticks,
    }
}

const WAVE_HEIGHT: Control = control(
    "waves.height",
    "Wave height",
    [0.1, 6.0, 0.1],
    &[1.0, 2.0, 3.0, 4.0, 5.0, 6.0],
);
const WAVE_PERIOD: Control = control(
    "waves.period",
    "Wave period",
    [5.0, 14.0, 0.5],
    &[6.0, 8.0, 10.0, 12.0, 14.0],
);
const CHAIN_LENGTH: Control = control(
    "lines[*].length",
    "Chain length",
    [64.0, 90.0, 1.0],
    &[65.0, 70.0, 75.0, 80.0, 85.0, 90.0],
);
const CURRENT: Control = control(
    "current.speed",
    "Current",
    [-1.0, 1.0, 0.05],
    &[-1.0, -0.5, 0.0, 0.5, 1.0],
);
/// Not a field: the distance between the first and last anchors, set by
/// moving every anchor away from or towards their middle ([`with_value`]).
pub const ANCHOR_SPREAD: &str = "anchor_spread";
const SPREAD: Control = control(
    ANCHOR_SPREAD,
    "Anchor spread",
    [100.0, 130.0, 1.0],
    &[100.0, 110.0, 120.0, 130.0],
);
/// Not a field: the net lift of each line's floats together, in water
/// (N), set by sizing every float of every line ([`with_value`]).
pub const FLOAT_LIFT: &str = "float_lift";
const LIFT: Control = control(
    FLOAT_LIFT,
    "Float lift",
    [0.0, 5.0e4, 1.0e3],
    &[0.0, 1.0e4, 2.0e4, 3.0e4, 4.0e4, 5.0e4],
);
/// Syntactic foam with its clamp (kg/m³), the floats' material.
const FOAM_DENSITY: f64 = 500.0;
/// Where a float lesson's floats sit on each chain: from and to (m of arc
/// from the anchor), one every [`FLOAT_PITCH`].
const FLOATS_ALONG: [f64; 2] = [15.0, 35.0];
const FLOAT_PITCH: f64 = 5.0;
const BUOY_MASS: Control = control(
    "buoy.mass",
    "Buoy mass",
    [2.0e4, 8.0e4, 1.0e3],
    &[2.0e4, 4.0e4, 6.0e4, 8.0e4],
);

/// The lessons, the first opening the page.
pub fn lessons() -> Vec<Lesson> {
    let chain = preset("slack-chain").expect("a preset");
    let long = |mut s: Scenario| {
        s.solver.duration = 3600.0;
        s.solver.output_interval = 0.1;
        s
    };
    let mut sag = long(chain.clone());
    sag.name = "lesson: why moorings sag".into();
    sag.waves.height = 1.0;
    sag.waves.ramp_time = 8.0;
    let mut snap = long(chain.clone());
    snap.name = "lesson: waves and snap loads".into();
    let mut breaks = long(chain.clone());
    breaks.name = "lesson: a line breaks".into();
    breaks.lines[1].breaking_load = Some(1.8e5);
    let mut floats = long(chain.clone());
    floats.name = "lesson: floats tame snap loads".into();
    for l in &mut floats.lines {
        l.points = float_stations();
    }
    let floats = with_float_lift(&floats, 0.0).expect("no floats fit");
    let mut storm = long(preset("jonswap-sea").expect("a preset"));
    storm.name = "lesson: storm sea".into();
    debug_assert_eq!(storm.waves.kind, WaveKind::Jonswap);
    let lesson = |id, title, description, controls: &[Control], scenario: Scenario| Lesson {
        id,
        title,
        description,
        controls: controls
            .iter()
            .map(|&c| control_info(c, &scenario))
            .collect(),
        scenario,
    };
    vec![
        lesson("sag", "Why moorings sag", "A chain hangs in a curve: its weight pulls it down, the buoy pulls it out. Drag the buoy away and let go, or make the waves bigger.", &[WAVE_HEIGHT, WAVE_PERIOD, CURRENT, CHAIN_LENGTH, BUOY_MASS, SPREAD], sag),
        lesson("snap", "Waves and snap loads", "Big waves lift the buoy until a slack chain is pulled straight with a jerk: a snap load, several times the usual pull.", &[WAVE_HEIGHT, WAVE_PERIOD, CHAIN_LENGTH], snap),
        lesson("break", "A line breaks", "The east chain breaks if it is pulled harder than 180 kN. Raise the waves, then watch the other chain take the whole load.", &[WAVE_HEIGHT, WAVE_PERIOD, control("lines[1].breaking_load", "East chain's strength", [1.0e5, 4.0e5, 1.0e4], &[1.0e5, 2.0e5, 3.0e5, 4.0e5])], breaks),
        lesson("floats", "Floats tame snap loads", "Big waves snap the bare chains taut. Give them floats: the chains hang in a wave shape that takes up the buoy's motion, and the snaps stop.", &[LIFT, WAVE_HEIGHT], floats),
        lesson("storm", "Storm sea", "A real sea is many waves at once: every so often a few add up to a big one, and the tension peaks with it.", &[control("waves.significant_height", "Wave height Hs", [0.5, 6.0, 0.1], &[1.0, 2.0, 3.0, 4.0, 5.0, 6.0]), control("waves.peak_period", "Wave period Tp", [5.0, 15.0, 0.5], &[5.0, 7.5, 10.0, 12.5, 15.0]), CURRENT], storm),
    ]
}

/// `control` with its unit (from the schema; m for the anchor spread) and
/// its value in `scenario` (the first line's, for every line's field).
pub fn control_info(control: Control, scenario: &Scenario) -> ControlInfo {
    let value = if control.path == ANCHOR_SPREAD {
        spread(scenario)
    } else if control.path == FLOAT_LIFT {
        float_lift(scenario)
    } else {
        let json = serde_json::to_value(scenario).expect("a scenario serialises");
        let p = FieldPath::parse(control.path).expect("control paths parse");
        p.values(&json)
            .first()
            .and_then(|(_, _, v)| v.as_f64())
            .unwrap_or(f64::NAN)
    };
    ControlInfo {
        control,
        unit: match control.path {
            ANCHOR_SPREAD => "m",
            FLOAT_LIFT => "N",
            p => schema::field_of(p).map_or("", |f| f.unit),
        },
        value,
    }
}

/// `scenario` with the field at `path` set to `value`, its numbers
/// checked (the model's checks are [`crate::check`]'s).
pub fn with_value(scenario: &Scenario, path: &str, value: f64) -> Result<Scenario, String> {
    if path == FLOAT_LIFT {
        return with_float_lift(scenario, value);
    }
    if path == ANCHOR_SPREAD {
        let mut s = scenario.clone();
        let (lo, hi) = anchor_span(&s);
        let middle = 0.5 * (lo + hi);
        let factor = if hi > lo { value / (hi - lo) } else { 1.0 };
        if !(factor.is_finite() && factor > 0.0) {
            return Err(format!("anchor spread = {value}: must be > 0 m"));
        }
        for l in &mut s.lines {
            l.anchor[0] = middle + (l.anchor[0] - middle) * factor;
        }
        s.validate_fields().map_err(|p| p.to_string())?;
        return Ok(s);
    }
    let mut v = serde_json::to_value(scenario).expect("a scenario serialises");
    FieldPath::parse(path)?.set_number(&mut v, value, path)?;
    let s = super::parse::from_value(v)?;
    s.validate_fields().map_err(|p| p.to_string())?;
    Ok(s)
}

/// The anchors' least and greatest x (m).
fn anchor_span(s: &Scenario) -> (f64, f64) {
    s.lines
        .iter()
        .fold((f64::INFINITY, f64::NEG_INFINITY), |(lo, hi), l| {
            (lo.min(l.anchor[0]), hi.max(l.anchor[0]))
        })
}

/// The distance between the outermost anchors (m).
fn spread(s: &Scenario) -> f64 {
    let (lo, hi) = anchor_span(s);
    hi - lo
}

/// The float lesson's floats, unsized, one every [`FLOAT_PITCH`] over
/// [`FLOATS_ALONG`].
fn float_stations() -> Vec<PointBody> {
    let [from, to] = FLOATS_ALONG;
    let n = ((to - from) / FLOAT_PITCH).round() as usize + 1;
    (0..n)
        .map(|k| PointBody {
            name: format!("float {}", k + 1),
            at: from + FLOAT_PITCH * k as f64,
            mass: 0.0,
            volume: 0.0,
            cda: 0.0,
            ca: 0.0,
        })
        .collect()
}

/// `scenario` with every point of every line made a float of syntactic
/// foam ([`FOAM_DENSITY`]), the line's floats together lifting `lift` (N)
/// in water; each has the drag (Cd 0.5) and added mass (Ca 0.5) of a
/// sphere of its volume. No floats (and no clump weights) at 0.
fn with_float_lift(scenario: &Scenario, lift: f64) -> Result<Scenario, String> {
    let env = &scenario.environment;
    let per_volume = (env.water_density - FOAM_DENSITY) * env.gravity;
    if !(lift.is_finite() && lift >= 0.0) {
        return Err(format!("float lift = {lift}: must be ≥ 0 N"));
    }
    if lift > 0.0 && per_volume <= 0.0 {
        return Err(format!(
            "environment.water_density = {}: foam floats need water denser than {FOAM_DENSITY} kg/m³",
            env.water_density
        ));
    }
    let mut s = scenario.clone();
    for l in &mut s.lines {
        let n = l.points.len() as f64;
        for p in &mut l.points {
            let volume = lift / n / per_volume;
            let radius = (0.75 * volume / std::f64::consts::PI).cbrt();
            p.volume = volume;
            p.mass = FOAM_DENSITY * volume;
            p.cda = 0.5 * std::f64::consts::PI * radius * radius;
            p.ca = 0.5;
        }
    }
    s.validate_fields().map_err(|p| p.to_string())?;
    Ok(s)
}

/// The net lift in water of the first line's points together (N).
fn float_lift(s: &Scenario) -> f64 {
    let env = &s.environment;
    s.lines.first().map_or(0.0, |l| {
        l.points
            .iter()
            .map(|p| p.submerged_lift(env.water_density, env.gravity))
            .sum()
    })
}

/// How far a learner may pull the buoy: each line's straight span from
/// fairlead to anchor at most this fraction of its unstretched length.
pub const REACH: f64 = 0.98;

/// The point nearest `to` on the way from `from` (both G's `[x, z]`, m, the
/// buoy upright) at which no line of `scenario` is pulled straighter than
/// [`REACH`] of its length: a drag may swing a chain up, never stretch it.
/// `from` itself when it is already beyond reach.
pub fn within_reach(scenario: &Scenario, from: [f64; 2], to: [f64; 2]) -> [f64; 2] {
    let fits = |g: [f64; 2]| {
        scenario.lines.iter().all(|l| {
            let span =
                (g[0] + l.attachment[0] - l.anchor[0]).hypot(g[1] + l.attachment[1] - l.anchor[1]);
            span <= REACH * l.total_length()
        })
    };
    let at = |f: f64| {
        [
            from[0] + f * (to[0] - from[0]),
            from[1] + f * (to[1] - from[1]),
        ]
    };
    if fits(to) || !fits(from) {
        return if fits(to) { to } else { from };
    }
    // Bisection on the fraction of the way: fits at `lo`, not at `hi`.
    let (mut lo, mut hi) = (0.0, 1.0);
    for _ in 0..50 {
        let mid = 0.5 * (lo + hi);
        if fits(at(mid)) {
            lo = mid;
        } else {
            hi = mid;
        }
    }
    at(lo)
}

#[cfg(test)]
impl Control {
    /// Whether the range lies within the field's own limits.
    fn within_schema(&self) -> bool {
        use super::schema::{Kind, Limit};
        if self.path == ANCHOR_SPREAD || self.path == FLOAT_LIFT {
            return self.min >= 0.0 && self.min < self.max && self.step > 0.0;
        }
        let Some(f) = schema::field_of(self.path) else {
            return false;
        };
        let Kind::Number { min, max } = f.kind else {
            return false;
        };
        let above = match min {
            Limit::At(v) => self.min >= v,
            Limit::Beyond(v) => self.min > v,
            Limit::None | Limit::Field(_) => true,
        };
        let below = match max {
            Limit::At(v) | Limit::Beyond(v) => self.max <= v,
            Limit::None | Limit::Field(_) => true,
        };
        above && below && self.min < self.max && self.step > 0.0
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::Simulation;

    /// Every control of every lesson is a numeric field of the schema, its
    /// range inside the field's limits, and at either end of it the lesson
    /// still starts (the static solve succeeds).
    #[test]
    fn every_control_stays_inside_what_can_run() {
        let all = lessons();
        assert_eq!(all.len(), 5);
        for l in &all {
            assert!(l.controls.len() <= 6, "{}", l.id);
            assert!(Simulation::new(&l.scenario).is_ok(), "{}", l.id);
            for c in &l.controls {
                assert!(c.control.within_schema(), "{}: {}", l.id, c.control.path);
                assert!(!c.unit.is_empty(), "{}", c.control.path);
                assert!(
                    (c.control.min..=c.control.max).contains(&c.value),
                    "{} {} starts at {} outside its slider",
                    l.id,
                    c.control.path,
                    c.value
                );
                for v in [c.control.min, c.control.max] {
                    let s = with_value(&l.scenario, c.control.path, v).unwrap();
                    let sim = Simulation::new(&s);
                    assert!(
                        sim.is_ok(),
                        "{} {} = {v}: {:?}",
                        l.id,
                        c.control.path,
                        sim.err()
                    );
                }
            }
        }
    }

    /// The slack chains span 57 m across and about 21 m up at rest, 70 m
    /// long: pulled 12 m east, the west one would have to stretch; the
    /// drag stops where it is 98% straight, and the lesson starts there.
    #[test]
    fn a_drag_stops_where_a_chain_would_be_pulled_straight() {
        let s = lessons()[0].scenario.clone();
        let sim = Simulation::new(&s).unwrap();
        let eq = sim.equilibrium();
        let from = [eq[0], eq[1]];
        let got = within_reach(&s, from, [from[0] + 12.0, from[1]]);
        let west = &s.lines[0];
        let span = (got[0] + west.attachment[0] - west.anchor[0])
            .hypot(got[1] + west.attachment[1] - west.anchor[1]);
        assert!(
            (span - REACH * west.length).abs() < 1e-6,
            "span {span} at x = {}",
            got[0]
        );
        assert!(got[0] > from[0] + 5.0 && got[0] < from[0] + 12.0, "{got:?}");
        // A small pull is taken as it is.
        assert_eq!(
            within_reach(&s, from, [from[0] + 2.0, from[1]]),
            [from[0] + 2.0, from[1]]
        );
        let mut held = s.clone();
        held.buoy.position.x = got[0];
        held.buoy.position.z = Some(got[1]);
        held.solver.start = crate::scenario::StartKind::Position;
        assert!(Simulation::new(&held).is_ok());
    }

    #[test]
    fn the_anchor_spread_moves_every_anchor_from_their_middle() {
        let s = &lessons()[0].scenario;
        assert_eq!(spread(s), 120.0);
        let wide = with_value(s, ANCHOR_SPREAD, 130.0).unwrap();
        let x: Vec<f64> = wide.lines.iter().map(|l| l.anchor[0]).collect();
        assert_eq!(x, vec![-65.0, 65.0]);
        assert!(with_value(s, ANCHOR_SPREAD, -5.0)
            .unwrap_err()
            .contains("must be > 0 m"));
    }

    #[test]
    fn a_value_beyond_the_field_is_refused_by_name() {
        let l = &lessons()[0];
        let e = with_value(&l.scenario, "waves.height", -1.0).unwrap_err();
        assert!(e.contains("waves.height = -1: must be > 0 m"), "{e}");
    }
}
