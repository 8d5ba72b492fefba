//! The page's design challenges: a storm, a goal (keep the buoy near its
//! station and every line unbroken), and a mooring a class designs with a
//! few controls, scored by its mass; the verdict is read from the run's
//! own figures ([`Results::run_summary`]).

use serde::Serialize;

use crate::results::Results;
use crate::scenario::lessons::{self, Control, ControlInfo};
use crate::scenario::line_types::{Grade, Material};
use crate::scenario::{preset, Scenario, WaveKind};

/// Not a field: every line's nominal chain diameter, in mm as chain is
/// ordered; the line type ([`Challenge::material`]) gives the rest.
pub const CHAIN_SIZE: &str = "chain_size";

const CHAIN_LENGTH: Control = lessons::control(
    "lines[*].length",
    "Chain length",
    [40.0, 90.0, 1.0],
    &[40.0, 50.0, 60.0, 70.0, 80.0, 90.0],
);
const SIZE: Control = lessons::control(
    CHAIN_SIZE,
    "Chain size",
    [16.0, 76.0, 1.0],
    &[16.0, 26.0, 36.0, 46.0, 56.0, 66.0, 76.0],
);
const SPREAD: Control = lessons::control(
    lessons::ANCHOR_SPREAD,
    "Anchor spread",
    [60.0, 140.0, 1.0],
    &[60.0, 80.0, 100.0, 120.0, 140.0],
);

/// A challenge, as the page takes it.
#[derive(Clone, Debug, PartialEq, Serialize)]
pub struct Challenge {
    pub id: &'static str,
    pub title: &'static str,
    /// The storm and the goal, in a sentence or two.
    pub goal: String,
    /// The design's controls; the starting design is their values.
    pub controls: Vec<ControlInfo>,
    /// How far G may move horizontally from where it floats at rest (m).
    pub max_offset: f64,
    /// What every line is made of.
    pub material: Material,
    /// The storm and the starting design.
    pub scenario: Scenario,
}

/// The challenges, the first opening the screen.
pub fn challenges() -> Vec<Challenge> {
    let mut storm = preset("slack-chain").expect("a preset");
    storm.name = "challenge: ride out the storm".into();
    storm.waves.kind = WaveKind::Stokes2;
    storm.waves.height = 5.0;
    storm.waves.period = Some(9.0);
    storm.waves.ramp_time = 18.0;
    storm.solver.duration = 180.0;
    storm.solver.output_interval = 0.1;
    for l in &mut storm.lines {
        // A coarser line than the preset's: the storm runs in a few seconds.
        l.masses = 10;
    }
    let material = Material::StudlessChain(Grade::R3);
    let mut c = Challenge {
        id: "storm",
        title: "Ride out the storm",
        goal: "Storm waves 5 m high every 9 s, for 3 minutes. Keep the buoy within 8 m of where it floats at rest, \
               and both chains unbroken, with the lightest mooring you can."
            .into(),
        controls: Vec::new(),
        max_offset: 8.0,
        material,
        scenario: storm,
    };
    // The starting design: the preset's 76 mm chain, which holds, heavily.
    c.scenario = c.design(&[70.0, 76.0, 120.0]).expect("the starting design");
    c.controls = [CHAIN_LENGTH, SIZE, SPREAD]
        .iter()
        .map(|&control| c.control_info(control))
        .collect();
    vec![c]
}

/// The total mass of `scenario`'s lines in air (kg): the challenge's score.
pub fn mooring_mass(scenario: &Scenario) -> f64 {
    scenario
        .lines
        .iter()
        .map(|l| l.length * l.mass_per_length)
        .sum()
}

impl Challenge {
    fn control_info(&self, control: Control) -> ControlInfo {
        let mut info = lessons::control_info(control, &self.scenario);
        if control.path == CHAIN_SIZE {
            info.unit = "mm";
            let d = self.scenario.lines[0].diameter / self.material.properties(1.0).diameter;
            info.value = (d * 1e3 * 1e6).round() / 1e6;
        }
        info
    }

    /// The storm with the design `values`, one per control in
    /// [`CHAIN_LENGTH`], [`SIZE`], [`SPREAD`] order: each refused, by
    /// name, outside its control's range.
    pub fn design(&self, values: &[f64]) -> Result<Scenario, String> {
        let controls = [CHAIN_LENGTH, SIZE, SPREAD];
        if values.len() != controls.len() {
            return Err(format!(
                "a design has {} values (chain length, chain size, anchor spread), not {}",
                controls.len(),
                values.len()
            ));
        }
        let mut s = self.scenario.clone();
        for (c, &v) in controls.iter().zip(values) {
            if !(c.min..=c.max).contains(&v) {
                let unit = if c.path == CHAIN_SIZE { "mm" } else { "m" };
                return Err(format!(
                    "{} = {v}: must be from {} to {} {unit}",
                    c.label, c.min, c.max
                ));
            }
            if c.path == CHAIN_SIZE {
                let p = self.material.properties(v * 1e-3);
                s.lines.iter_mut().for_each(|l| p.apply(l));
            } else {
                s = lessons::with_value(&s, c.path, v)?;
            }
        }
        Ok(s)
    }
}

/// Why a design fails.
#[derive(Clone, Debug, PartialEq, Serialize)]
#[serde(tag = "kind", rename_all = "snake_case")]
pub enum Failure {
    /// The mooring cannot hold the buoy at rest (its static solve fails).
    CannotStart { reason: String },
    /// G went further than [`Challenge::max_offset`] from its station,
    /// first at `time`, at most `max` (m).
    Drifted { time: f64, limit: f64, max: f64 },
    /// A line broke.
    Broke {
        line: String,
        time: f64,
        tension: f64,
        breaking_load: f64,
    },
    /// The run stopped before the storm ended.
    Stopped { time: f64, reason: String },
}

impl Failure {
    /// What failed, and when, in a sentence.
    pub fn text(&self) -> String {
        match self {
            Failure::CannotStart { reason } => {
                format!("This mooring cannot hold the buoy even in calm water: {reason}")
            }
            Failure::Drifted { time, limit, max } => format!(
                "At {time:.1} s the buoy went more than {limit:.0} m from its station (at most {max:.1} m)."
            ),
            Failure::Broke { line, time, breaking_load, .. } => format!(
                "At {time:.1} s the {line} broke: it was pulled harder than its breaking load, {:.0} kN.",
                breaking_load / 1e3
            ),
            Failure::Stopped { time, reason } => format!("The run stopped at {time:.1} s: {reason}"),
        }
    }
}

/// A line's figures in a verdict.
#[derive(Clone, Debug, PartialEq, Serialize)]
pub struct LineVerdict {
    pub name: String,
    /// Largest segment tension of the run (N).
    pub max_tension: f64,
    pub breaking_load: Option<f64>,
}

/// How a design did in the storm.
#[derive(Clone, Debug, PartialEq, Serialize)]
pub struct Verdict {
    pub passed: bool,
    /// The score: the lines' mass in air (kg).
    pub mass: f64,
    /// The largest horizontal distance of G from its station (m).
    pub max_offset: f64,
    pub lines: Vec<LineVerdict>,
    /// In the order they happened.
    pub failures: Vec<Failure>,
    /// The failures' sentences, and the verdict's own.
    pub text: Vec<String>,
}

impl Challenge {
    /// The verdict on a design whose run cannot start, for `reason`.
    pub fn cannot_start(&self, scenario: &Scenario, reason: &str) -> Verdict {
        let failure = Failure::CannotStart {
            reason: reason.to_string(),
        };
        Verdict {
            passed: false,
            mass: mooring_mass(scenario),
            max_offset: 0.0,
            lines: Vec::new(),
            text: vec![failure.text()],
            failures: vec![failure],
        }
    }

    /// The verdict on `scenario`'s run so far: `results`, and `stopped`,
    /// the reason when it failed.
    pub fn verdict(
        &self,
        scenario: &Scenario,
        results: &Results,
        stopped: Option<&str>,
    ) -> Verdict {
        let summary = results.run_summary(&scenario.lines);
        let mut failures: Vec<(f64, Failure)> = Vec::new();
        let x0 = results.body[0].first().copied().unwrap_or(0.0);
        let drift = results
            .time
            .iter()
            .zip(&results.body[0])
            .find(|(_, &x)| (x - x0).abs() > self.max_offset);
        if let Some((&time, _)) = drift {
            failures.push((
                time,
                Failure::Drifted {
                    time,
                    limit: self.max_offset,
                    max: summary.max_offset,
                },
            ));
        }
        for b in &results.breaks {
            let l = &scenario.lines[b.line];
            failures.push((
                b.time,
                Failure::Broke {
                    line: l.name.clone(),
                    time: b.time,
                    tension: b.tension,
                    breaking_load: l.breaking_load.unwrap_or(f64::INFINITY),
                },
            ));
        }
        let end = results.time.last().copied().unwrap_or(0.0);
        if let Some(reason) = stopped {
            failures.push((
                end,
                Failure::Stopped {
                    time: end,
                    reason: reason.to_string(),
                },
            ));
        }
        failures.sort_by(|a, b| a.0.total_cmp(&b.0));
        let failures: Vec<Failure> = failures.into_iter().map(|(_, f)| f).collect();
        let done = end >= scenario.solver.duration - 0.5 * scenario.solver.output_interval;
        let passed = failures.is_empty() && done;
        let mass = mooring_mass(scenario);
        let mut text: Vec<String> = failures.iter().map(Failure::text).collect();
        if passed {
            text.push(held(&summary, mass));
        }
        Verdict {
            passed,
            mass,
            max_offset: summary.max_offset,
            lines: summary
                .lines
                .iter()
                .map(|l| LineVerdict {
                    name: l.safety.name.clone(),
                    max_tension: l.safety.max_tension,
                    breaking_load: l.safety.breaking_load,
                })
                .collect(),
            failures,
            text,
        }
    }
}

/// What a passing design did, in a sentence.
fn held(summary: &crate::results::RunSummary, mass: f64) -> String {
    let strain = summary
        .lines
        .iter()
        .filter_map(|l| Some(l.safety.max_tension / l.safety.breaking_load?))
        .fold(0.0, f64::max);
    format!(
        "{:.2} t of chain held the buoy within {:.1} m of its station; the hardest pull was {:.0}% of the chain's breaking load.",
        mass / 1e3,
        summary.max_offset,
        100.0 * strain
    )
}

/// A design as the page takes it: the storm with it and its mass, or why
/// it cannot be.
#[derive(Clone, Debug, PartialEq, Serialize)]
pub struct Design {
    pub ok: bool,
    pub scenario: Option<Scenario>,
    /// Its score (kg).
    pub mass: f64,
    pub error: Option<String>,
}

impl Challenge {
    /// [`Challenge::design`] for the page.
    pub fn try_design(&self, values: &[f64]) -> Design {
        match self.design(values) {
            Ok(s) => Design {
                ok: true,
                mass: mooring_mass(&s),
                scenario: Some(s),
                error: None,
            },
            Err(e) => Design {
                ok: false,
                scenario: None,
                mass: f64::NAN,
                error: Some(e),
            },
        }
    }
}

/// The challenge called `id`.
pub fn challenge(id: &str) -> Option<Challenge> {
    challenges().into_iter().find(|c| c.id == id)
}
