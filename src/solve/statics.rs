//! Static equilibrium of the buoy and its lines (MODEL.md, all forces with
//! every velocity zero, in still water with the current).
//!
//! The residual is the system's own generalised force vector at rest, so the
//! statics cannot drift from the dynamics. Newton's method with a
//! backtracking line search solves it; its Jacobian is built by finite
//! differences in a few colour groups (the coupling is block tridiagonal
//! along each line, plus each line's first mass with the body) and solved in
//! O(total masses) by block elimination and a 3×3 Schur complement for the
//! body. When a Newton step does not reduce the residual, Levenberg–Marquardt
//! damping takes over (pseudo-transient continuation, an implicit dynamic
//! relaxation) and is relaxed again as the iteration recovers, which copes
//! with slack segments and nodes resting on the seabed. A solve that does
//! not converge is an error, never an answer.

use nalgebra::{Vector2, Vector3};

use super::blocks::BlockMatrix;

use crate::catenary::{ElasticCatenary, TouchdownCatenary};
use crate::physics::body::BodyModel;
use crate::physics::System;

/// Why no equilibrium was found.
#[derive(Clone, Debug, PartialEq, thiserror::Error)]
pub enum StaticError {
    #[error(
        "no static equilibrium found after {iterations} iterations: the largest out-of-balance force is {residual:.3e} N at {worst}. \
         Check that the lines can reach their anchors and that the buoy floats"
    )]
    NotConverged { iterations: usize, residual: f64, worst: String },
}

/// A converged equilibrium.
#[derive(Clone, Debug, PartialEq)]
pub struct StaticSolution {
    /// Full state `[q, u]` with `u = 0`.
    pub state: Vec<f64>,
    pub iterations: usize,
    /// Largest out-of-balance generalised force (N or N·m).
    pub residual: f64,
}

/// Settings of the static solve.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct StaticOptions {
    /// Rounds of dynamic relaxation (2000 pseudo-time steps each) allowed.
    pub max_iterations: usize,
    /// Converged when every residual is below `tolerance` times its scale
    /// (a lumped mass's weight for a mass, the buoy's weight for the body).
    pub tolerance: f64,
}

impl Default for StaticOptions {
    fn default() -> Self {
        StaticOptions { max_iterations: 50, tolerance: 1e-9 }
    }
}


struct Solver<'a> {
    sys: &'a mut System,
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
        self.sys.generalized_forces(0.0, &self.x, out);
        if self.hold_body {
            out[..3].iter_mut().for_each(|v| *v = 0.0);
        }
    }

    fn merit(&self, r: &[f64]) -> f64 {
        r.iter().zip(&self.scale).map(|(v, s)| (v / s).powi(2)).sum::<f64>().sqrt()
    }

    fn worst(&self, r: &[f64]) -> (f64, usize) {
        r.iter()
            .zip(&self.scale)
            .enumerate()
            .map(|(i, (v, s))| ((v / s).abs(), i))
            .fold((0.0, 0), |a, b| if b.0 > a.0 { b } else { a })
    }

    /// The Jacobian of the residual at `q`, into `jac`.
    fn jacobian(&mut self, q: &[f64], r0: &[f64], jac: &mut BlockMatrix) {
        let hold = self.hold_body;
        jac.fill_finite_difference(q, r0, 1e-9, hold, true, |v, out| self.residual(v, out));
    }

    /// Solves (−J + μ D) δ = r, D = diag(max(|J_ii|, scale_i / 1 m)).
    fn solve(&self, jac: &BlockMatrix, r: &[f64], mu: f64) -> Option<Vec<f64>> {
        let mut a = jac.clone();
        a.combine(-1.0, jac, 0.0);
        let d: Vec<f64> = jac.diagonal().iter().zip(&self.scale).map(|(j, s)| mu * j.abs().max(*s)).collect();
        a.add_diagonal(&d);
        let mut delta = vec![0.0; r.len()];
        a.solve(r, self.hold_body, &mut delta)?;
        Some(delta)
    }
}

/// A first guess for the static solver: the buoy at `pose`, at rest, and each
/// line on its closed-form catenary between its ends (Irvine's elastic one
/// when fully suspended, Appendix A's with touchdown when it reaches the
/// seabed), or straight when neither applies.
pub fn initial_guess(system: &System, pose: Vector3<f64>) -> Vec<f64> {
    let m = system.dof();
    let mut x = vec![0.0; 2 * m];
    x[0] = pose.x;
    x[1] = pose.y;
    x[2] = pose.z;
    let g = system.sea.gravity;
    for (i, line) in system.lines.iter().enumerate() {
        let (top, _) = BodyModel::point(&pose, &line.attachment);
        let (anchor, _, _) = line.far_end(0.0);
        let length = line.seg_length * (line.n as f64 + 1.0);
        let weight = (line.mass_per_length - system.sea.density * line.area) * g;
        // Nodes on the seabed start at the depth where it carries their weight.
        let sink = (weight * line.seg_length / system.seabed.stiffness).max(0.0);
        let shape = catenary_shape(top, anchor, length, weight, line.seg_stiffness * line.seg_length, sink);
        let off = system.line_offset(i);
        for k in 0..line.n {
            let from_top = (k + 1) as f64 * line.seg_length;
            let p = match &shape {
                Some(f) => f(length - from_top),
                None => top + (anchor - top) * (from_top / length),
            };
            x[off + 2 * k] = p.x;
            x[off + 2 * k + 1] = p.y;
        }
    }
    x
}

/// Position along a closed-form catenary from `anchor` to `top` as a
/// function of unstretched arc length from the anchor, if one applies.
fn catenary_shape(top: Vector2<f64>, anchor: Vector2<f64>, length: f64, weight: f64, ea: f64, sink: f64) -> Option<Box<dyn Fn(f64) -> Vector2<f64>>> {
    let (a, b) = ((top.x - anchor.x).abs(), top.y - anchor.y);
    let sign = if top.x >= anchor.x { 1.0 } else { -1.0 };
    if weight <= 0.0 || a < 1e-6 * length || b <= 0.0 {
        return None;
    }
    let irvine = ElasticCatenary { length, weight, ea };
    if let Ok((h, v)) = irvine.solve_end_forces(a, b) {
        // Fully suspended only if the anchor end does not dip below the anchor.
        if v >= weight * length || anchor.y > 0.0 {
            return Some(Box::new(move |s| {
                let (x, z) = irvine.position(h, v, s);
                Vector2::new(anchor.x + sign * x, anchor.y + z)
            }));
        }
    }
    if anchor.y.abs() > 1e-9 {
        return None;
    }
    let touchdown = TouchdownCatenary { length, weight, height: b };
    let h = touchdown.horizontal_force(a).ok()?;
    let suspended = touchdown.suspended_length(h);
    let grounded = length - suspended;
    let x_touch = a - touchdown.suspended_span(h);
    Some(Box::new(move |s| {
        if s <= grounded {
            Vector2::new(anchor.x + sign * s * x_touch / grounded.max(1e-12), -sink)
        } else {
            let sp = s - grounded;
            let x = x_touch + h / weight * (weight * sp / h).asinh();
            let z = h / weight * ((1.0 + (weight * sp / h).powi(2)).sqrt() - 1.0);
            Vector2::new(anchor.x + sign * x, z)
        }
    }))
}

impl Solver<'_> {
    /// Newton with backtracking line search and Levenberg–Marquardt damping,
    /// at most `max_iter` iterations. `Ok` with the iterations used once
    /// converged; `Err` when it stalls or runs out of iterations.
    fn newton(&mut self, q: &mut Vec<f64>, max_iter: usize, tol: &[f64], max_move: &[f64]) -> Result<usize, ()> {
        let mut r = Vec::new();
        self.residual(q, &mut r);
        let mut merit = self.merit(&r);
        let mut mu = 0.0f64;
        let mut trial_r = Vec::new();
        let mut jac = BlockMatrix::zeros(self.sys);
        for iter in 0..max_iter {
            if r.iter().zip(tol).all(|(v, t)| v.abs() <= *t) && q.iter().all(|v| v.is_finite()) {
                return Ok(iter);
            }
            self.jacobian(q, &r, &mut jac);
            let mut accepted = false;
            while !accepted && mu <= 1e12 {
                let Some(delta) = self.solve(&jac, &r, mu) else {
                    mu = (mu * 10.0).max(1e-6);
                    continue;
                };
                // Trust region: no coordinate moves more than its `max_move`.
                let biggest = delta.iter().zip(max_move).map(|(d, c)| d.abs() / c).fold(0.0f64, f64::max);
                let full = if biggest > 1.0 { 1.0 / biggest } else { 1.0 };
                let mut alpha = full;
                for _ in 0..10 {
                    let trial: Vec<f64> = q.iter().zip(&delta).map(|(a, d)| a + alpha * d).collect();
                    self.residual(&trial, &mut trial_r);
                    let tm = self.merit(&trial_r);
                    if tm.is_finite() && tm < merit * (1.0 - 1e-4 * alpha) {
                        *q = trial;
                        std::mem::swap(&mut r, &mut trial_r);
                        merit = tm;
                        accepted = true;
                        break;
                    }
                    alpha *= 0.5;
                }
                if accepted {
                    if alpha == full {
                        mu *= 0.1;
                    }
                    if mu < 1e-9 {
                        mu = 0.0;
                    }
                } else {
                    mu = (mu * 10.0).max(1e-6);
                }
            }
            if !accepted {
                return Err(());
            }
        }
        Err(())
    }

    /// Dynamic relaxation with kinetic damping: explicit pseudo-time steps
    /// (Δτ = 1) with fictitious masses from a Gershgorin bound of each row's
    /// stiffness, so every step is stable; the velocities are zeroed at each
    /// peak of kinetic energy. Slow but sure: it brings Newton within reach.
    fn relax(&mut self, q: &mut [f64], iterations: usize, masses: &[f64]) {
        let m = q.len();
        let mut v = vec![0.0; m];
        let mut r = Vec::new();
        let mut ke_old = 0.0;
        for _ in 0..iterations {
            self.residual(q, &mut r);
            let mut ke = 0.0;
            for i in 0..m {
                v[i] += r[i] / masses[i];
                ke += masses[i] * v[i] * v[i];
            }
            if ke < ke_old {
                v.iter_mut().for_each(|x| *x = 0.0);
                ke = 0.0;
            }
            ke_old = ke;
            for i in 0..m {
                q[i] += v[i];
            }
        }
    }
}

/// Static equilibrium of `system` in still water, from the first guess
/// `guess` (a state `[q, u]` or just `q`). With `hold_body`, or a body in
/// prescribed motion, the body stays where it is (its pose at t = 0) and
/// only the lines are solved.
pub fn solve_static(system: &System, guess: &[f64], hold_body: bool, opts: StaticOptions) -> Result<StaticSolution, StaticError> {
    let mut sys = system.still_water();
    let m = sys.dof();
    let hold_body = hold_body || sys.body_is_prescribed();
    let g = sys.sea.gravity;
    let body_weight = sys.body.mass * g;
    let mut scale = vec![body_weight, body_weight, body_weight * sys.body.diameter.max(1.0)];
    let mut max_move = vec![1.0, 1.0, 0.1];
    for l in &sys.lines {
        let w = (l.node_mass() * g).max(1e-3);
        scale.extend(std::iter::repeat(w).take(2 * l.n));
        max_move.extend(std::iter::repeat(0.5 * l.seg_length).take(2 * l.n));
    }
    let mut q = guess[..m].to_vec();
    if sys.body_is_prescribed() {
        let pose = sys.body_pose(0.0, &vec![0.0; 2 * m]);
        q[0] = pose.x;
        q[1] = pose.y;
        q[2] = pose.z;
    }
    // Continuation in stiffness: a nearly inextensible line hangs with
    // segments slack by a hair in any closed-form guess, where Newton has no
    // stiffness to work with. Each line starts soft enough to stretch 2%
    // under its own weight (all segments taut), then stiffens tenfold per
    // stage to its real EA, each stage starting from the last.
    let real: Vec<f64> = sys.lines.iter().map(|l| l.seg_stiffness).collect();
    let soft: Vec<f64> = sys
        .lines
        .iter()
        .map(|l| {
            let ea = l.seg_stiffness * l.seg_length;
            let weight = l.mass_per_length * g * l.seg_length * (l.n as f64 + 1.0);
            (weight / 0.02 / ea).min(1.0)
        })
        .collect();
    let mut stages = Vec::new();
    let mut f = soft.iter().copied().fold(1.0f64, f64::min);
    while f < 1.0 {
        stages.push(f);
        f *= 10.0;
    }
    stages.push(1.0);
    let relax_chunk = 2000;
    let mut relax_rounds = 0;
    let mut newton_iterations = 0;
    let mut solver = Solver { sys: &mut sys, hold_body, scale, x: vec![0.0; 2 * m] };
    let mut failed = false;
    for (stage, &f) in stages.iter().enumerate() {
        for (i, l) in solver.sys.lines.iter_mut().enumerate() {
            l.seg_stiffness = real[i] * f.max(soft[i]);
        }
        let last = stage + 1 == stages.len();
        let (masses, tol) = stage_bounds(&solver, hold_body, &q, if last { opts.tolerance } else { 1e-6 });
        let mut attempt = q.clone();
        let mut converged = solver.newton(&mut attempt, 200, &tol, &max_move);
        // Newton stalls far from equilibrium: relax towards it (dynamic
        // relaxation), then try Newton again, within the budget.
        while converged.is_err() && relax_rounds < opts.max_iterations {
            solver.relax(&mut q, relax_chunk, &masses);
            relax_rounds += 1;
            attempt = q.clone();
            converged = solver.newton(&mut attempt, 30, &tol, &max_move);
        }
        match converged {
            Ok(it) => {
                newton_iterations += it;
                q = attempt;
            }
            Err(()) => {
                failed = true;
                break;
            }
        }
    }
    let mut r = Vec::new();
    solver.residual(&q, &mut r);
    let iterations = newton_iterations + relax_rounds * relax_chunk;
    if !failed {
        let residual = r.iter().fold(0.0f64, |a, v| a.max(v.abs()));
        q.resize(2 * m, 0.0);
        return Ok(StaticSolution { state: q, iterations, residual });
    }
    let (worst, wi) = solver.worst(&r);
    let where_ = if wi < 3 {
        ["the buoy (x)", "the buoy (z)", "the buoy (roll)"][wi].to_string()
    } else {
        let line = (0..solver.sys.lines.len()).rev().find(|&a| solver.sys.line_offset(a) <= wi).unwrap_or(0);
        format!("line {} mass {}", line + 1, (wi - solver.sys.line_offset(line)) / 2 + 1)
    };
    Err(StaticError::NotConverged { iterations, residual: worst * solver.scale[wi], worst: where_ })
}

/// Upper bounds of each row's stiffness (N/m, N·m/rad), the fictitious
/// masses of the dynamic relaxation; and each row's convergence threshold:
/// `tolerance` times its scale, or the rounding noise of the stiffest spring
/// acting on it, whichever is larger.
fn stage_bounds(solver: &Solver, hold_body: bool, q: &[f64], tolerance: f64) -> (Vec<f64>, Vec<f64>) {
    let sys = &*solver.sys;
    let (rho, g) = (sys.sea.density, sys.sea.gravity);
    let kb = sys.seabed.stiffness;
    let heave = rho * g * sys.body.base_area();
    let mut masses = vec![heave, heave, heave * sys.body.diameter.powi(2)];
    for l in &sys.lines {
        masses.extend(std::iter::repeat(8.0 * l.seg_stiffness + kb).take(2 * l.n));
        let lever = l.attachment.norm_squared() + sys.body.height.powi(2);
        masses[0] += 4.0 * l.seg_stiffness;
        masses[1] += 4.0 * l.seg_stiffness;
        masses[2] += 8.0 * l.seg_stiffness * lever;
    }
    if hold_body {
        masses[..3].iter_mut().for_each(|v| *v = f64::INFINITY);
    }
    let extent = q.iter().fold(1.0f64, |a, v| a.max(v.abs()));
    let tol = solver
        .scale
        .iter()
        .zip(&masses)
        .map(|(s, k)| (tolerance * s).max(if k.is_finite() { 1e3 * f64::EPSILON * k * extent } else { 0.0 }))
        .collect();
    (masses, tol)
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
        let system = System::new(&s);
        let mut sys = system.still_water();
        let m = sys.dof();
        let guess = initial_guess(&sys, Vector3::new(60.0, 48.0, 0.05));
        let mut solver = Solver { sys: &mut sys, hold_body: false, scale: vec![1.0; m], x: vec![0.0; 2 * m] };
        let q = guess[..m].to_vec();
        let mut r = Vec::new();
        solver.residual(&q, &mut r);
        let mut jac = BlockMatrix::zeros(solver.sys);
        solver.jacobian(&q, &r, &mut jac);
        let delta = solver.solve(&jac, &r, 0.0).unwrap();
        // Dense J by one column at a time.
        let mut jd = vec![vec![0.0; m]; m];
        let mut r1 = Vec::new();
        for j in 0..m {
            let mut qp = q.clone();
            let h = if j == 2 { 1e-9 } else { 1e-9 * q[j].abs().max(1.0) };
            qp[j] += h;
            solver.residual(&qp, &mut r1);
            for i in 0..m {
                jd[i][j] = (r1[i] - r[i]) / h;
            }
        }
        for i in 0..m {
            let jdelta: f64 = (0..m).map(|j| jd[i][j] * delta[j]).sum();
            let scale = r[i].abs().max(1.0) + (0..m).map(|j| (jd[i][j] * delta[j]).abs()).sum::<f64>();
            assert!((jdelta + r[i]).abs() < 1e-6 * scale, "row {i}: J δ = {jdelta}, −r = {}", -r[i]);
        }
    }
}
