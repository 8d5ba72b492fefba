//! Static equilibrium of the buoy and its lines (docs/model.md, "Statics": all forces with
//! every velocity zero, in still water with the current).
//!
//! The residual is the system's own generalised force vector at rest, so the
//! statics cannot drift from the dynamics. The solve:
//!
//! 1. **Nested iteration.** A line with more than 24 masses is
//!    first solved with four times fewer; that shape, interpolated
//!    along the line, starts Newton's method on the finer level (a level
//!    halfway is inserted when that fails). The coarse solution already
//!    knows which parts of each line are taut, slack or on the seabed, and
//!    what the current does to them, which no closed form does.
//! 2. **From closed forms** (the coarsest level, or a finer one whose
//!    refinement failed): the buoy settled with every line replaced by its
//!    exact elastic catenary with touchdown on a frictionless seabed
//!    ([`MooringCatenary`]) — a 3-unknown Newton solve, where a buoy that
//!    cannot float, or that its lines drag under, is found and named with
//!    its forces — and the lumped masses placed on those catenaries. When
//!    Newton stalls from there (a near-inextensible line, a slack chain
//!    pushed by the current), a homotopy takes over: every line starts soft
//!    enough to stretch 2% under its own weight, with the slack–taut and
//!    seabed kinks rounded, and stiffens and sharpens stage by stage to the
//!    model itself, a failed stage being halved.
//! 3. **Newton's method** on the whole lumped system: the springs' Jacobian
//!    analytic, the rest by finite differences in a few colour groups,
//!    solved in O(masses); a non-monotone line search and
//!    Levenberg–Marquardt damping.
//!
//! Every loop has a bound. A solve that does not converge is an error that
//! names the largest out-of-balance force, never an answer; a converged one
//! is checked for physics (the hull clear of the seabed, no line stretched
//! to twice its length), a held buoy's pose before any solve.

use nalgebra::{Matrix3, Vector2, Vector3};

use super::blocks::BlockMatrix;

use crate::catenary::{LineShape, MooringCatenary};
use crate::physics::body::BodyModel;
use crate::physics::fluid::SeaMemo;
use crate::physics::{Model, Workspace};

/// Why no equilibrium was found.
#[derive(Clone, Debug, PartialEq, thiserror::Error)]
pub enum StaticError {
    #[error(
        "the static solver did not converge after {iterations} iterations (from the closed-form start, the largest out-of-balance force is {residual:.3e} N at {worst}). {why}"
    )]
    NotConverged {
        iterations: usize,
        residual: f64,
        worst: String,
        /// The likely physical reason, in words, and what to change.
        why: String,
    },
    #[error(
        "the buoy cannot float: it weighs {:.4} MN but displaces only {:.4} MN fully submerged. Lower buoy.mass, or enlarge the buoy (diameter, height)",
        weight / 1e6, buoyancy / 1e6
    )]
    Sinks { weight: f64, buoyancy: f64 },
    #[error(
        "the lines drag the buoy under: fully submerged they pull it down with {:.4} MN, more than its reserve buoyancy of {:.4} MN (full buoyancy {:.4} MN less its weight {:.4} MN), so it would sink to the seabed. Lighten or lengthen the lines, or enlarge the buoy",
        pull / 1e6, (buoyancy - weight) / 1e6, buoyancy / 1e6, weight / 1e6
    )]
    PulledUnder {
        pull: f64,
        buoyancy: f64,
        weight: f64,
    },
    #[error(
        "the buoy's hull would reach {:.3} m into the seabed (its lowest point at z = {:.3} m): the water ({depth} m) is too shallow for it. Deepen environment.depth or raise buoy.position.z",
        -lowest, lowest
    )]
    HullInSeabed { lowest: f64, depth: f64 },
    #[error(
        "the water ({depth} m) is too shallow for the buoy: with its lines' pull it floats at a draft of {needed:.3} m and would rest on the seabed. Deepen environment.depth, or lighten the buoy"
    )]
    Aground { needed: f64, depth: f64 },
    #[error(
        "the buoy capsizes: with its lines' pull it settles no nearer its start (θ = {start:.3} rad) than θ = {theta:.3} rad, {:.0}° from it, its deck under water. Move the fairleads (lines[*].attachment) towards or below G, or lower G (buoy.gk)",
        (theta - start).abs().to_degrees()
    )]
    Capsized { theta: f64, start: f64 },
    #[error(
        "the buoy is unstable where its lines hold it (θ = {theta:.3} rad): a small roll or offset from there grows, its restoring stiffness with the lines' pull being negative, so it would capsize or drift off. Lower G (buoy.gk), move the fairleads (lines[*].attachment) below G, or widen the buoy"
    )]
    Unstable { theta: f64 },
    #[error(
        "line {line}'s mass {mass} would rest {} m into the seabed, more than {:.0}% of the water depth ({limit:.3} m): the seabed is too soft for the line. Raise environment.seabed.stiffness",
        if *sunk < 1e4 { format!("{sunk:.3}") } else { format!("{sunk:.3e}") },
        100.0 * crate::physics::seabed::MAX_SINK_FRACTION
    )]
    SunkInSeabed {
        line: usize,
        mass: usize,
        sunk: f64,
        limit: f64,
    },
    #[error(
        "line {line} would carry {tension:.3e} N in segment {segment}, a stress of {stress:.3e} Pa: no material holds more than {:.0e} Pa (the strongest fibres break below 7e9 Pa), so the line would have broken. Lengthen the line, move its anchor closer, or lower its modulus",
        MAX_STRESS
    )]
    BeyondStrength {
        line: usize,
        segment: usize,
        tension: f64,
        stress: f64,
    },
    #[error(
        "line {line} would have to stretch {:.0}% to reach its anchor from the buoy ({where_}): it is far too short or too soft for the distance. Lengthen it, move its anchor closer, or raise its modulus",
        100.0 * (stretch - 1.0)
    )]
    Overstretched {
        line: usize,
        stretch: f64,
        where_: String,
    },
}

/// A converged equilibrium.
#[derive(Clone, Debug, PartialEq)]
pub struct StaticSolution {
    /// Full state `[q, u]` with `u = 0`.
    pub state: Vec<f64>,
    /// Newton iterations over all stages (buoy-on-catenaries iterations included).
    pub iterations: usize,
    /// Largest out-of-balance generalised force (N or N·m).
    pub residual: f64,
}

/// Settings of the static solve.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct StaticOptions {
    /// Newton iterations allowed per stage.
    pub max_iterations: usize,
    /// Converged when every residual is below `tolerance` times its scale
    /// (a lumped mass's weight for a mass, the buoy's weight for the body).
    pub tolerance: f64,
}

impl Default for StaticOptions {
    fn default() -> Self {
        StaticOptions {
            max_iterations: 25,
            tolerance: 1e-7,
        }
    }
}

/// The smallest Levenberg–Marquardt damping, in each row's force scale per
/// metre: it keeps a direction in which nothing pushes (a slack chain's
/// masses on the seabed) from a zero pivot, and is negligible beside any
/// real stiffness (a taut segment's is many thousand times larger).
const MU_FLOOR: f64 = 1e-3;

/// Newton is stalled when its merit has not halved in this many iterations…
const STALL_WINDOW: usize = 10;
/// … and its residual is then accepted if below this fraction of each
/// row's scale (a lumped mass's weight, the buoy's).
const STALL_FRACTION: f64 = 1e-3;

/// How many past merits the line search compares with.
const NONMONOTONE_MEMORY: usize = 6;

/// How far from its start the buoy's roll may settle (rad): just short of a
/// right angle, beyond which it has capsized.
const MAX_ROLL: f64 = 0.49 * std::f64::consts::PI;

/// An axial stress (Pa) that no mooring material holds: the strongest
/// fibres (carbon, HMPE) break below 7 GPa, steel wire near 2 GPa. A static
/// answer beyond it is a line that would have broken.
pub const MAX_STRESS: f64 = 1e10;

/// A stretch beyond which a line is refused (twice its length), as the
/// dynamics refuse it.
pub const MAX_STRETCH: f64 = 2.0;

/// Newton's Jacobian in its two parts: the springs' (analytic, every
/// iteration) and the rest's (finite differences, refreshed only when the
/// seabed contacts change, a step is refused, or every `REST_REFRESH`
/// iterations: drag, buoyancy and the seabed vary slowly between kinks).
struct JacobianParts {
    springs: BlockMatrix,
    unused: BlockMatrix,
    rest: BlockMatrix,
    total: BlockMatrix,
}

/// Iterations between refreshes of the Jacobian's finite-difference part.
const REST_REFRESH: usize = 8;

struct Solver<'a> {
    sys: &'a mut Model,
    ws: Workspace,
    hold_body: bool,
    scale: Vec<f64>,
    x: Vec<f64>,
}

impl Solver<'_> {
    fn residual(&mut self, q: &[f64], out: &mut Vec<f64>) {
        let m = self.sys.dof();
        self.x[..m].copy_from_slice(q);
        self.x[m..].iter_mut().for_each(|v| *v = 0.0);
        out.resize(m, 0.0);
        self.sys.generalized_forces(0.0, &self.x, &mut self.ws, out);
        if self.hold_body {
            out[..3].iter_mut().for_each(|v| *v = 0.0);
        }
    }

    fn merit(&self, r: &[f64]) -> f64 {
        r.iter()
            .zip(&self.scale)
            .map(|(v, s)| (v / s).powi(2))
            .sum::<f64>()
            .sqrt()
    }

    fn worst(&self, r: &[f64]) -> (f64, usize) {
        r.iter()
            .zip(&self.scale)
            .enumerate()
            .map(|(i, (v, s))| ((v / s).abs(), i))
            .fold((0.0, 0), |a, b| if b.0 > a.0 { b } else { a })
    }

    /// The Jacobian of the residual at `q`, into `jac`: the axial springs
    /// analytically (finite differences of a stiff line's forces would drown
    /// its transverse stiffness, tension / length, in rounding noise), every
    /// other force by finite differences with the springs taken out.
    fn jacobian(&mut self, q: &[f64], parts: &mut JacobianParts, refresh_rest: bool) {
        let mut r0 = Vec::new();
        self.residual(q, &mut r0);
        parts
            .springs
            .fill_spring_jacobian(&mut parts.unused, (self.sys, &self.ws), 0.0, &self.x);
        if refresh_rest {
            let stiffness: Vec<f64> = self.sys.lines.iter().map(|l| l.seg_stiffness).collect();
            self.sys
                .lines
                .iter_mut()
                .for_each(|l| l.seg_stiffness = 0.0);
            self.residual(q, &mut r0);
            let hold = self.hold_body;
            parts
                .rest
                .fill_finite_difference(q, &r0, 1e-9, hold, true, |v, out| self.residual(v, out));
            self.sys
                .lines
                .iter_mut()
                .zip(&stiffness)
                .for_each(|(l, k)| l.seg_stiffness = *k);
        }
        parts
            .total
            .assign_sum(&[(1.0, &parts.rest), (1.0, &parts.springs)]);
    }

    /// Which lumped masses are in the seabed at `q`: the kink of the
    /// contact force that the finite-difference part of the Jacobian holds.
    fn contacts(&self, q: &[f64]) -> Vec<bool> {
        let layout = self.sys.layout();
        (0..layout.lines())
            .flat_map(|i| (0..layout.masses(i)).map(move |k| layout.node(q, i, k).y < 0.0))
            .collect()
    }

    /// Solves (−J + μ D) δ = r, D = diag(scale_i / 1 m): damping isotropic in
    /// each mass, so that it slows the stiff axial directions no more than
    /// the soft transverse ones.
    fn solve(&self, jac: &BlockMatrix, r: &[f64], mu: f64) -> Option<Vec<f64>> {
        let mut a = jac.clone();
        a.assign_sum(&[(-1.0, jac)]);
        let d: Vec<f64> = self.scale.iter().map(|s| mu * s).collect();
        a.add_diagonal(&d);
        let mut delta = vec![0.0; r.len()];
        a.solve(r, self.hold_body, &mut delta)?;
        delta.iter().all(|v| v.is_finite()).then_some(delta)
    }

    /// Sets every line's stiffness to `factor` times its real one (never
    /// softer than its own floor `soft`).
    fn set_stiffness(&mut self, real: &[f64], soft: &[f64], factor: f64) {
        for (i, l) in self.sys.lines.iter_mut().enumerate() {
            l.seg_stiffness = real[i] * factor.max(soft[i]);
        }
    }
}

/// Line `i` of `system` as a closed-form catenary from its anchor to its
/// fairlead with the body at `pose`: the shape, the anchor, and the sign of
/// the fairlead's side (+1 when it lies at larger x than the anchor).
fn line_shape(system: &Model, i: usize, pose: &Vector3<f64>) -> (LineShape, Vector2<f64>, f64) {
    let line = &system.lines[i];
    let (top, _) = BodyModel::point(pose, &line.attachment);
    let (anchor, _, _) = line.far_end(0.0);
    let length = line.seg_length * (line.n as f64 + 1.0);
    let weight = (line.mass_per_length - system.sea.density * line.area) * system.sea.gravity;
    let ea = line.seg_stiffness * line.seg_length;
    let catenary = MooringCatenary {
        length,
        weight,
        ea,
        seabed: anchor.y <= 1e-9 * length,
    };
    let sign = if top.x >= anchor.x { 1.0 } else { -1.0 };
    (
        catenary.shape((top.x - anchor.x).abs(), top.y - anchor.y),
        anchor,
        sign,
    )
}

/// A first guess for the static solver: the buoy at `pose`, at rest, and each
/// line's masses on its closed-form catenary between its ends (Irvine's
/// elastic one when fully suspended, with a frictionless grounded part when
/// it touches down, hanging slack when it cannot be taut), grounded masses
/// sunk to where the seabed carries their weight.
pub fn initial_guess(system: &Model, pose: Vector3<f64>) -> Vec<f64> {
    let m = system.dof();
    let mut x = vec![0.0; 2 * m];
    x[0] = pose.x;
    x[1] = pose.y;
    x[2] = pose.z;
    place_lines(system, &pose, &mut x);
    x
}

/// How deep a lumped mass of `line` resting on the seabed sinks into it:
/// its weight in water over the seabed's stiffness (m; negative for a
/// buoyant line).
fn resting_sink(system: &Model, line: &crate::physics::line::LineModel) -> f64 {
    let weight = (line.mass_per_length - system.sea.density * line.area) * system.sea.gravity;
    weight * line.seg_length / system.seabed.stiffness
}

/// The buoy's buoyancy fully submerged (N).
fn full_buoyancy(system: &Model) -> f64 {
    let body = &system.body;
    system.sea.density * system.sea.gravity * body.base_area() * body.height
}

/// Puts every line's masses of `q` on its catenary with the body at `pose`.
fn place_lines(system: &Model, pose: &Vector3<f64>, q: &mut [f64]) {
    for (i, line) in system.lines.iter().enumerate() {
        let (shape, anchor, sign) = line_shape(system, i, pose);
        let sink = resting_sink(system, line).max(0.0);
        let length = line.seg_length * (line.n as f64 + 1.0);
        for k in 0..line.n {
            let (x, z) = shape.point(length - (k + 1) as f64 * line.seg_length);
            let z = if z <= 0.0 && anchor.y <= 0.0 {
                z - sink
            } else {
                z
            };
            let at = Vector2::new(anchor.x + sign * x, anchor.y + z);
            system.layout().set_node(q, i, k, at);
        }
    }
}

/// A seabed too soft for the lines with the body at `pose`: a mass their
/// catenaries lay on it would sink its weight in water over the seabed's
/// stiffness, deeper than the run allows.
fn check_grounded_sink(system: &Model, pose: &Vector3<f64>) -> Result<(), StaticError> {
    let limit = crate::physics::seabed::MAX_SINK_FRACTION * system.sea.depth;
    for (i, line) in system.lines.iter().enumerate() {
        let sink = resting_sink(system, line);
        if sink <= limit {
            continue;
        }
        let (shape, anchor, _) = line_shape(system, i, pose);
        let length = line.seg_length * (line.n as f64 + 1.0);
        let grounded = (0..line.n).find(|&k| {
            anchor.y <= 0.0 && shape.point(length - (k + 1) as f64 * line.seg_length).1 <= 0.0
        });
        if let Some(k) = grounded {
            return Err(StaticError::SunkInSeabed {
                line: i + 1,
                mass: k + 1,
                sunk: sink,
                limit,
            });
        }
    }
    Ok(())
}

/// The generalised force on the buoy at `pose` with every line replaced by
/// its catenary, and the vertical pull of the lines alone (in still water,
/// which needs no sea memo).
fn body_on_catenaries(system: &Model, pose: &Vector3<f64>) -> (Vector3<f64>, f64) {
    let memo = &mut SeaMemo::default();
    let mut f = system
        .body
        .loads(&system.sea, memo, 0.0, pose, &Vector3::zeros())
        .force;
    let mut pull = 0.0;
    for (i, line) in system.lines.iter().enumerate() {
        let (shape, _, sign) = line_shape(system, i, pose);
        let (_, dp0) = BodyModel::point(pose, &line.attachment);
        let force = Vector2::new(-sign * shape.horizontal, -shape.vertical);
        f += Vector3::new(force.x, force.y, force.dot(&dp0));
        pull -= force.y;
    }
    (f, pull)
}

/// How a search for the buoy's pose weighs and bounds its moves.
struct PoseSearch {
    /// Each generalised force's scale (N, N, N·m).
    scale: Vector3<f64>,
    /// The largest move of each coordinate in one step (m, m, rad).
    limit: Vector3<f64>,
    /// The lowest z of G that keeps the hull clear of the seabed (m).
    lowest_z: f64,
    /// The roll it starts from (rad).
    start_roll: f64,
    /// The Jacobian's relative difference step: the force's own rounding
    /// (or its solver's tolerance) over it must stay far below the
    /// stiffness.
    step: f64,
    /// How many past merits a step is measured against (1: it must
    /// lower the last): more lets a kinked force be crossed.
    memory: usize,
}

impl PoseSearch {
    fn of(system: &Model, start: &Vector3<f64>) -> PoseSearch {
        let body = &system.body;
        let g = system.sea.gravity;
        let force = full_buoyancy(system).max(body.mass * g);
        PoseSearch {
            scale: Vector3::new(1.0, 1.0, body.diameter.max(body.height)) * force,
            limit: Vector3::new(
                0.25 * body.diameter.max(1.0),
                0.25 * body.height.max(1.0),
                0.2,
            ),
            lowest_z: body.gk + 1e-6,
            start_roll: start.z,
            step: 1e-7,
            memory: 1,
        }
    }

    fn merit(&self, r: &Vector3<f64>) -> f64 {
        r.component_div(&self.scale).norm()
    }

    /// The symmetric part of a stiffness, each row and column divided by
    /// the root of its scale: definite exactly when the stiffness is.
    fn symmetric_part(&self, k: &Matrix3<f64>) -> Matrix3<f64> {
        Matrix3::from_fn(|i, j| {
            0.5 * (k[(i, j)] + k[(j, i)]) / (self.scale[i] * self.scale[j]).sqrt()
        })
    }

    /// The hull clear of the seabed, and never rolled a right angle or more
    /// from the start (upside down is an equilibrium of a cylinder too).
    fn bound(&self, mut q: Vector3<f64>) -> Vector3<f64> {
        q.y = q.y.max(self.lowest_z);
        q.z =
            q.z.clamp(self.start_roll - MAX_ROLL, self.start_roll + MAX_ROLL);
        q
    }

    /// Damped Newton on (x, z, θ) from `start` until the scaled force is
    /// below `tolerance` or no step helps: the pose, its force, and the
    /// iterations. `force` may fail at a pose (`None`): that trial is
    /// refused. The damped stiffness is kept positive definite, so that
    /// every step goes where the forces push and the search ends at a
    /// stable balance, not any (a Newton step can climb to one that rolls
    /// the buoy over).
    fn settle(
        &self,
        force: &mut impl FnMut(&Vector3<f64>) -> Option<Vector3<f64>>,
        start: Vector3<f64>,
        max_iterations: usize,
        tolerance: f64,
    ) -> Option<(Vector3<f64>, Vector3<f64>, usize)> {
        let mut q = self.bound(start);
        let mut r = force(&q)?;
        let mut mu = 0.0f64;
        let mut iterations = 0;
        let mut recent = std::collections::VecDeque::from([self.merit(&r)]);
        while iterations < max_iterations && self.merit(&r) > tolerance {
            iterations += 1;
            let Some(jac) = pose_jacobian(force, &q, &r, self.step) else {
                break;
            };
            let mut accepted = false;
            while !accepted && mu <= 1e12 {
                let damped = -jac
                    + Matrix3::from_diagonal(&Vector3::from_fn(|i, _| {
                        mu * jac[(i, i)].abs().max(self.scale[i] * 1e-3)
                    }));
                let delta = self.symmetric_part(&damped).cholesky().and_then(|_| {
                    damped
                        .lu()
                        .solve(&r)
                        .filter(|d| d.iter().all(|v| v.is_finite()))
                });
                let Some(delta) = delta else {
                    mu = (mu * 10.0).max(1e-6);
                    continue;
                };
                let biggest = delta.component_div(&self.limit).abs().max();
                let full = if biggest > 1.0 { 1.0 / biggest } else { 1.0 };
                let mut alpha = full;
                for _ in 0..30 {
                    let trial = self.bound(q + delta * alpha);
                    if let Some(rt) = force(&trial) {
                        let reference = recent.iter().copied().fold(0.0, f64::max);
                        if self.merit(&rt) < reference * (1.0 - 1e-4 * alpha) {
                            (q, r, accepted) = (trial, rt, true);
                            recent.push_back(self.merit(&r));
                            if recent.len() > self.memory {
                                recent.pop_front();
                            }
                            break;
                        }
                    }
                    alpha *= 0.5;
                }
                mu = match (accepted, alpha == full) {
                    (true, true) => mu * 0.1,
                    (true, false) => mu,
                    (false, _) => (mu * 10.0).max(1e-6),
                };
                mu = if mu < 1e-9 { 0.0 } else { mu };
            }
            if !accepted {
                break;
            }
        }
        Some((q, r, iterations))
    }
}

/// Step 1: the buoy's pose in equilibrium with its lines as catenaries,
/// from `start`. The hull is kept clear of the seabed; a buoy held there
/// by a net downward force is dragged under.
fn settle_body(system: &Model, start: Vector3<f64>) -> Result<(Vector3<f64>, usize), StaticError> {
    let body = &system.body;
    let (rho, g) = (system.sea.density, system.sea.gravity);
    let buoyancy = full_buoyancy(system);
    let weight = body.mass * g;
    let search = PoseSearch::of(system, &start);
    let mut force = |q: &Vector3<f64>| Some(body_on_catenaries(system, q).0);
    let (q, r, iterations) = search
        .settle(&mut force, start, 200, 1e-12)
        .expect("the catenaries' force exists at every pose");
    if search.merit(&r) > 1e-6 {
        if let Some(e) = pulled_under(system, &q) {
            return Err(e);
        }
    }
    // Held on the seabed by a downward force: no floating equilibrium.
    let lowest_z = search.lowest_z;
    if q.y <= lowest_z * (1.0 + 1e-9) + 1e-9 && r.y < 0.0 {
        let draft = system.sea.depth - q.y + body.gk;
        if draft < body.height {
            // Resting on the seabed before it is even fully submerged.
            let (_, pull) = body_on_catenaries(system, &q);
            let needed = ((weight + pull) / (rho * g * body.base_area())).min(body.height);
            return Err(StaticError::Aground {
                needed,
                depth: system.sea.depth,
            });
        }
        let mut submerged = q;
        submerged.y = system.sea.depth + body.gk - body.height;
        let (_, pull) = body_on_catenaries(system, &submerged);
        return Err(StaticError::PulledUnder {
            pull,
            buoyancy,
            weight,
        });
    }
    Ok((q, iterations))
}

/// The lines drag the buoy under when, just submerged, it is still pulled
/// down wherever it is put: at `pose`'s x or above any anchor (where a line
/// pulls least), at `pose`'s roll. The error that says so, if they do,
/// with the least pull.
fn pulled_under(system: &Model, pose: &Vector3<f64>) -> Option<StaticError> {
    let body = &system.body;
    let g = system.sea.gravity;
    let places = std::iter::once(pose.x).chain(system.lines.iter().map(|l| l.anchor.x));
    let mut least: Option<f64> = None;
    for x in places {
        let submerged = Vector3::new(x, system.sea.depth + body.gk - body.height, pose.z);
        let (force, pull) = body_on_catenaries(system, &submerged);
        if force.y >= 0.0 {
            return None;
        }
        least = Some(least.map_or(pull, |p| p.min(pull)));
    }
    least.map(|pull| StaticError::PulledUnder {
        pull,
        buoyancy: full_buoyancy(system),
        weight: body.mass * g,
    })
}

/// A balance that a small push moves away from is no answer: released
/// there the buoy would capsize or drift off. Judged on the buoy's
/// stiffness at `pose` with its lines as catenaries, whose sign the lumped
/// lines share.
fn check_stable(system: &Model, pose: &Vector3<f64>) -> Result<(), StaticError> {
    let search = PoseSearch::of(system, pose);
    let mut force = |q: &Vector3<f64>| Some(body_on_catenaries(system, q).0);
    let here = body_on_catenaries(system, pose).0;
    let stiffness =
        -pose_jacobian(&mut force, pose, &here, search.step).expect("defined at every pose");
    let eigen = search.symmetric_part(&stiffness).symmetric_eigenvalues();
    if eigen.min() < -1e-6 * eigen.abs().max() {
        return Err(StaticError::Unstable { theta: pose.z });
    }
    Ok(())
}

/// The Jacobian of the generalised force `residual` on the buoy at pose
/// `q` (where it is `r`), by forward differences.
/// `step` is the relative difference step (an absolute one in radians).
fn pose_jacobian(
    force: &mut impl FnMut(&Vector3<f64>) -> Option<Vector3<f64>>,
    q: &Vector3<f64>,
    r: &Vector3<f64>,
    step: f64,
) -> Option<Matrix3<f64>> {
    let mut jac = Matrix3::zeros();
    for j in 0..3 {
        let h = if j == 2 {
            step
        } else {
            step * q[j].abs().max(1.0)
        };
        let mut qp = *q;
        qp[j] += h;
        jac.set_column(j, &((force(&qp)? - r) / h));
    }
    Some(jac)
}

impl Solver<'_> {
    /// Newton with backtracking line search and Levenberg–Marquardt damping,
    /// at most `max_iter` iterations. `Ok` with the iterations used once
    /// converged; `Err` with them when it stalls or runs out of iterations.
    fn newton(
        &mut self,
        q: &mut Vec<f64>,
        max_iter: usize,
        tol: &[f64],
        max_move: &[f64],
    ) -> Result<usize, usize> {
        let mut r = Vec::new();
        self.residual(q, &mut r);
        let mut merit = self.merit(&r);
        let mut mu = MU_FLOOR;
        let mut trial_r = Vec::new();
        let zero = BlockMatrix::zeros(self.sys);
        let mut parts = JacobianParts {
            springs: zero.clone(),
            unused: zero.clone(),
            rest: zero.clone(),
            total: zero,
        };
        let (mut since_refresh, mut contacts, mut refused) = (usize::MAX, Vec::new(), false);
        // Non-monotone line search (Grippo et al.): a step is measured
        // against the worst of the last few merits, so that a kink crossed
        // on the way to the solution does not stall the iteration.
        let mut recent = std::collections::VecDeque::from([merit]);
        let mut history = Vec::with_capacity(max_iter);
        for iter in 0..max_iter {
            if r.iter().zip(tol).all(|(v, t)| v.abs() <= *t) && q.iter().all(|v| v.is_finite()) {
                return Ok(iter);
            }
            // Stalled by a kink (a mass that touches the seabed or a
            // segment at the edge of slack, flipping from step to step) when
            // already out of balance by less than STALL_FRACTION of each
            // row's scale (a mass's weight): that is the answer.
            history.push(merit);
            // The buoy's own rows are held to the tolerance: a kink is in a
            // line, and what the buoy is out of balance by would move it.
            let small = r
                .iter()
                .zip(&self.scale)
                .zip(tol)
                .enumerate()
                .all(|(i, ((v, s), t))| v.abs() <= if i < 3 { *t } else { STALL_FRACTION * s });
            if iter >= STALL_WINDOW && merit > 0.5 * history[iter - STALL_WINDOW] && small {
                return Ok(iter);
            }
            let now = self.contacts(q);
            let refresh = refused || since_refresh >= REST_REFRESH || now != contacts;
            self.jacobian(q, &mut parts, refresh);
            since_refresh = if refresh { 1 } else { since_refresh + 1 };
            contacts = now;
            let jac = &parts.total;
            let mut accepted = false;
            let mu_before = mu;
            while !accepted && mu <= 1e12 {
                let Some(delta) = self.solve(jac, &r, mu) else {
                    mu = (mu * 10.0).max(1e-6);
                    continue;
                };
                // Trust region: no coordinate moves more than its `max_move`.
                let biggest = delta
                    .iter()
                    .zip(max_move)
                    .map(|(d, c)| d.abs() / c)
                    .fold(0.0f64, f64::max);
                let full = if biggest > 1.0 { 1.0 / biggest } else { 1.0 };
                let mut alpha = full;
                for _ in 0..12 {
                    let trial: Vec<f64> =
                        q.iter().zip(&delta).map(|(a, d)| a + alpha * d).collect();
                    self.residual(&trial, &mut trial_r);
                    let tm = self.merit(&trial_r);
                    let reference = recent.iter().copied().fold(merit, f64::max);
                    if tm.is_finite() && tm < reference * (1.0 - 1e-4 * alpha) {
                        *q = trial;
                        std::mem::swap(&mut r, &mut trial_r);
                        merit = tm;
                        recent.push_back(tm);
                        if recent.len() > NONMONOTONE_MEMORY {
                            recent.pop_front();
                        }
                        accepted = true;
                        break;
                    }
                    alpha *= 0.5;
                }
                if accepted {
                    if alpha == full {
                        mu *= 0.1;
                    }
                    mu = mu.max(MU_FLOOR);
                } else {
                    mu = (mu * 10.0).max(1e-6);
                }
            }
            refused = mu > mu_before;
            if !accepted {
                return Err(iter + 1);
            }
        }
        Err(max_iter)
    }
}

/// Static equilibrium of `system` in still water. The buoy starts from the
/// pose in `guess` (a state `[q, u]` or just `q`; the lines' part is not
/// used: each line starts on its catenary). With `hold_body`, or a body in
/// prescribed motion, the body stays where it is (its pose at t = 0) and
/// only the lines are solved.
pub fn solve_static(
    system: &Model,
    guess: &[f64],
    hold_body: bool,
    opts: StaticOptions,
) -> Result<StaticSolution, StaticError> {
    let sys = system.still_water();
    let m = sys.dof();
    let hold_body = hold_body || sys.body_is_prescribed();
    let pose = if sys.body_is_prescribed() {
        sys.body_pose(0.0, &vec![0.0; 2 * m])
    } else {
        Vector3::new(guess[0], guess[1], guess[2])
    };
    if !hold_body {
        check_floats(&sys)?;
    }
    // A held buoy's pose is known: what is impossible there is refused
    // before any solve.
    if hold_body {
        check_hull(&sys, &pose)?;
        check_reach(&sys, &pose)?;
    }
    let (mut q, iterations) = equilibrium(&sys, pose, hold_body, opts)?;
    check_physical(&sys, &q).map_err(|e| match e {
        // A free buoy on the seabed: say why it sank there.
        StaticError::HullInSeabed { .. } if !hold_body => {
            pulled_under(&sys, &Vector3::new(q[0], q[1], q[2])).unwrap_or(e)
        }
        e => e,
    })?;
    if !hold_body && (q[2] - pose.z).abs() >= 0.99 * MAX_ROLL {
        return Err(StaticError::Capsized {
            theta: q[2],
            start: pose.z,
        });
    }
    if !hold_body {
        check_stable(&sys, &Vector3::new(q[0], q[1], q[2]))?;
    }
    let mut r = Vec::new();
    let (scale, _) = scales(&sys);
    let mut sys = sys;
    Solver {
        ws: sys.workspace(),
        sys: &mut sys,
        hold_body,
        scale,
        x: vec![0.0; 2 * m],
    }
    .residual(&q, &mut r);
    let residual = r.iter().fold(0.0f64, |a, v| a.max(v.abs()));
    q.resize(2 * m, 0.0);
    Ok(StaticSolution {
        state: q,
        iterations,
        residual,
    })
}

/// Lines with more masses than this are first solved on a coarser level.
const COARSEST: usize = 24;
/// Newton iterations allowed from an interpolated coarse solution: it is
/// close, but a slack chain's kinks are crossed a few masses at a time.
const REFINE_ITERATIONS: usize = 400;
/// Each coarser level has about this many times fewer masses a line.
const COARSENING: usize = 4;

/// The coordinates `q` of an equilibrium and the Newton iterations it took
/// (over every level and stage).
///
/// Nested iteration: when a line has more than [`COARSEST`] masses the same
/// mooring is solved with [`COARSENING`] times fewer, and its shape,
/// interpolated along the lines, is the start of Newton's method here. The
/// coarse solution already knows which parts of each line are taut, slack
/// or on the seabed, and what the current does to them, which no closed
/// form does; what is left is a correction of a segment's size. When that
/// fails, or on the coarsest level, the full start from the catenaries.
fn equilibrium(
    sys: &Model,
    pose: Vector3<f64>,
    hold_body: bool,
    opts: StaticOptions,
) -> Result<(Vec<f64>, usize), StaticError> {
    let mut iterations = 0;
    if sys.lines.iter().any(|l| l.n > COARSEST) {
        let counts: Vec<usize> = sys
            .lines
            .iter()
            .map(|l| {
                if l.n > COARSEST {
                    l.n.div_ceil(COARSENING).max(COARSEST / 2)
                } else {
                    l.n
                }
            })
            .collect();
        let coarse = sys.with_line_masses(&counts);
        if let Ok((qc, it)) = equilibrium(&coarse, pose, hold_body, opts) {
            iterations += it;
            let (q, it) = refine_to(&coarse, &qc, sys, hold_body, opts);
            iterations += it;
            if let Some(q) = q {
                return Ok((q, iterations));
            }
        }
    }
    let (q, it) = from_catenaries(sys, pose, hold_body, opts)?;
    Ok((q, iterations + it))
}

/// The equilibrium of `fine` by Newton's method from the solution `qc` of
/// its coarser level, interpolated; when that fails, through a level
/// halfway (twice the coarse masses) first. `None` when no route works.
fn refine_to(
    coarse: &Model,
    qc: &[f64],
    fine: &Model,
    hold_body: bool,
    opts: StaticOptions,
) -> (Option<Vec<f64>>, usize) {
    let mut q = refine(coarse, qc, fine);
    let mut sys = fine.clone();
    let (scale, max_move) = scales(&sys);
    let mut solver = Solver {
        ws: sys.workspace(),
        sys: &mut sys,
        hold_body,
        scale,
        x: vec![0.0; 2 * fine.dof()],
    };
    let tol = tolerances(&solver, &q, opts.tolerance);
    let result = solver.newton(&mut q, REFINE_ITERATIONS, &tol, &max_move);
    let mut iterations = match result {
        Ok(it) => return (Some(q), it),
        Err(it) => it,
    };
    let halfway: Vec<usize> = coarse
        .lines
        .iter()
        .zip(&fine.lines)
        .map(|(c, f)| (2 * c.n).min(f.n))
        .collect();
    if halfway.iter().zip(&fine.lines).all(|(h, f)| *h == f.n) {
        return (None, iterations);
    }
    let middle = coarse.with_line_masses(&halfway);
    let (qm, it) = refine_to(coarse, qc, &middle, hold_body, opts);
    iterations += it;
    let Some(qm) = qm else {
        return (None, iterations);
    };
    let (q, it) = refine_to(&middle, &qm, fine, hold_body, opts);
    (q, iterations + it)
}

/// The coordinates of `fine` interpolated from the solution `qc` of its
/// coarse level: the same pose, each mass placed at its arc length along
/// the coarse line's polygon.
fn refine(coarse: &Model, qc: &[f64], fine: &Model) -> Vec<f64> {
    let mut q = vec![0.0; fine.dof()];
    q[..3].copy_from_slice(&qc[..3]);
    let pose = Vector3::new(qc[0], qc[1], qc[2]);
    let pose = if coarse.body_is_prescribed() {
        coarse.body_pose(0.0, &vec![0.0; 2 * coarse.dof()])
    } else {
        pose
    };
    for (i, (cl, fl)) in coarse.lines.iter().zip(&fine.lines).enumerate() {
        let point = |j: usize| -> Vector2<f64> {
            match j {
                0 => BodyModel::point(&pose, &cl.attachment).0,
                j if j > cl.n => cl.far_end(0.0).0,
                j => coarse.layout().node(qc, i, j - 1),
            }
        };
        // Catmull–Rom through the coarse points (mirrored past the ends):
        // a polygon would cut each corner short by more than a taut
        // segment's stretch near touchdown, leaving those segments slack.
        let ghost = |j: isize| -> Vector2<f64> {
            let last = cl.n as isize + 1;
            match j {
                j if j < 0 => point(0) * 2.0 - point(1),
                j if j > last => point(cl.n + 1) * 2.0 - point(cl.n),
                j => point(j as usize),
            }
        };
        for k in 0..fl.n {
            let u = (k + 1) as f64 / (fl.n + 1) as f64 * (cl.n + 1) as f64;
            let j = (u.floor() as usize).min(cl.n) as isize;
            let t = u - j as f64;
            let [p0, p1, p2, p3] = [ghost(j - 1), ghost(j), ghost(j + 1), ghost(j + 2)];
            let p = (p1 * 2.0
                + (p2 - p0) * t
                + (p0 * 2.0 - p1 * 5.0 + p2 * 4.0 - p3) * (t * t)
                + (p1 * 3.0 - p0 - p2 * 3.0 + p3) * (t * t * t))
                * 0.5;
            // A mass resting on the seabed sinks in by its weight over the
            // per-mass stiffness: a finer mass sinks in proportionally less.
            let z = if p.y < 0.0 {
                p.y * fl.seg_length / cl.seg_length
            } else {
                p.y
            };
            fine.layout().set_node(&mut q, i, k, Vector2::new(p.x, z));
        }
    }
    q
}

/// The full start: the buoy settled on the lines' catenaries, the masses
/// placed on them, Newton, and the homotopy when Newton stalls.
fn from_catenaries(
    sys: &Model,
    mut pose: Vector3<f64>,
    hold_body: bool,
    opts: StaticOptions,
) -> Result<(Vec<f64>, usize), StaticError> {
    let mut sys = sys.clone();
    let m = sys.dof();
    let mut iterations = 0;
    if !hold_body {
        let (settled, it) = settle_body(&sys, pose)?;
        pose = settled;
        iterations += it;
    }
    check_grounded_sink(&sys, &pose)?;
    let (scale, max_move) = scales(&sys);
    let real: Vec<f64> = sys.lines.iter().map(|l| l.seg_stiffness).collect();
    let soft = soft_floors(&sys);
    let mut solver = Solver {
        ws: sys.workspace(),
        sys: &mut sys,
        hold_body,
        scale,
        x: vec![0.0; 2 * m],
    };
    let mut q = vec![0.0; m];
    q[..3].copy_from_slice(pose.as_slice());
    // Straight to the real stiffness from the catenaries; the homotopy when
    // that stalls.
    let path = Homotopy {
        real: &real,
        soft: &soft,
        floor: soft.iter().copied().fold(1.0f64, f64::min),
    };
    let direct = attempt(&mut solver, &mut q, &path, 1.0, true, &max_move, opts);
    iterations += match direct {
        Ok(it) | Err(it) => it,
    };
    let converged = direct.is_ok() || {
        let (ok, it) = continuation(&mut solver, &mut q, pose, &path, &max_move, opts);
        iterations += it;
        ok
    };
    path.apply(&mut solver, 1.0);

    if converged {
        return Ok((q, iterations));
    }
    if !hold_body {
        let (found, it) = Condensed::new(solver.sys, opts).solve(pose);
        iterations += it;
        if let Some(found) = found {
            return Ok((found, iterations));
        }
    }
    // Report the out-of-balance force of the closed-form start.
    place_lines(solver.sys, &pose, &mut q);
    let mut r = Vec::new();
    solver.residual(&q, &mut r);
    let (worst, wi) = solver.worst(&r);
    Err(StaticError::NotConverged {
        iterations,
        residual: worst * solver.scale[wi],
        worst: solver.sys.layout().coordinate(wi).to_string(),
        why: diagnosis(solver.sys, &q, hold_body),
    })
}

/// Why a mooring may have no balance the solver can reach, in words, from
/// its closed-form start `q`, and what to change.
fn diagnosis(sys: &Model, q: &[f64], hold_body: bool) -> String {
    let rho = sys.sea.density;
    let advice = if hold_body {
        ""
    } else {
        " To start a run anyway, set solver.start = \"position\": the buoy is held at buoy.position while its lines settle, and the run finds the rest."
    };
    if let Some((i, l)) = sys
        .lines
        .iter()
        .enumerate()
        .find(|(_, l)| l.mass_per_length < rho * l.area)
    {
        return format!(
            "Line {} is lighter than the water it displaces ({:.4} kg/m against {:.4} kg/m): it floats up towards the surface, and a segment lying along the surface has, in this model, all its buoyancy just below it and none just above (its wetted fraction is taken from its ends' depths, not its cross-section), so the masses there find no balance, the buoy free or held. Give lines[{}].mass_per_length above {:.4} kg/m, or a smaller lines[{}].diameter",
            i + 1,
            l.mass_per_length,
            rho * l.area,
            i,
            rho * l.area,
            i
        );
    }
    let current = sys.sea.current.speed_and_shear(0.0).0;
    let layout = sys.layout();
    let grounded =
        (0..layout.lines()).find(|&i| (0..layout.masses(i)).any(|k| layout.node(q, i, k).y <= 0.0));
    if let (Some(i), true) = (grounded, current != 0.0) {
        let length = sys.lines[i].seg_length * (sys.lines[i].n as f64 + 1.0);
        return format!(
            "The current ({current} m/s at the seabed) drags line {}'s part on the seabed, where nothing but its anchor holds it (statics have no friction): the buoy would drift until the line streams from its anchor, up to {length:.0} m away, and no balance was reached on the way.{advice}",
            i + 1
        );
    }
    format!(
        "Newton's method, its homotopy and the search of the buoy's pose all stalled: a line may be near-inextensible and just taut, or sit on a kink of the seabed.{advice}"
    )
}

/// The last resort for a free buoy: its pose searched as on the
/// catenaries (a stable balance nearest the start), but with its lines'
/// lumped masses solved around each pose it tries, the buoy held there
/// (each from the last pose's lines). The lines then carry what no closed
/// form has — the current's drag, a chain swept past its anchor and
/// dragged along the seabed — and the buoy moves in steps it can be
/// followed in, where Newton's method on the whole system stalls. The
/// answer is polished by Newton on the whole system.
struct Condensed {
    sys: Model,
    opts: StaticOptions,
    scale: Vec<f64>,
    max_move: Vec<f64>,
    /// The lines' last solution, the next pose's start.
    last: Option<Vec<f64>>,
    iterations: usize,
}

/// Pose steps allowed to [`Condensed`].
const CONDENSED_STEPS: usize = 100;
/// Newton iterations on the lines [`Condensed`] may spend, times the
/// lumped masses: its cost bound, whatever the size of the mooring.
const CONDENSED_WORK: usize = 500_000;

impl Condensed {
    fn new(sys: &Model, opts: StaticOptions) -> Condensed {
        let (scale, max_move) = scales(sys);
        Condensed {
            sys: sys.clone(),
            opts,
            scale,
            max_move,
            last: None,
            iterations: 0,
        }
    }

    fn solver(&mut self, hold_body: bool) -> Solver<'_> {
        let m = self.sys.dof();
        Solver {
            ws: self.sys.workspace(),
            sys: &mut self.sys,
            hold_body,
            scale: self.scale.clone(),
            x: vec![0.0; 2 * m],
        }
    }

    /// The lines balanced with the buoy held at `pose`; `None` once the
    /// work allowed is spent.
    fn lines_at(&mut self, pose: &Vector3<f64>) -> Option<Vec<f64>> {
        let masses: usize = self.sys.lines.iter().map(|l| l.n).sum();
        if self.iterations * masses.max(1) > CONDENSED_WORK {
            return None;
        }
        if let Some(mut q) = self.last.clone() {
            q[..3].copy_from_slice(pose.as_slice());
            let max_move = self.max_move.clone();
            let tolerance = self.opts.tolerance;
            let mut solver = self.solver(true);
            let tol = tolerances(&solver, &q, tolerance);
            match solver.newton(&mut q, REFINE_ITERATIONS, &tol, &max_move) {
                Ok(it) => {
                    self.iterations += it;
                    return Some(q);
                }
                Err(it) => self.iterations += it,
            }
        }
        let (q, it) = equilibrium(&self.sys, *pose, true, self.opts).ok()?;
        self.iterations += it;
        Some(q)
    }

    /// The generalised force on the buoy at `pose`, its lines balanced.
    fn force(&mut self, pose: &Vector3<f64>) -> Option<Vector3<f64>> {
        let q = self.lines_at(pose)?;
        let mut r = Vec::new();
        self.solver(false).residual(&q, &mut r);
        self.last = Some(q);
        Some(Vector3::new(r[0], r[1], r[2]))
    }

    /// The whole system's equilibrium, and the iterations it took.
    fn solve(mut self, pose: Vector3<f64>) -> (Option<Vec<f64>>, usize) {
        let mut search = PoseSearch::of(&self.sys, &pose);
        search.limit.x = search.limit.x.max(0.1 * self.sys.sea.depth);
        search.step = 1e-5;
        search.memory = NONMONOTONE_MEMORY;
        let settled = search.settle(&mut |p| self.force(p), pose, CONDENSED_STEPS, 1e-9);
        let Some((found, _, _)) = settled else {
            return (None, self.iterations);
        };
        let Some(mut q) = self.lines_at(&found) else {
            return (None, self.iterations);
        };
        let (max_move, tolerance) = (self.max_move.clone(), self.opts.tolerance);
        let mut solver = self.solver(false);
        let tol = tolerances(&solver, &q, tolerance);
        let polished = solver.newton(&mut q, REFINE_ITERATIONS, &tol, &max_move);
        let it = match polished {
            Ok(it) | Err(it) => it,
        };
        (polished.is_ok().then_some(q), self.iterations + it)
    }
}

/// A point on the homotopy from a soft, rounded mooring (λ = 0) to the
/// model itself (λ = 1): every line's stiffness is `soft^(1−λ)` times its
/// real one (never below its floor), and the slack–taut and seabed kinks
/// are rounded over `ROUNDING · l · (ROUNDING_END/ROUNDING)^λ` (exactly
/// sharp at λ = 1).
struct Homotopy<'r> {
    real: &'r [f64],
    soft: &'r [f64],
    floor: f64,
}

/// Rounding of the kinks at the start of the homotopy, per segment length.
const ROUNDING: f64 = 0.05;
/// ... and just before its end.
const ROUNDING_END: f64 = 1e-12;

impl Homotopy<'_> {
    fn apply(&self, solver: &mut Solver, lambda: f64) {
        let factor = if lambda >= 1.0 {
            1.0
        } else {
            self.floor.powf(1.0 - lambda)
        };
        let rounding = if lambda >= 1.0 {
            0.0
        } else {
            ROUNDING * (ROUNDING_END / ROUNDING).powf(lambda)
        };
        solver.set_stiffness(self.real, self.soft, factor);
        for l in solver.sys.lines.iter_mut() {
            l.kink_rounding = rounding * l.seg_length;
        }
    }
}

/// One Newton solve at the homotopy's `lambda`, from `q` (or, with `place`,
/// from the lines put on their catenaries there). `q` keeps the result
/// only when it converges.
fn attempt(
    solver: &mut Solver,
    q: &mut Vec<f64>,
    path: &Homotopy,
    lambda: f64,
    place: bool,
    max_move: &[f64],
    opts: StaticOptions,
) -> Result<usize, usize> {
    path.apply(solver, lambda);
    let mut trial = q.clone();
    if place {
        let pose = Vector3::new(q[0], q[1], q[2]);
        place_lines(solver.sys, &pose, &mut trial);
    }
    let tol = tolerances(
        solver,
        &trial,
        if lambda >= 1.0 { opts.tolerance } else { 1e-6 },
    );
    let budget = if place {
        4 * opts.max_iterations
    } else {
        opts.max_iterations
    };
    let result = solver.newton(&mut trial, budget, &tol, max_move);
    if result.is_ok() {
        *q = trial;
    }
    result
}

/// Follows the homotopy from λ = 0 (the lines placed on their catenaries)
/// to 1, each stage from the last, a failed stage halved (at most
/// `MAX_STAGES` stages). Returns whether it reached λ = 1, and the
/// iterations.
fn continuation(
    solver: &mut Solver,
    q: &mut Vec<f64>,
    pose: Vector3<f64>,
    path: &Homotopy,
    max_move: &[f64],
    opts: StaticOptions,
) -> (bool, usize) {
    const MAX_STAGES: usize = 200;
    const LARGEST_STEP: f64 = 1.0 / 6.0;
    q[..3].copy_from_slice(pose.as_slice());
    let mut iterations = match attempt(solver, q, path, 0.0, true, max_move, opts) {
        Ok(it) => it,
        Err(it) => return (false, it),
    };
    let (mut done, mut step) = (0.0f64, LARGEST_STEP / 2.0);
    for _ in 0..MAX_STAGES {
        let next = if done + step > 1.0 - 1e-9 {
            1.0
        } else {
            done + step
        };
        match attempt(solver, q, path, next, false, max_move, opts) {
            Ok(it) => {
                iterations += it;
                done = next;
                if done >= 1.0 {
                    return (true, iterations);
                }
                step = (step * 1.5).min(LARGEST_STEP);
            }
            Err(it) => {
                iterations += it;
                step /= 2.0;
            }
        }
    }
    (false, iterations)
}

/// The buoy's full buoyancy against its weight, before anything else.
fn check_floats(sys: &Model) -> Result<(), StaticError> {
    let body = &sys.body;
    let g = sys.sea.gravity;
    let buoyancy = full_buoyancy(sys);
    let weight = body.mass * g;
    // Buoyant lines or anchors above the buoy could hold it up; otherwise
    // the lines only add to its load.
    let can_be_lifted = sys.lines.iter().any(|l| {
        l.mass_per_length < sys.sea.density * l.area || l.anchor.y > sys.sea.depth - body.height
    });
    if weight > buoyancy && !can_be_lifted {
        return Err(StaticError::Sinks { weight, buoyancy });
    }
    Ok(())
}

/// A converged state that is still not physics: the hull in the seabed, a
/// line stretched beyond [`MAX_STRETCH`].
fn check_physical(sys: &Model, q: &[f64]) -> Result<(), StaticError> {
    let pose = Vector3::new(q[0], q[1], q[2]);
    let pose = if sys.body_is_prescribed() {
        sys.body_pose(0.0, &vec![0.0; 2 * sys.dof()])
    } else {
        pose
    };
    check_hull(sys, &pose)?;
    for (i, line) in sys.lines.iter().enumerate() {
        let (top, _) = BodyModel::point(&pose, &line.attachment);
        let mut points = vec![top];
        points.extend((0..line.n).map(|k| sys.layout().node(q, i, k)));
        points.push(line.far_end(0.0).0);
        let limit = crate::physics::seabed::MAX_SINK_FRACTION * sys.sea.depth;
        let deepest = (1..=line.n).min_by(|&a, &b| points[a].y.total_cmp(&points[b].y));
        if let Some(k) = deepest.filter(|&k| points[k].y < -limit) {
            return Err(StaticError::SunkInSeabed {
                line: i + 1,
                mass: k,
                sunk: -points[k].y,
                limit,
            });
        }
        let tension = |p: &[Vector2<f64>]| {
            line.seg_stiffness * ((p[1] - p[0]).norm() - line.seg_length).max(0.0)
        };
        if let Some((j, t)) = points
            .windows(2)
            .map(tension)
            .enumerate()
            .find(|(_, t)| *t > MAX_STRESS * line.area)
        {
            return Err(StaticError::BeyondStrength {
                line: i + 1,
                segment: j + 1,
                tension: t,
                stress: t / line.area,
            });
        }
        if let Some((j, pair)) = points
            .windows(2)
            .enumerate()
            .find(|(_, p)| (p[1] - p[0]).norm() > MAX_STRETCH * line.seg_length)
        {
            let stretch = (pair[1] - pair[0]).norm() / line.seg_length;
            return Err(StaticError::Overstretched {
                line: i + 1,
                stretch,
                where_: format!("segment {} at the equilibrium", j + 1),
            });
        }
    }
    Ok(())
}

/// The buoy's hull clear of the seabed at `pose`.
fn check_hull(sys: &Model, pose: &Vector3<f64>) -> Result<(), StaticError> {
    let lowest = sys.body.lowest_point(pose);
    if lowest < 0.0 {
        return Err(StaticError::HullInSeabed {
            lowest,
            depth: sys.sea.depth,
        });
    }
    Ok(())
}

/// A held buoy too far from an anchor: the straight distance alone would
/// stretch the line beyond [`MAX_STRETCH`], whatever its shape.
fn check_reach(sys: &Model, pose: &Vector3<f64>) -> Result<(), StaticError> {
    for (i, line) in sys.lines.iter().enumerate() {
        let length = line.seg_length * (line.n as f64 + 1.0);
        let chord = (BodyModel::point(pose, &line.attachment).0 - line.far_end(0.0).0).norm();
        if chord > MAX_STRETCH * length {
            return Err(StaticError::Overstretched {
                line: i + 1,
                stretch: chord / length,
                where_: format!("{chord:.3} m from its anchor, held"),
            });
        }
    }
    Ok(())
}

/// Each row's force scale (a lumped mass's weight, the buoy's) and the
/// largest move of its coordinate in one Newton step.
fn scales(sys: &Model) -> (Vec<f64>, Vec<f64>) {
    let g = sys.sea.gravity;
    let body_weight = (sys.body.mass * g).max(full_buoyancy(sys) * 1e-3);
    let mut scale = vec![
        body_weight,
        body_weight,
        body_weight * sys.body.diameter.max(1.0),
    ];
    let mut max_move = vec![1.0, 1.0, 0.1];
    for l in &sys.lines {
        let w = (l.node_mass() * g).max(1e-3);
        scale.extend(std::iter::repeat_n(w, 2 * l.n));
        let length = l.seg_length * (l.n + 1) as f64;
        max_move.extend(std::iter::repeat_n(
            (0.05 * length).max(0.5 * l.seg_length),
            2 * l.n,
        ));
    }
    (scale, max_move)
}

/// Each line's softest stiffness factor in the continuation: soft enough to
/// stretch 2% under its own weight (1 when it already does).
fn soft_floors(sys: &Model) -> Vec<f64> {
    let g = sys.sea.gravity;
    sys.lines
        .iter()
        .map(|l| {
            let ea = l.seg_stiffness * l.seg_length;
            let weight = l.mass_per_length * g * l.seg_length * (l.n as f64 + 1.0);
            (weight / 0.02 / ea).min(1.0)
        })
        .collect()
}

/// Each row's convergence threshold: `tolerance` times its scale, or the
/// rounding noise of the stiffest spring acting on it, whichever is larger.
fn tolerances(solver: &Solver, q: &[f64], tolerance: f64) -> Vec<f64> {
    let sys = &*solver.sys;
    let mut stiffness = vec![0.0; 3];
    for l in &sys.lines {
        stiffness.extend(std::iter::repeat_n(2.0 * l.seg_stiffness, 2 * l.n));
        let k = if solver.hold_body {
            0.0
        } else {
            l.seg_stiffness
        };
        stiffness[..3].iter_mut().for_each(|v| *v += k);
    }
    let extent = q.iter().fold(1.0f64, |a, v| a.max(v.abs()));
    solver
        .scale
        .iter()
        .zip(&stiffness)
        .map(|(s, k)| (tolerance * s).max(1e2 * f64::EPSILON * k * extent))
        .collect()
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::scenario::preset;

    /// The coloured Jacobian and the structured solve agree with a dense
    /// finite-difference Jacobian: J δ = −r.
    #[test]
    fn structured_newton_step_solves_the_dense_system() {
        let mut s = preset("report-appendix-b").unwrap();
        for (i, l) in s.lines.iter_mut().enumerate() {
            l.masses = 7;
            // Off-centre attachments couple the roll into every line.
            l.attachment = [if i == 0 { -3.0 } else { 3.0 }, -2.0];
        }
        let system = Model::new(&s);
        let mut sys = system.still_water();
        let m = sys.dof();
        let guess = initial_guess(&sys, Vector3::new(60.0, 48.0, 0.05));
        let mut solver = Solver {
            ws: sys.workspace(),
            sys: &mut sys,
            hold_body: false,
            scale: vec![1.0; m],
            x: vec![0.0; 2 * m],
        };
        let q = guess[..m].to_vec();
        let mut r = Vec::new();
        solver.residual(&q, &mut r);
        let zero = BlockMatrix::zeros(solver.sys);
        let mut parts = JacobianParts {
            springs: zero.clone(),
            unused: zero.clone(),
            rest: zero.clone(),
            total: zero,
        };
        solver.jacobian(&q, &mut parts, true);
        let delta = solver.solve(&parts.total, &r, 0.0).unwrap();
        // Dense J by one column at a time.
        let mut jd = vec![vec![0.0; m]; m];
        let mut r1 = Vec::new();
        for j in 0..m {
            let mut qp = q.clone();
            let h = if j == 2 {
                1e-9
            } else {
                1e-9 * q[j].abs().max(1.0)
            };
            qp[j] += h;
            solver.residual(&qp, &mut r1);
            for i in 0..m {
                jd[i][j] = (r1[i] - r[i]) / h;
            }
        }
        for i in 0..m {
            let jdelta: f64 = (0..m).map(|j| jd[i][j] * delta[j]).sum();
            let scale =
                r[i].abs().max(1.0) + (0..m).map(|j| (jd[i][j] * delta[j]).abs()).sum::<f64>();
            assert!(
                (jdelta + r[i]).abs() < 1e-6 * scale,
                "row {i}: J δ = {jdelta}, −r = {}",
                -r[i]
            );
        }
    }
}
