//! Recorded time series, their statistics and CSV (the command line's and
//! the page's output format).
//!
//! Per output time: t, the buoy's x, z, θ; per line: the top-segment
//! tension, the fairlead force (the total force the line exerts on the buoy),
//! the anchor force (the total force the line exerts on its far end), the
//! number of lumped masses on the seabed and of slack segments; and every
//! point's position for animation. Per line, between the outputs too: its
//! tensions at the end of every step shorter than the outputs' interval
//! ([`steps`], [`LineSeries::between`]).

use serde::Serialize;

use crate::physics::System;
use crate::Scenario;

mod steps;
pub use steps::{StepStats, StepTensions, TensionPeak};

/// One line's recorded series.
#[derive(Clone, Debug, Default, PartialEq)]
pub struct LineSeries {
    /// Axial force in the top segment S1, spring plus damping (N).
    pub top_tension: Vec<f64>,
    /// Force of the line on the buoy at P0: x, z, magnitude (N).
    pub fairlead: [Vec<f64>; 3],
    /// Force of the line on its far end: x, z, magnitude (N).
    pub anchor: [Vec<f64>; 3],
    pub seabed_nodes: Vec<f64>,
    pub slack_segments: Vec<f64>,
    /// Its tensions between the outputs too ([`steps`]).
    pub between: StepTensions,
}

/// The series a [`LineSeries`] records per output.
const LINE_COLUMNS: usize = 9;

/// Why a line broke.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Serialize)]
#[serde(rename_all = "snake_case")]
pub enum BreakCause {
    /// At its `break_time`.
    Time,
    /// A segment's axial force exceeded its `breaking_load`.
    Overload,
}

/// A line breaking during a run.
#[derive(Clone, Copy, Debug, PartialEq, Serialize)]
pub struct LineBreak {
    /// Index of the line (0-based).
    pub line: usize,
    /// Time of the break (s).
    pub time: f64,
    /// The segment that broke (1-based, 1 at the buoy).
    pub segment: usize,
    /// Its axial force just before it broke (N).
    pub tension: f64,
    pub cause: BreakCause,
}

/// Everything recorded during a run.
#[derive(Clone, Debug, Default, PartialEq)]
pub struct Results {
    /// Lines that broke, in order.
    pub breaks: Vec<LineBreak>,
    pub time: Vec<f64>,
    /// Buoy x (m), z (m), θ (rad).
    pub body: [Vec<f64>; 3],
    pub lines: Vec<LineSeries>,
    /// Points per line (n + 2), for slicing [`Results::frame`].
    pub points_per_line: Vec<usize>,
    /// Positions (x, z) of every line's points P0..P(n+1), one frame per output.
    pub frames: Vec<f32>,
    /// Axial force of every line's segments (N), one frame per output.
    pub tensions: Vec<f32>,
    /// When set, `frames` and `tensions` stay empty: only the time series
    /// are kept (a sweep's cases need no drawing).
    pub without_frames: bool,
    /// The first output at which a rope stretched past the last point of
    /// its tension–strain table.
    pub past_table: Option<PastTable>,
}

/// A rope segment stretched past its tension–strain table, where its
/// curve is extrapolated at the last slope.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct PastTable {
    pub time: f64,
    /// Line and segment, from 0.
    pub line: usize,
    pub segment: usize,
    pub strain: f64,
    /// The table's last point: strain and tension (N).
    pub last_strain: f64,
    pub last_tension: f64,
}

/// One named column of the results.
pub struct Column<'a> {
    pub name: String,
    pub unit: &'static str,
    pub values: &'a [f64],
}

impl Column<'_> {
    /// `name [unit]`, the CSV header.
    pub fn header(&self) -> String {
        format!("{} [{}]", self.name, self.unit)
    }
}

/// A line's strength figures.
#[derive(Clone, Debug, PartialEq, Serialize)]
pub struct LineSummary {
    pub name: String,
    /// Largest axial force of any segment at the outputs and between them
    /// (N; where and when: [`StepTensions::peak`]).
    pub max_tension: f64,
    pub breaking_load: Option<f64>,
    /// Breaking load over the largest tension.
    pub safety_factor: Option<f64>,
    pub broke: Option<LineBreak>,
}

/// One line's figures in a run's summary.
#[derive(Clone, Debug, PartialEq, Serialize)]
pub struct LineRun {
    /// Tension of the top segment at the outputs (N).
    pub top_tension: Option<Stats>,
    /// The same at the outputs and between them ([`LineSeries::between`]), its mean and deviation
    /// over time (N): what the outputs' samples miss of a snap load.
    pub top_tension_steps: Option<StepStats>,
    /// Magnitude of the force on the fairlead (N).
    pub fairlead_force: Option<Stats>,
    pub seabed_nodes_max: f64,
    pub slack_segments_max: f64,
    #[serde(flatten)]
    pub safety: LineSummary,
}

/// A run's figures so far: per line, and of the buoy's motion.
#[derive(Clone, Debug, PartialEq, Serialize)]
pub struct RunSummary {
    pub lines: Vec<LineRun>,
    /// Largest horizontal distance of G from its start (m).
    pub max_offset: f64,
    /// Heave range max z − min z of G (m).
    pub heave_range: Option<f64>,
    /// Roll θ (rad).
    pub roll: Option<Stats>,
}

/// Statistics of one column, suited to random seas as well as regular ones.
#[derive(Clone, Copy, Debug, PartialEq, Serialize)]
pub struct Stats {
    pub min: f64,
    pub max: f64,
    pub mean: f64,
    /// Standard deviation (population).
    pub std: f64,
    /// Mean of the highest third of the peaks, one peak per cycle between
    /// successive up-crossings of the mean (the tension analogue of the
    /// significant wave height H1/3); the max when there are fewer than
    /// three cycles.
    pub peak_third: f64,
    /// Number of those cycles.
    pub cycles: usize,
}

impl Stats {
    pub fn of(values: &[f64]) -> Option<Stats> {
        if values.is_empty() {
            return None;
        }
        let n = values.len() as f64;
        let (min, max, sum) = values
            .iter()
            .fold((f64::INFINITY, f64::NEG_INFINITY, 0.0), |(a, b, s), &v| {
                (a.min(v), b.max(v), s + v)
            });
        let mean = sum / n;
        let std = (values.iter().map(|v| (v - mean).powi(2)).sum::<f64>() / n).sqrt();
        // Peaks between up-crossings of the mean.
        let mut peaks = Vec::new();
        let mut current: Option<f64> = None;
        for w in values.windows(2) {
            if w[0] < mean && w[1] >= mean {
                if let Some(p) = current.take() {
                    peaks.push(p);
                }
                current = Some(w[1]);
            } else if let Some(p) = current.as_mut() {
                *p = p.max(w[1]);
            }
        }
        let cycles = peaks.len();
        let peak_third = if cycles < 3 {
            max
        } else {
            peaks.sort_by(|a, b| b.total_cmp(a));
            let top = &peaks[..cycles / 3];
            top.iter().sum::<f64>() / top.len() as f64
        };
        Some(Stats {
            min,
            max,
            mean,
            std,
            peak_third,
            cycles,
        })
    }
}

impl Results {
    pub fn new(system: &System) -> Self {
        Results {
            lines: vec![LineSeries::default(); system.model.lines.len()],
            points_per_line: system.model.lines.iter().map(|l| l.n + 2).collect(),
            ..Default::default()
        }
    }

    pub fn len(&self) -> usize {
        self.time.len()
    }

    /// The bytes a run of `s` records over its duration: the time series
    /// (f64), and the frames (f32) unless `without_frames`.
    pub fn bytes_recorded(s: &Scenario, without_frames: bool) -> f64 {
        let outputs = (s.solver.duration / s.solver.output_interval).ceil() + 1.0;
        let per_output: usize = 4 * 8
            + s.lines
                .iter()
                .map(|l| {
                    let frame = if without_frames {
                        0
                    } else {
                        4 * (2 * (l.masses + 2) + l.masses + 1)
                    };
                    LINE_COLUMNS * 8 + frame
                })
                .sum::<usize>();
        outputs * per_output as f64
    }

    pub fn is_empty(&self) -> bool {
        self.time.is_empty()
    }

    /// Records the outputs at state `x`, or names the first that is not a
    /// finite number (and records nothing): no row of NaN or infinity, and
    /// no tension beyond what the frames' `f32` holds.
    pub fn record(&mut self, system: &mut System, t: f64, x: &[f64]) -> Result<(), String> {
        let pose = system.model.line_outputs(t, x, &mut system.ws);
        if !(pose.x.is_finite() && pose.y.is_finite() && pose.z.is_finite()) {
            return Err("the buoy's pose is not finite".into());
        }
        for i in 0..self.lines.len() {
            let loads = system.ws.line_loads(i);
            let (n, force) = (loads.tension.len() - 1, &loads.force);
            let finite = loads.top_tension.is_finite()
                && loads.tension.iter().all(|v| v.abs() <= f32::MAX as f64)
                && [force[0], force[n + 1]]
                    .iter()
                    .all(|f| f.x.is_finite() && f.y.is_finite());
            if !finite {
                return Err(format!("line {}'s tensions are not finite", i + 1));
            }
        }
        self.track(system, t);
        if self.past_table.is_none() {
            self.past_table = past_table(system, t);
        }
        self.time.push(t);
        self.body[0].push(pose.x);
        self.body[1].push(pose.y);
        self.body[2].push(pose.z);
        for (i, series) in self.lines.iter_mut().enumerate() {
            let loads = system.ws.line_loads(i);
            let n = loads.force.len() - 2;
            let fair = loads.force[0];
            let anchor = loads.force[n + 1];
            series.top_tension.push(loads.top_tension);
            for (s, v) in series
                .fairlead
                .iter_mut()
                .zip([fair.x, fair.y, fair.norm()])
            {
                s.push(v);
            }
            for (s, v) in series
                .anchor
                .iter_mut()
                .zip([anchor.x, anchor.y, anchor.norm()])
            {
                s.push(v);
            }
            series.seabed_nodes.push(loads.seabed_nodes as f64);
            series.slack_segments.push(loads.slack_segments as f64);
            if self.without_frames {
                continue;
            }
            for p in system.ws.line_points(i) {
                self.frames.push(p.x as f32);
                self.frames.push(p.y as f32);
            }
            self.tensions
                .extend(loads.tension.iter().map(|&v| v as f32));
        }
        Ok(())
    }

    /// Adds every line's segment tensions at `t`, as the system's last
    /// evaluation left them, to its [`StepTensions`]. Never inlined (one
    /// copy for its two callers).
    #[inline(never)]
    pub fn track(&mut self, system: &System, t: f64) {
        for (i, series) in self.lines.iter_mut().enumerate() {
            series.between.add(t, &system.ws.line_loads(i).tension);
        }
    }

    /// Per line: its largest segment tension, breaking load, safety
    /// factor and break.
    pub fn line_summaries(&self, lines: &[crate::scenario::Line]) -> Vec<LineSummary> {
        lines
            .iter()
            .enumerate()
            .map(|(i, l)| {
                let peak = self.lines.get(i).and_then(|s| s.between.peak());
                let max = peak.map_or(0.0, |p| p.tension.max(0.0));
                LineSummary {
                    name: l.name.clone(),
                    max_tension: max,
                    breaking_load: l.breaking_load,
                    safety_factor: l.breaking_load.filter(|_| max > 0.0).map(|b| b / max),
                    broke: self.breaks.iter().find(|b| b.line == i).cloned(),
                }
            })
            .collect()
    }

    /// What the page's summary table shows of the run so far.
    pub fn run_summary(&self, lines: &[crate::scenario::Line]) -> RunSummary {
        let max = |v: &[f64]| v.iter().fold(0.0f64, |a, &v| a.max(v));
        let x0 = self.body[0].first().copied().unwrap_or(0.0);
        RunSummary {
            lines: self
                .lines
                .iter()
                .zip(self.line_summaries(lines))
                .map(|(l, safety)| LineRun {
                    top_tension: Stats::of(&l.top_tension),
                    top_tension_steps: l.between.top(),
                    fairlead_force: Stats::of(&l.fairlead[2]),
                    seabed_nodes_max: max(&l.seabed_nodes),
                    slack_segments_max: max(&l.slack_segments),
                    safety,
                })
                .collect(),
            max_offset: self.body[0]
                .iter()
                .fold(0.0f64, |a, &v| a.max((v - x0).abs())),
            heave_range: Stats::of(&self.body[1]).map(|s| s.max - s.min),
            roll: Stats::of(&self.body[2]),
        }
    }

    /// The segment of line `line` broken by time `t`, if any.
    pub fn broken_segment(&self, line: usize, t: f64) -> Option<usize> {
        self.breaks
            .iter()
            .find(|b| b.line == line && b.time <= t)
            .map(|b| b.segment)
    }

    /// Positions (x, z) of line `line`'s points at output `index`.
    pub fn frame(&self, index: usize, line: usize) -> &[f32] {
        let stride: usize = self.points_per_line.iter().sum::<usize>() * 2;
        let start = index * stride + self.points_per_line[..line].iter().sum::<usize>() * 2;
        &self.frames[start..start + self.points_per_line[line] * 2]
    }

    /// Axial forces of line `line`'s segments at output `index`.
    pub fn segment_tensions(&self, index: usize, line: usize) -> &[f32] {
        let segments = |n: usize| n - 1;
        let stride: usize = self.points_per_line.iter().map(|&n| segments(n)).sum();
        let start = index * stride
            + self.points_per_line[..line]
                .iter()
                .map(|&n| segments(n))
                .sum::<usize>();
        &self.tensions[start..start + segments(self.points_per_line[line])]
    }

    /// Every recorded scalar series, named, in CSV order.
    pub fn columns(&self) -> Vec<Column<'_>> {
        let mut cols = vec![
            Column {
                name: "t".into(),
                unit: "s",
                values: &self.time,
            },
            Column {
                name: "x".into(),
                unit: "m",
                values: &self.body[0],
            },
            Column {
                name: "z".into(),
                unit: "m",
                values: &self.body[1],
            },
            Column {
                name: "theta".into(),
                unit: "rad",
                values: &self.body[2],
            },
        ];
        for (i, l) in self.lines.iter().enumerate() {
            let p = format!("line{}_", i + 1);
            let named = [
                ("top_tension", "N", &l.top_tension),
                ("fairlead_fx", "N", &l.fairlead[0]),
                ("fairlead_fz", "N", &l.fairlead[1]),
                ("fairlead_force", "N", &l.fairlead[2]),
                ("anchor_fx", "N", &l.anchor[0]),
                ("anchor_fz", "N", &l.anchor[1]),
                ("anchor_force", "N", &l.anchor[2]),
                ("seabed_nodes", "count", &l.seabed_nodes),
                ("slack_segments", "count", &l.slack_segments),
            ];
            for (name, unit, values) in named {
                cols.push(Column {
                    name: format!("{p}{name}"),
                    unit,
                    values,
                });
            }
        }
        cols
    }

    /// The results as CSV, one row per output time, with a header naming
    /// each column and its unit.
    pub fn write_csv<W: std::io::Write>(&self, out: W) -> Result<(), csv::Error> {
        let cols = self.columns();
        let mut w = csv::Writer::from_writer(out);
        w.write_record(cols.iter().map(|c| c.header()))?;
        for row in 0..self.len() {
            w.write_record(cols.iter().map(|c| format!("{}", c.values[row])))?;
        }
        w.flush()?;
        Ok(())
    }

    pub fn to_csv(&self) -> String {
        let mut buf = Vec::new();
        self.write_csv(&mut buf)
            .expect("writing CSV to memory cannot fail");
        String::from_utf8(buf).expect("CSV of numbers is UTF-8")
    }

    /// Min, max and mean of every column but time, keyed by CSV header.
    pub fn statistics(&self) -> Vec<(String, Stats)> {
        self.columns()
            .iter()
            .skip(1)
            .filter_map(|c| Stats::of(c.values).map(|s| (c.header(), s)))
            .collect()
    }
}

/// The first rope segment stretched past its table at the system's last
/// evaluation (at `t`), if any.
fn past_table(system: &System, t: f64) -> Option<PastTable> {
    for (i, line) in system.model.lines.iter().enumerate() {
        if line.curves.is_empty() {
            continue;
        }
        let p = system.ws.line_points(i);
        for (j, seg) in line.segments.iter().enumerate() {
            let Some(c) = seg.curve else { continue };
            let strain = (p[j + 1] - p[j]).norm() / seg.length - 1.0;
            let (last_strain, last_tension) = line.curves[c].last();
            if strain > last_strain {
                return Some(PastTable {
                    time: t,
                    line: i,
                    segment: j,
                    strain,
                    last_strain,
                    last_tension,
                });
            }
        }
    }
    None
}

#[cfg(test)]
mod tests {
    use super::Stats;

    #[test]
    fn statistics_of_a_sine_and_of_mixed_cycles() {
        // 10 + 3 sin(2π t/5) sampled finely over 100 s: σ = 3/√2, every peak 13.
        let sine: Vec<f64> = (0..10_000)
            .map(|i| 10.0 + 3.0 * (std::f64::consts::TAU * i as f64 * 0.01 / 5.0).sin())
            .collect();
        let s = Stats::of(&sine).unwrap();
        assert!(
            (s.mean - 10.0).abs() < 1e-3 && (s.std - 3.0 / 2f64.sqrt()).abs() < 1e-3,
            "{s:?}"
        );
        assert!(
            (s.peak_third - 13.0).abs() < 1e-3 && s.cycles == 19,
            "{s:?}"
        );
        // Cycles peaking at 1, 2, …, 9 around a mean near 0 (the last closed
        // by a final up-crossing): the highest third is 7, 8, 9.
        let mixed: Vec<f64> = (1..=9)
            .flat_map(|p| [-p as f64, p as f64])
            .chain([-1.0, 0.5])
            .collect();
        let m = Stats::of(&mixed).unwrap();
        assert_eq!(m.cycles, 9, "{m:?}");
        assert!((m.peak_third - 8.0).abs() < 1e-12 && m.max == 9.0, "{m:?}");
    }
}
