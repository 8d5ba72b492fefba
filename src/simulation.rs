//! A run: scenario → system → start state (static equilibrium by default) →
//! integrator steps → results recorded at a fixed interval.
//!
//! [`Simulation::advance`] moves simulated time forward by bounded amounts so
//! that a host (the page, with a per-frame budget) stays in control; a run
//! that diverges stops at its last good state with a message.

use nalgebra::Vector3;

use crate::physics::coefficients::EstimateCache;
use crate::physics::seabed::MAX_SINK_FRACTION;
use crate::physics::{Coordinate, Model, System};
use crate::results::{BreakCause, LineBreak, Results, StepTensions};
use crate::scenario::{IntegratorKind, Problems, Scenario, StartKind};
use crate::solve::statics::MAX_STRETCH;
use crate::solve::{
    initial_guess, solve_static, Automatic, DormandPrince, Integrator, IntegratorError,
    RosenbrockW, StaticError, StaticOptions,
};

/// Why a simulation could not start or go on.
#[derive(Debug, Clone, PartialEq, thiserror::Error)]
pub enum SimError {
    #[error("{0}")]
    Invalid(Problems),
    #[error(transparent)]
    Static(#[from] StaticError),
    #[error("the simulation diverged at t = {t:.3} s: {fault}. {}", fault.hint())]
    Diverged { t: f64, fault: Fault },
    #[error("the start state is not physical: {fault}. {}", fault.hint())]
    BadStart { fault: Fault },
}

/// Why a run's state has left physics, or why it could not go on; each
/// with what to change ([`Fault::hint`]).
#[derive(Clone, Debug, PartialEq, thiserror::Error)]
pub enum Fault {
    #[error("{owner} moved beyond {RUNAWAY_POSITION:.0e} m")]
    Runaway { owner: String },
    #[error("{owner} exceeded {RUNAWAY_SPEED:.0e} m/s")]
    TooFast { owner: String },
    #[error("the buoy's hull reached into the seabed (its lowest point at z = {lowest:.2} m)")]
    HullInSeabed { lowest: f64 },
    #[error("{owner} sank {depth:.1} m into the seabed")]
    SunkInSeabed { owner: String, depth: f64 },
    /// Line `line` (1-based) between its masses `mass` and `mass + 1`.
    #[error("line {line} (\"{name}\") stretched to more than twice its length between masses {mass} and {}", mass + 1)]
    Overstretched {
        line: usize,
        name: String,
        mass: usize,
    },
    /// What the record found not finite.
    #[error("{0}")]
    NotFinite(String),
    #[error(transparent)]
    Integrator(IntegratorError),
}

impl Fault {
    /// The likely cause, and what to change.
    pub fn hint(&self) -> &'static str {
        match self {
            Fault::Runaway { .. } => "Check that the buoy floats (mass below the displaced water's) and that the lines are attached.",
            Fault::TooFast { .. } => "A line is probably too stiff for its segment mass: use fewer masses, a lower modulus, or tighter tolerances.",
            Fault::HullInSeabed { .. } => "Its weight and the lines' pull exceed its buoyancy: lower buoy.mass, widen or lengthen the buoy, or lighten the lines.",
            Fault::SunkInSeabed { .. } => "The seabed is too soft for the line: raise environment.seabed.stiffness.",
            Fault::Overstretched { .. } => "It is too short for the distance it must span, or far too soft: lengthen it, move its anchor closer, or raise its modulus.",
            Fault::NotFinite(_) | Fault::Integrator(IntegratorError::NonFinite { .. }) => {
                "A force became infinite: check for extreme values (stiffness, drag, wave height)."
            }
            Fault::Integrator(IntegratorError::StepUnderflow { .. }) => {
                "The motion is too violent or stiff for the tolerances: raise solver.rtol/atol, lower the line modulus, or use fewer masses."
            }
        }
    }
}

/// Where a run stands.
#[derive(Clone, Debug, PartialEq)]
pub enum Status {
    Running,
    Finished,
    Failed(SimError),
}

/// The forces at one instant, each with the point it acts at (N, m).
#[derive(Clone, Debug, PartialEq, serde::Serialize)]
pub struct Forces {
    pub centre_of_mass: [f64; 2],
    pub centre_of_buoyancy: [f64; 2],
    /// At G.
    pub weight: [f64; 2],
    /// At the centre of buoyancy, as are the drag and the fluid inertia.
    pub buoyancy: [f64; 2],
    pub drag: [f64; 2],
    /// The waves' force: [E] aF in the report's model, the pressure
    /// integral beyond the buoyancy and the diffraction in the hull's.
    pub fluid_inertia: [f64; 2],
    pub lines: Vec<LineEnds>,
    /// Each clump weight's and float's weight and buoyancy together.
    pub points: Vec<PointLoad>,
}

/// A point object's buoyancy less its weight, where it is (N, m).
#[derive(Clone, Debug, PartialEq, serde::Serialize)]
pub struct PointLoad {
    /// The line that carries it (0-based).
    pub line: usize,
    pub at: [f64; 2],
    pub force: [f64; 2],
}

/// A line's pull at each end: `[point, force]`.
#[derive(Clone, Debug, PartialEq, serde::Serialize)]
pub struct LineEnds {
    /// On the buoy, at P0.
    pub fairlead: [[f64; 2]; 2],
    /// On the far end.
    pub anchor: [[f64; 2]; 2],
}

/// One line's drawable state.
#[derive(Clone, Debug, PartialEq)]
pub struct LineFrame {
    /// Points P0..P(n+1) (m).
    pub points: Vec<[f64; 2]>,
    /// Axial force of each segment (N).
    pub tension: Vec<f64>,
    /// The broken segment (1-based), if the line has broken.
    pub broken: Option<usize>,
}

/// Everything the scene draws at one instant.
#[derive(Clone, Debug, PartialEq)]
pub struct Frame {
    pub t: f64,
    /// Buoy x (m), z (m), θ (rad).
    pub body: [f64; 3],
    pub lines: Vec<LineFrame>,
}

pub struct Simulation {
    pub scenario: Scenario,
    system: System,
    integrator: Box<dyn Integrator<System>>,
    t: f64,
    x: Vec<f64>,
    next_output: usize,
    results: Results,
    status: Status,
    scratch: Vec<f64>,
    /// The state before the step under way, restored if it diverges.
    last_good: Vec<f64>,
    /// An interpolated state, for outputs that fall inside a step.
    between: Vec<f64>,
    /// Static solution the run started from (the state before any offset).
    equilibrium: Vec<f64>,
}

/// What a recorded output is taken from.
#[derive(Clone, Copy, PartialEq)]
enum Recorded {
    StepEnd,
    Between,
}

/// The state at fraction `s` of a step of length `h` from `x0` to `x1`
/// (each `[q, u]`, u = dq/dt): q by the cubic Hermite interpolant of the
/// end positions and velocities, u as that cubic's derivative. Exact for
/// cubic motion; built from states only, so it is bounded by them.
pub fn kinematic_hermite(x0: &[f64], x1: &[f64], h: f64, s: f64, out: &mut [f64]) {
    let m = x0.len() / 2;
    let (q0, u0) = x0.split_at(m);
    let (q1, u1) = x1.split_at(m);
    let (s2, s3) = (s * s, s * s * s);
    let (h00, h10, h01, h11) = (
        2.0 * s3 - 3.0 * s2 + 1.0,
        s3 - 2.0 * s2 + s,
        -2.0 * s3 + 3.0 * s2,
        s3 - s2,
    );
    let (d00, d10, d11) = (
        6.0 * s2 - 6.0 * s,
        3.0 * s2 - 4.0 * s + 1.0,
        3.0 * s2 - 2.0 * s,
    );
    let (q, u) = out.split_at_mut(m);
    for i in 0..m {
        q[i] = h00 * q0[i] + h10 * h * u0[i] + h01 * q1[i] + h11 * h * u1[i];
        u[i] = d00 * (q0[i] - q1[i]) / h + d10 * u0[i] + d11 * u1[i];
    }
}

/// Largest plausible coordinate (m) and speed (m/s): beyond these a state is
/// a runaway, not physics.
const RUNAWAY_POSITION: f64 = 1.0e6;
const RUNAWAY_SPEED: f64 = 1.0e4;

/// The static equilibrium and the state a run starts from, as
/// `solver.start` asks: the equilibrium itself, the buoy held at its
/// position while the lines settle, or the equilibrium offset and released
/// (its lines re-solved around the displaced buoy, from the equilibrium's
/// shape).
fn start_state(scenario: &Scenario, model: &Model) -> Result<(Vec<f64>, Vec<f64>), SimError> {
    let guess = initial_guess(model, model.nominal_pose());
    let opts = StaticOptions::default();
    Ok(match scenario.solver.start {
        StartKind::Equilibrium => {
            let eq = solve_static(model, &guess, false, opts)?.state;
            (eq.clone(), eq)
        }
        StartKind::Position => {
            let held = solve_static(model, &guess, true, opts)?.state;
            (held.clone(), held)
        }
        StartKind::Offset => {
            let eq = solve_static(model, &guess, false, opts)?.state;
            let o = scenario.solver.offset;
            let pose = Vector3::new(eq[0] + o[0], eq[1] + o[1], eq[2] + o[2]);
            let mut start = eq.clone();
            start[..3].copy_from_slice(pose.as_slice());
            let held = solve_static(model, &start, true, opts)?.state;
            (eq, held)
        }
    })
}

/// The integrator `solver.integrator` names, with its tolerances and its
/// largest steps.
fn integrator_for(scenario: &Scenario, model: &Model) -> Box<dyn Integrator<System>> {
    let sv = &scenario.solver;
    let n = 2 * model.dof();
    let explicit_step = sv.max_step.min(sv.output_interval);
    // Steps of more than a few radians of the slowest axial mode fool
    // Rosenbrock–W's error estimate (see RosenbrockW::AXIAL_STEP).
    let implicit_step = || {
        let omega = model
            .lines
            .iter()
            .map(|l| l.lowest_axial_frequency(model.sea.density))
            .fold(0.0, f64::max);
        sv.max_step.min(RosenbrockW::AXIAL_STEP / omega)
    };
    let mut explicit = DormandPrince::new(n, sv.rtol, sv.atol, explicit_step);
    explicit.tension_rtol = sv.tension_rtol;
    match sv.integrator {
        IntegratorKind::Auto => Box::new(Automatic::new(explicit, implicit_step())),
        IntegratorKind::Dopri5 => Box::new(explicit),
        IntegratorKind::Rosenbrock => {
            Box::new(RosenbrockW::new(n, sv.rtol, sv.atol, implicit_step()))
        }
    }
}

impl Simulation {
    /// Validates the scenario, builds the system and its start state.
    pub fn new(scenario: &Scenario) -> Result<Simulation, SimError> {
        Simulation::with_estimates(scenario, &mut EstimateCache::default())
    }

    /// [`Simulation::new`], the buoy's blank hydrodynamic coefficients
    /// estimated through `cache` (for callers that build many).
    pub fn with_estimates(
        scenario: &Scenario,
        cache: &mut EstimateCache,
    ) -> Result<Simulation, SimError> {
        crate::check::validate(scenario).map_err(SimError::Invalid)?;
        let mut model = Model::for_statics(scenario, cache);
        let (equilibrium, x) = start_state(scenario, &model)?;
        // The buoy's blank coefficients and its diffraction at the draft it
        // floats at, the lines' pull included.
        model.afloat(scenario, cache, Some(model.draft_at(&equilibrium)));
        let system = System::of(model);
        let m = system.model.dof();
        let integrator = integrator_for(scenario, &system.model);
        let mut sim = Simulation {
            scenario: scenario.clone(),
            results: Results::new(&system),
            system,
            integrator,
            t: 0.0,
            x,
            next_output: 1,
            status: Status::Running,
            scratch: Vec::new(),
            last_good: vec![0.0; 2 * m],
            between: vec![0.0; 2 * m],
            equilibrium,
        };
        // The static solution may exist and still not be physics: a buoy too
        // heavy to float hangs from its lines below the seabed.
        sim.check_state(&sim.x)
            .map_err(|fault| SimError::BadStart { fault })?;
        sim.results
            .record(&mut sim.system, 0.0, &sim.x)
            .map_err(|reason| SimError::BadStart {
                fault: Fault::NotFinite(reason),
            })?;
        Ok(sim)
    }

    pub fn time(&self) -> f64 {
        self.t
    }

    pub fn state(&self) -> &[f64] {
        &self.x
    }

    /// The buoy's draft at rest in its static equilibrium (m), the draft
    /// its blank coefficients are estimated at.
    pub fn rest_draft(&self) -> f64 {
        self.system.model.draft_at(&self.equilibrium)
    }

    /// The static equilibrium the run is built on (state `[q, 0]`).
    pub fn equilibrium(&self) -> &[f64] {
        &self.equilibrium
    }

    /// Keeps only the time series from now on, no frames for drawing.
    pub fn record_without_frames(&mut self) {
        self.results.without_frames = true;
        self.results.frames.clear();
        self.results.tensions.clear();
    }

    /// Leaves the tensions before `t0` (s) out of the record between the
    /// outputs ([`crate::results::LineSeries::between`]), as a sweep's figures over t ≥ t0 do.
    /// Before the run: the record of t = 0 goes too, when `t0 > 0`.
    pub fn track_tensions_from(&mut self, t0: f64) {
        if t0 > 0.0 {
            for series in &mut self.results.lines {
                series.between = StepTensions::starting_at(t0);
            }
        }
    }

    pub fn results(&self) -> &Results {
        &self.results
    }

    /// What the run's largest roll so far passes of its model's limits
    /// ([`crate::physics::roll_validity`]), the buoy floating at its
    /// equilibrium draft; None within them.
    pub fn roll_warning(&self) -> Option<String> {
        let r = &self.results;
        let (t, theta) = r
            .time
            .iter()
            .zip(&r.body[2])
            .fold((0.0, 0.0f64), |(t0, a), (&t, &th)| {
                if th.abs() > a.abs() {
                    (t, th)
                } else {
                    (t0, a)
                }
            });
        let body = &self.model().body;
        let draft = self.model().sea.depth - (self.equilibrium()[1] - body.gk);
        crate::physics::roll_validity::RollLimits::of(body, draft).warning(theta, t)
    }

    /// The first recorded output at which a rope stretches past the last
    /// point of its tension–strain table, where its curve is extrapolated
    /// at the last slope ([`crate::physics::tension_strain`]); None if none
    /// does.
    pub fn table_warning(&self) -> Option<String> {
        let p = self.results.past_table?;
        Some(format!(
            "line {}'s segment {} stretched past its tension–strain table at {:.2} s: {:.2}% strain against the table's last point, {:.2}% at {:.0} kN; beyond it the tension is extrapolated at the table's last slope",
            p.line + 1,
            p.segment + 1,
            p.time,
            100.0 * p.strain,
            100.0 * p.last_strain,
            p.last_tension / 1e3
        ))
    }

    /// Everything the run did that its model does not vouch for: the roll
    /// past the hull's limits ([`Simulation::roll_warning`]), a rope past
    /// its table ([`Simulation::table_warning`]).
    pub fn validity_warnings(&self) -> Vec<String> {
        self.roll_warning()
            .into_iter()
            .chain(self.table_warning())
            .collect()
    }

    pub fn status(&self) -> &Status {
        &self.status
    }

    /// The model being run.
    pub fn model(&self) -> &Model {
        &self.system.model
    }

    /// Accepted steps and right-hand-side evaluations so far.
    pub fn work(&self) -> (u64, u64) {
        (
            self.integrator.counts().accepted,
            self.system.ws.evaluations,
        )
    }

    /// Of the accepted steps so far, those Rosenbrock–W took (all of them
    /// with `rosenbrock`, none with `dopri5`, the trials and the kept ones
    /// with `auto`).
    pub fn implicit_steps(&self) -> u64 {
        self.integrator.counts().implicit
    }

    fn output_time(&self, i: usize) -> f64 {
        (i as f64 * self.scenario.solver.output_interval).min(self.scenario.solver.duration)
    }

    /// What coordinate `i` of q (or u) belongs to, for messages: the buoy,
    /// or a lumped mass with its line's name.
    fn coordinate_owner(&self, i: usize) -> String {
        match self.system.model.layout().coordinate(i) {
            Coordinate::Body(_) => "the buoy".into(),
            mass @ Coordinate::Mass { line, .. } => {
                format!("{mass} (\"{}\")", self.scenario.lines[line].name)
            }
        }
    }

    /// Stops a run whose state has left physics: a runaway position or
    /// speed, a buoy below the seabed, a mass far into it, or a line
    /// stretched to twice its length. Each names the likely cause and what
    /// to change.
    fn check_state(&self, x: &[f64]) -> Result<(), Fault> {
        let m = self.system.model.dof();
        let (q, u) = x.split_at(m);
        let depth = self.system.model.sea.depth;
        if let Some(i) = q.iter().position(|v| v.abs() > RUNAWAY_POSITION) {
            let owner = self.coordinate_owner(i);
            return Err(Fault::Runaway { owner });
        }
        if let Some(i) = u.iter().position(|v| v.abs() > RUNAWAY_SPEED) {
            let owner = self.coordinate_owner(i);
            return Err(Fault::TooFast { owner });
        }
        let pose = nalgebra::Vector3::new(q[0], q[1], q[2]);
        let lowest = self.system.model.body.lowest_point(&pose);
        if !self.system.model.body_is_prescribed() && lowest < 0.0 {
            return Err(Fault::HullInSeabed { lowest });
        }
        let layout = self.system.model.layout();
        for (l, line) in self.system.model.lines.iter().enumerate() {
            let node = |k: usize| layout.node(q, l, k);
            if let Some(k) = (0..line.n).find(|&k| node(k).y < -MAX_SINK_FRACTION * depth) {
                let owner = self.coordinate_owner(layout.index(l, k));
                let depth = -node(k).y;
                return Err(Fault::SunkInSeabed { owner, depth });
            }
            // Masses k − 1 and k (0-based) bound segment S(k+1); a broken one may part.
            if let Some(k) = (1..line.n).find(|&k| {
                line.broken != Some(k + 1)
                    && (node(k) - node(k - 1)).norm() > MAX_STRETCH * line.segments[k].length
            }) {
                return Err(Fault::Overstretched {
                    line: l + 1,
                    name: self.scenario.lines[l].name.clone(),
                    mass: k,
                });
            }
        }
        Ok(())
    }

    /// Takes one integrator step (never past the next output time),
    /// recording the output when it lands on one. Returns the status.
    pub fn step(&mut self) -> &Status {
        if self.status != Status::Running {
            return &self.status;
        }
        // A break due at the start (break_time = 0); later ones are found
        // at the end of each step.
        if self.t == 0.0 {
            self.break_lines(false);
        }
        let end = self.scenario.solver.duration;
        let strides = self.integrator.strides_outputs();
        let t_stop = if strides {
            end
        } else {
            self.output_time(self.next_output)
        };
        // Never past a line's break time.
        let t_stop = self
            .next_break_time()
            .filter(|&b| b > self.t)
            .map_or(t_stop, |b| t_stop.min(b));
        self.last_good.copy_from_slice(&self.x);
        let t_before = self.t;
        let stepped = self
            .integrator
            .step(&mut self.system, &mut self.t, &mut self.x, t_stop);
        let failure = match stepped {
            Err(e) => Some((t_before, Fault::Integrator(e))),
            Ok(()) => self.check_state(&self.x).err().map(|f| (t_before, f)),
        };
        let failure = failure.or_else(|| {
            let recorded = if strides {
                self.record_within(t_before)
            } else if self.t >= self.output_time(self.next_output) {
                self.record_output(self.t, Recorded::StepEnd)
            } else {
                Ok(())
            };
            recorded.err()
        });
        if let Some((t, fault)) = failure {
            self.x.copy_from_slice(&self.last_good);
            self.t = t_before;
            self.status = Status::Failed(SimError::Diverged { t, fault });
            return &self.status;
        }
        // The tension record takes the denser instants: the outputs (taken
        // as they are recorded) or, where the steps are shorter, their ends.
        let finer = self.t - t_before < self.scenario.solver.output_interval;
        if finer {
            self.system
                .model
                .line_tensions(self.t, &self.x, &mut self.system.ws);
            self.results.track(&self.system, self.t);
        }
        self.break_lines(finer);
        if self.t >= end {
            self.status = Status::Finished;
        }
        &self.status
    }

    /// The earliest break time of a line still whole.
    fn next_break_time(&self) -> Option<f64> {
        self.scenario
            .lines
            .iter()
            .zip(&self.system.model.lines)
            .filter(|(_, m)| m.broken.is_none())
            .filter_map(|(l, _)| l.break_time)
            .reduce(f64::min)
    }

    /// Breaks every whole line whose break time has come (at its top
    /// segment) or one of whose segments carries more than its breaking
    /// load (there), at the state just reached; records each break. The
    /// system's last evaluation holds that state's tensions if `evaluated`.
    fn break_lines(&mut self, evaluated: bool) {
        let whole = |sim: &Self, i: usize| sim.system.model.lines[i].broken.is_none();
        let by_load = (0..self.scenario.lines.len())
            .any(|i| whole(self, i) && self.scenario.lines[i].breaking_load.is_some());
        let by_time = (0..self.scenario.lines.len()).any(|i| {
            whole(self, i)
                && self.scenario.lines[i]
                    .break_time
                    .is_some_and(|b| self.t >= b)
        });
        if !by_load && !by_time {
            return;
        }
        if !evaluated {
            self.system
                .model
                .line_tensions(self.t, &self.x, &mut self.system.ws);
        }
        let mut any = false;
        for i in 0..self.scenario.lines.len() {
            if !whole(self, i) {
                continue;
            }
            let line = &self.scenario.lines[i];
            let tensions = &self.system.ws.line_loads(i).tension;
            let event = if line.break_time.is_some_and(|b| self.t >= b) {
                Some((1, tensions[0], BreakCause::Time))
            } else if let Some(mbl) = line.breaking_load {
                tensions
                    .iter()
                    .position(|&f| f > mbl)
                    .map(|k| (k + 1, tensions[k], BreakCause::Overload))
            } else {
                None
            };
            if let Some((segment, tension, cause)) = event {
                self.results.breaks.push(LineBreak {
                    line: i,
                    time: self.t,
                    segment,
                    tension,
                    cause,
                });
                self.system.model.break_line(i, segment);
                any = true;
            }
        }
        if any {
            // The forces jump: no slope or Jacobian from before is valid.
            self.integrator.reset();
        }
    }

    /// Records every output time in the step just taken from `t0`. Inside
    /// the step the state is interpolated from the step's two end states
    /// alone (see `kinematic_hermite`): no derivative evaluation, so a stiff
    /// mode the step has damped cannot come back through a slope. Each
    /// interpolated state passes the same checks as a step's end.
    fn record_within(&mut self, t0: f64) -> Result<(), (f64, Fault)> {
        let t1 = self.t;
        let h = t1 - t0;
        while self.next_output_due(t1) {
            let tk = self.output_time(self.next_output);
            if tk >= t1 || h <= 0.0 {
                self.record_output(t1, Recorded::StepEnd)?;
            } else {
                kinematic_hermite(
                    &self.last_good,
                    &self.x,
                    h,
                    (tk - t0) / h,
                    &mut self.between,
                );
                self.record_output(tk, Recorded::Between)?;
            }
        }
        Ok(())
    }

    /// Records output `next_output` at time `t` from the step's end state or
    /// the interpolated one, after checking it; a failure carries its time.
    fn record_output(&mut self, t: f64, which: Recorded) -> Result<(), (f64, Fault)> {
        let x = match which {
            Recorded::StepEnd => &self.x,
            Recorded::Between => &self.between,
        };
        if which == Recorded::Between {
            self.check_state(x).map_err(|f| (t, f))?;
        }
        self.results
            .record(&mut self.system, t, x)
            .map_err(|r| (t, Fault::NotFinite(r)))?;
        self.next_output += 1;
        Ok(())
    }

    fn next_output_due(&self, t: f64) -> bool {
        let last =
            (self.scenario.solver.duration / self.scenario.solver.output_interval).ceil() as usize;
        self.next_output <= last
            && self.output_time(self.next_output) <= t + 1e-9 * t.abs().max(1.0)
    }

    /// Advances until simulated time `t_target` (capped at the duration),
    /// recording every output time passed. Returns the status.
    pub fn advance(&mut self, t_target: f64) -> &Status {
        let target = t_target.min(self.scenario.solver.duration);
        while self.status == Status::Running && self.t < target {
            self.step();
        }
        &self.status
    }

    /// The buoy's pose and every line's points and segment tensions at the
    /// current state, for drawing.
    pub fn live_frame(&mut self) -> Frame {
        self.scratch.resize(self.system.model.dof(), 0.0);
        self.system
            .generalized_forces(self.t, &self.x, &mut self.scratch);
        let pose = self.system.model.body_pose(self.t, &self.x);
        let lines = (0..self.system.model.lines.len())
            .map(|i| LineFrame {
                points: self
                    .system
                    .ws
                    .line_points(i)
                    .iter()
                    .map(|p| [p.x, p.y])
                    .collect(),
                tension: self.system.ws.line_loads(i).tension.clone(),
                broken: self.system.model.lines[i].broken,
            })
            .collect();
        Frame {
            t: self.t,
            body: [pose.x, pose.y, pose.z],
            lines,
        }
    }

    /// The forces at the current state, each where it acts (for the page's
    /// arrows): every line's pull on the buoy at its fairlead and on its far
    /// end, and the buoy's weight, buoyancy, drag and fluid inertia.
    pub fn live_forces(&mut self) -> Forces {
        self.scratch.resize(self.system.model.dof(), 0.0);
        self.system
            .generalized_forces(self.t, &self.x, &mut self.scratch);
        let pose = self.system.model.body_pose(self.t, &self.x);
        let parts = self
            .system
            .model
            .body_force_parts(self.t, &self.x, &mut self.system.ws);
        let at = |v: nalgebra::Vector2<f64>| [v.x, v.y];
        let lines = (0..self.system.model.lines.len())
            .map(|i| {
                let points = self.system.ws.line_points(i);
                let force = &self.system.ws.line_loads(i).force;
                let last = points.len() - 1;
                LineEnds {
                    fairlead: [at(points[0]), at(force[0])],
                    anchor: [at(points[last]), at(force[last])],
                }
            })
            .collect();
        let env = &self.scenario.environment;
        let mut points = Vec::new();
        for (i, line) in self.system.model.lines.iter().enumerate() {
            let positions = self.system.ws.line_points(i);
            let depths = &self.system.ws.line_loads(i).submergence;
            for o in line
                .objects
                .iter()
                .filter(|o| o.mass > 0.0 || o.volume > 0.0)
            {
                let lift = o.lift(env.water_density, env.gravity, depths[o.node]);
                points.push(PointLoad {
                    line: i,
                    at: at(positions[o.node]),
                    force: [0.0, lift],
                });
            }
        }
        Forces {
            centre_of_mass: [pose.x, pose.y],
            centre_of_buoyancy: at(parts.centre_of_buoyancy),
            weight: at(parts.weight),
            buoyancy: at(parts.buoyancy),
            drag: at(parts.drag),
            fluid_inertia: at(parts.fluid_inertia + parts.wave_pressure),
            lines,
            points,
        }
    }

    /// Whether `scenario` is this run's but for its waves and current (so
    /// that [`Simulation::change_sea`] can go on with it).
    pub fn differs_only_in_sea(&self, scenario: &Scenario) -> bool {
        let mut same = scenario.clone();
        same.waves = self.scenario.waves.clone();
        same.current = self.scenario.current.clone();
        same == self.scenario
    }

    /// Goes on from the present state in another sea — `scenario`'s waves
    /// and current, everything else as it is — as a lesson's controls
    /// change them while it runs. The next step starts afresh.
    pub fn change_sea(&mut self, scenario: &Scenario) -> Result<(), SimError> {
        let mut s = self.scenario.clone();
        s.waves = scenario.waves.clone();
        s.current = scenario.current.clone();
        crate::check::validate(&s).map_err(SimError::Invalid)?;
        self.system.model.sea = crate::physics::system::sea_of(&s);
        self.scenario = s;
        self.integrator.reset();
        Ok(())
    }

    /// The recorded frame at output `index` of `results`.
    pub fn recorded_frame(r: &Results, index: usize) -> Frame {
        let lines = (0..r.lines.len())
            .map(|l| LineFrame {
                points: r
                    .frame(index, l)
                    .chunks(2)
                    .map(|p| [f64::from(p[0]), f64::from(p[1])])
                    .collect(),
                tension: r
                    .segment_tensions(index, l)
                    .iter()
                    .map(|&v| f64::from(v))
                    .collect(),
                broken: r.broken_segment(l, r.time[index]),
            })
            .collect();
        Frame {
            t: r.time[index],
            body: [r.body[0][index], r.body[1][index], r.body[2][index]],
            lines,
        }
    }

    /// Runs to the end of the scenario's duration.
    pub fn run(&mut self) -> Result<(), SimError> {
        match self.advance(f64::INFINITY).clone() {
            Status::Failed(e) => Err(e),
            _ => Ok(()),
        }
    }
}

#[cfg(test)]
mod tests {
    use super::kinematic_hermite;

    /// Cubic motion q(t) = a + bt + ct² + dt³ (u = q') is reproduced exactly
    /// inside a step from its two ends.
    #[test]
    fn the_interpolant_is_exact_for_cubic_motion() {
        let motion = |t: f64| {
            let (a, b, c, d) = (1.5, -2.0, 0.75, 3.0);
            (
                a + b * t + c * t * t + d * t * t * t,
                b + 2.0 * c * t + 3.0 * d * t * t,
            )
        };
        let (t0, h) = (0.3, 0.4);
        let (q0, u0) = motion(t0);
        let (q1, u1) = motion(t0 + h);
        let mut out = [0.0; 2];
        for s in [0.0, 0.1, 0.5, 0.77, 1.0] {
            kinematic_hermite(&[q0, u0], &[q1, u1], h, s, &mut out);
            let (q, u) = motion(t0 + s * h);
            assert!(
                (out[0] - q).abs() < 1e-13,
                "q at s = {s}: {} vs {q}",
                out[0]
            );
            assert!(
                (out[1] - u).abs() < 1e-12,
                "u at s = {s}: {} vs {u}",
                out[1]
            );
        }
    }
}
