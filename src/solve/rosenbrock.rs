//! A linearly implicit integrator whose step is limited by accuracy, not by
//! the stiff axial modes of short segments (docs/model.md, "Equations of motion").
//!
//! ROS34PW2, the four-stage Rosenbrock–W method of Rang and Angermann (BIT
//! Numer. Math. 45, 2005): third order with any approximation J of the
//! Jacobian, L-stable, stiffly accurate, with an embedded second-order
//! solution for error control. In the form of Hairer and Wanner (Solving
//! ODEs II, IV.7):
//!
//! ```text
//! (I − γhJ) k_i = h f(t + c_i h, y + Σ_j α_ij k_j) + hJ Σ_j γ_ij k_j + γ_i h² ∂f/∂t
//! y' = y + Σ b_i k_i,   error = Σ (b_i − b̂_i) k_i
//! ```
//!
//! For `q̇ = u, M u̇ = F(q, u)` with `J = [[0, I], [M⁻¹K, M⁻¹C]]`,
//! `K = ∂F/∂q`, `C = ∂F/∂u`, a stage `(I − γhJ)[a; b] = [r1; r2]` reduces to
//! `(M − γh C − γ²h² K) b = M r2 + γh K r1`, `a = r1 + γh b`: one
//! [`BlockMatrix`] solve in O(masses). K and C are built by coloured finite
//! differences and kept for several steps (the W-property makes that safe);
//! they are rebuilt every few steps, after rejected steps, and whenever a
//! mass touches or leaves the seabed. The
//! stiff part — the axial springs and dampers, whose direction turns with
//! the line — is replaced every step by its analytic value
//! ([`BlockMatrix::fill_spring_jacobian`]), and M is refreshed every step.
//! Errors are measured on the state and on every segment's axial force,
//! and the step is capped at a few radians of the slowest axial mode. The
//! explicit time dependence (prescribed motions, waves) enters through
//! ∂f/∂t, by a forward difference.

use nalgebra::Matrix3;

use super::blocks::{BlockFactors, BlockMatrix};
use super::controller::StepController;
use super::integrator::{next_step, Integrator, IntegratorError, StepCounts, Stepper};
use crate::physics::System;

// The ROS34PW2 tableau (Rang and Angermann 2005, Table 4.2), with the
// digits as published.
#[allow(clippy::excessive_precision)]
const GAMMA: f64 = 4.358_665_215_084_590e-1;
#[allow(clippy::excessive_precision)]
const ALPHA: [[f64; 3]; 4] = [
    [0.0, 0.0, 0.0],
    [8.717_330_430_169_180e-1, 0.0, 0.0],
    [8.445_706_001_536_942e-1, -1.129_906_423_648_419e-1, 0.0],
    [0.0, 0.0, 1.0],
];
#[allow(clippy::excessive_precision)]
const GAMMA_OFF: [[f64; 3]; 4] = [
    [0.0, 0.0, 0.0],
    [-8.717_330_430_169_180e-1, 0.0, 0.0],
    [-9.033_805_701_304_408e-1, 5.418_067_238_809_533e-2, 0.0],
    [
        2.421_238_070_609_535e-1,
        -1.223_250_583_904_515,
        5.452_602_553_351_021e-1,
    ],
];
#[allow(clippy::excessive_precision)]
const B: [f64; 4] = [
    2.421_238_070_609_535e-1,
    -1.223_250_583_904_515,
    1.545_260_255_335_102,
    4.358_665_215_084_590e-1,
];
#[allow(clippy::excessive_precision)]
const B_HAT: [f64; 4] = [
    3.781_090_314_581_937e-1,
    -9.604_229_221_242_318e-2,
    0.5,
    2.179_332_607_542_295e-1,
];
/// Accepted steps between finite-difference rebuilds (the springs are analytic every step).
const REFRESH: usize = 50;

pub struct RosenbrockW {
    pub rtol: f64,
    pub atol: f64,
    pub max_step: f64,
    h: f64,
    control: StepController,
    counts: StepCounts,
    /// What the springs and dampers leave of K and C at the last rebuild
    /// (drag, added mass, seabed, the body), and their own share now.
    rest_k: Option<BlockMatrix>,
    rest_c: Option<BlockMatrix>,
    spring_k: Option<BlockMatrix>,
    spring_c: Option<BlockMatrix>,
    /// K, C, the mass matrix M, and the stage matrix A.
    stiffness: Option<BlockMatrix>,
    damping: Option<BlockMatrix>,
    mass: Option<BlockMatrix>,
    /// M⁻¹, block by block (M is block diagonal).
    mass_inverse: Option<BlockMatrix>,
    stage: Option<BlockMatrix>,
    since_jacobian: usize,
    topology: usize,
    rejected_in_a_row: usize,
    /// Jacobian rebuilds so far.
    pub jacobians: u64,
    /// Stage increments k_i, stage state and slope, Σ γ_ij k_j and J·that, ∂f/∂t.
    k: [Vec<f64>; 4],
    ystage: Vec<f64>,
    fstage: Vec<f64>,
    g: Vec<f64>,
    jg: Vec<f64>,
    ft: Vec<f64>,
    f0: Vec<f64>,
    ynew: Vec<f64>,
    rhs: Vec<f64>,
    tmp: Vec<f64>,
    sol: Vec<f64>,
    scratch: Vec<f64>,
    error: Vec<f64>,
    /// The stage matrix A, factored once a step for its four solves.
    factors: BlockFactors,
}

/// The error of the axial force in every taut segment, `Σ (δN / sc)²` and
/// the number of terms, from the error `e` of the state: positions alone
/// are a poor guide, since a millimetre of stretch is tens of kilonewtons.
/// `δN = k t·(δb − δa) + c t·(δv_b − δv_a)` at the points and tensions of the
/// system's last evaluation, scaled by `rtol (|N| + W)` with `W` the line's
/// submerged weight, the natural scale of its tension.
fn axial_error(sys: &System, e: &[f64], rtol: f64) -> (f64, usize) {
    let m = sys.dof();
    let (mut sum, mut count) = (0.0, 0);
    let g = sys.sea.gravity;
    for (i, line) in sys.lines.iter().enumerate() {
        let off = sys.line_offset(i);
        let (pos, tension) = (sys.line_points(i), &sys.line_loads(i).tension);
        let weight = ((line.mass_per_length - sys.sea.density * line.area)
            * g
            * line.seg_length
            * (line.n + 1) as f64)
            .abs()
            .max(1.0);
        // Error of point p's position and velocity (P0 with the body's translation; the far end is exact).
        let at = |p: usize, shift: usize| -> nalgebra::Vector2<f64> {
            match p {
                0 => nalgebra::Vector2::new(e[shift], e[shift + 1]),
                p if p <= line.n => nalgebra::Vector2::new(
                    e[shift + off + 2 * (p - 1)],
                    e[shift + off + 2 * (p - 1) + 1],
                ),
                _ => nalgebra::Vector2::zeros(),
            }
        };
        for j in (1..=line.n + 1).filter(|&j| line.broken != Some(j)) {
            let d = pos[j] - pos[j - 1];
            let len = d.norm();
            // Slack segments count too: an error there may make them taut.
            if len == 0.0 {
                continue;
            }
            let t = d / len;
            let dn = line.seg_stiffness * t.dot(&(at(j, 0) - at(j - 1, 0)))
                + line.damping * t.dot(&(at(j, m) - at(j - 1, m)));
            sum += (dn / (rtol * (tension[j - 1].abs() + weight))).powi(2);
            count += 1;
        }
    }
    (sum, count)
}

impl RosenbrockW {
    /// Largest step, in radians of the slowest axial mode (ω1 h). Taut lines
    /// are forced near their axial modes; above about 5 rad the embedded
    /// error estimate misses errors of tens of percent in tension (measured
    /// on the report's line in forced heave: clean at ω1 h = 3.8 for every
    /// tolerance from 1e-4 to 3e-2, garbage at 7.6 from 3e-3 up).
    pub const AXIAL_STEP: f64 = 3.0;

    pub fn new(dim: usize, rtol: f64, atol: f64, max_step: f64) -> Self {
        let v = || vec![0.0; dim];
        RosenbrockW {
            rtol,
            atol,
            max_step,
            h: (1e-3f64).min(max_step),
            control: StepController::rosenbrock(),
            counts: StepCounts::default(),
            rest_k: None,
            rest_c: None,
            spring_k: None,
            spring_c: None,
            stiffness: None,
            damping: None,
            mass: None,
            mass_inverse: None,
            stage: None,
            since_jacobian: usize::MAX,
            topology: usize::MAX,
            rejected_in_a_row: 0,
            jacobians: 0,
            k: std::array::from_fn(|_| v()),
            ystage: v(),
            fstage: v(),
            g: v(),
            jg: v(),
            ft: v(),
            f0: v(),
            ynew: v(),
            rhs: v(),
            tmp: v(),
            sol: v(),
            scratch: v(),
            error: v(),
            factors: BlockFactors::default(),
        }
    }

    /// Masses on the seabed at the last evaluation: when this changes, the
    /// finite-difference part (which holds the seabed's force) is out of
    /// date. Slack and taut segments need nothing: the springs' part is
    /// analytic and recomputed every step.
    fn topology(sys: &System) -> usize {
        (0..sys.lines.len())
            .map(|i| sys.line_loads(i).seabed_nodes)
            .fold(0usize, |a, v| a.wrapping_mul(31).wrapping_add(v))
    }

    /// Rebuilds K = ∂F/∂q, C = ∂F/∂u and M at (t, x).
    fn rebuild(&mut self, sys: &mut System, t: f64, x: &[f64]) {
        let m = sys.dof();
        let skip_body = sys.body_is_prescribed();
        let mut base = vec![0.0; m];
        sys.generalized_forces(t, x, &mut base);
        self.topology = Self::topology(sys);
        // Mass blocks at this state.
        let mut mass = BlockMatrix::zeros(sys);
        let b = &sys.body;
        mass.body = Matrix3::new(
            b.mass + b.added_mass[(0, 0)],
            b.added_mass[(0, 1)],
            0.0,
            b.added_mass[(1, 0)],
            b.mass + b.added_mass[(1, 1)],
            0.0,
            0.0,
            0.0,
            b.rotational_inertia,
        );
        for (i, lb) in mass.lines.iter_mut().enumerate() {
            lb.diag.copy_from_slice(&sys.line_loads(i).mass);
        }
        let scratch = &mut self.scratch;
        scratch.copy_from_slice(x);
        let mut k = self
            .stiffness
            .take()
            .unwrap_or_else(|| BlockMatrix::zeros(sys));
        k.fill_finite_difference(&x[..m], &base, 1e-9, skip_body, false, |q, out| {
            out.resize(m, 0.0);
            scratch[..m].copy_from_slice(q);
            sys.generalized_forces(t, scratch, out);
        });
        scratch.copy_from_slice(x);
        let mut c = self
            .damping
            .take()
            .unwrap_or_else(|| BlockMatrix::zeros(sys));
        c.fill_finite_difference(&x[m..], &base, 1e-7, skip_body, false, |u, out| {
            out.resize(m, 0.0);
            scratch[m..].copy_from_slice(u);
            sys.generalized_forces(t, scratch, out);
        });
        // The springs' share, analytic, at the same state.
        sys.generalized_forces(t, x, &mut base);
        let mut sk = self
            .spring_k
            .take()
            .unwrap_or_else(|| BlockMatrix::zeros(sys));
        let mut sc = self
            .spring_c
            .take()
            .unwrap_or_else(|| BlockMatrix::zeros(sys));
        sk.fill_spring_jacobian(&mut sc, sys, t, x);
        k.combine(1.0, &sk, -1.0);
        c.combine(1.0, &sc, -1.0);
        self.stiffness.get_or_insert_with(|| k.clone());
        self.damping.get_or_insert_with(|| c.clone());
        self.mass_inverse.get_or_insert_with(|| mass.clone());
        self.stage.get_or_insert_with(|| mass.clone());
        self.rest_k = Some(k);
        self.rest_c = Some(c);
        self.spring_k = Some(sk);
        self.spring_c = Some(sc);
        self.mass = Some(mass);
        self.since_jacobian = 0;
        self.jacobians += 1;
    }

    /// K = rest + springs now, C likewise, and M, from the system's last
    /// evaluation, which must be at (t, x).
    fn update_linearisation(&mut self, sys: &System, t: f64, x: &[f64]) -> Option<()> {
        let (sk, sc) = (self.spring_k.as_mut()?, self.spring_c.as_mut()?);
        sk.fill_spring_jacobian(sc, sys, t, x);
        let (k, c) = (self.stiffness.as_mut()?, self.damping.as_mut()?);
        k.copy_from(self.rest_k.as_ref()?);
        k.combine(1.0, sk, 1.0);
        c.copy_from(self.rest_c.as_ref()?);
        c.combine(1.0, sc, 1.0);
        let (mass, inverse) = (self.mass.as_mut()?, self.mass_inverse.as_mut()?);
        for (i, (lb, ib)) in mass
            .lines
            .iter_mut()
            .zip(inverse.lines.iter_mut())
            .enumerate()
        {
            lb.diag.copy_from_slice(&sys.line_loads(i).mass);
            for (b, inv) in lb.diag.iter().zip(ib.diag.iter_mut()) {
                *inv = b.try_inverse().unwrap_or_else(nalgebra::Matrix2::zeros);
            }
        }
        if sys.body_is_prescribed() {
            // The body's motion is given: its rows and columns drop out.
            k.decouple_body(Matrix3::zeros());
            c.decouple_body(Matrix3::zeros());
            mass.decouple_body(Matrix3::identity());
            inverse.decouple_body(Matrix3::identity());
        } else {
            inverse.body = mass.body.try_inverse().unwrap_or_else(Matrix3::identity);
        }
        Some(())
    }

    /// Solves (I − γhJ) [a; b] = [r1; r2] for `r = [r1; r2]`, into `out`.
    fn stage_solve(&mut self, h: f64, r: &[f64], out: &mut [f64], prescribed: bool) -> Option<()> {
        let m = r.len() / 2;
        let (r1, r2) = r.split_at(m);
        let (k, mass, a) = (
            self.stiffness.as_ref()?,
            self.mass.as_ref()?,
            self.stage.as_ref()?,
        );
        // rhs = M r2 + γh K r1
        mass.mul(r2, &mut self.rhs[..m]);
        k.mul(r1, &mut self.tmp[..m]);
        for i in 0..m {
            self.rhs[i] += GAMMA * h * self.tmp[i];
        }
        if prescribed {
            self.rhs[..3].copy_from_slice(&r2[..3]);
        }
        // A was factored by the step.
        a.solve_factored(&mut self.factors, &self.rhs[..m], &mut self.sol[..m])?;
        let (oa, ob) = out.split_at_mut(m);
        ob.copy_from_slice(&self.sol[..m]);
        for i in 0..m {
            oa[i] = r1[i] + GAMMA * h * ob[i];
        }
        if prescribed {
            // A given motion: the body's rows of J are zero.
            oa[..3].copy_from_slice(&r1[..3]);
        }
        Some(())
    }
}

impl RosenbrockW {
    /// `self.jg = J · self.g`: `[g_u; M⁻¹(K g_q + C g_u)]`.
    fn jacobian_times_g(&mut self, prescribed: bool) -> Option<()> {
        let m = self.g.len() / 2;
        let (k, c, inverse) = (
            self.stiffness.as_ref()?,
            self.damping.as_ref()?,
            self.mass_inverse.as_ref()?,
        );
        k.mul(&self.g[..m], &mut self.rhs[..m]);
        c.mul(&self.g[m..], &mut self.tmp[..m]);
        for i in 0..m {
            self.rhs[i] += self.tmp[i];
        }
        inverse.mul(&self.rhs[..m], &mut self.sol[..m]);
        let (jq, ju) = self.jg.split_at_mut(m);
        jq.copy_from_slice(&self.g[m..]);
        ju.copy_from_slice(&self.sol[..m]);
        if prescribed {
            jq[..3]
                .iter_mut()
                .chain(ju[..3].iter_mut())
                .for_each(|v| *v = 0.0);
        }
        Some(())
    }
}

impl Integrator<System> for RosenbrockW {
    fn step(
        &mut self,
        sys: &mut System,
        t: &mut f64,
        x: &mut [f64],
        t_stop: f64,
    ) -> Result<(), IntegratorError> {
        let n = x.len();
        let prescribed = sys.body_is_prescribed();
        loop {
            let Some((h, last)) = next_step(self.h, self.max_step, t, t_stop)? else {
                return Ok(());
            };
            sys.derivatives(*t, x, &mut self.f0);
            if !self.f0.iter().all(|v| v.is_finite()) {
                return Err(IntegratorError::NonFinite { t: *t });
            }
            if self.since_jacobian >= REFRESH
                || self.rejected_in_a_row >= 2
                || Self::topology(sys) != self.topology
            {
                self.rebuild(sys, *t, x);
                sys.derivatives(*t, x, &mut self.f0);
            }
            self.update_linearisation(sys, *t, x)
                .expect("built by rebuild");
            // ∂f/∂t by a forward difference.
            let dt = 1e-7 * t.abs().max(1.0);
            sys.derivatives(*t + dt, x, &mut self.ft);
            for i in 0..n {
                self.ft[i] = (self.ft[i] - self.f0[i]) / dt;
            }
            // A = M − γh C − γ²h² K
            {
                let (mass, c, k) = (
                    self.mass.as_ref().expect("built"),
                    self.damping.as_ref().expect("built"),
                    self.stiffness.as_ref().expect("built"),
                );
                let a = self.stage.as_mut().expect("built");
                a.copy_from(mass);
                a.combine(1.0, c, -GAMMA * h);
                a.combine(1.0, k, -GAMMA * GAMMA * h * h);
            }
            let mut ok = self
                .stage
                .as_ref()
                .and_then(|a| a.factor(false, &mut self.factors))
                .is_some();
            for i in 0..4 {
                if !ok {
                    break;
                }
                // Stage state and slope.
                if i == 0 {
                    self.fstage.copy_from_slice(&self.f0);
                } else {
                    let c: f64 = ALPHA[i].iter().sum();
                    self.ystage.copy_from_slice(x);
                    for (&a, kj) in ALPHA[i].iter().zip(&self.k[..i]) {
                        if a != 0.0 {
                            for (y, kj) in self.ystage.iter_mut().zip(kj) {
                                *y += a * kj;
                            }
                        }
                    }
                    sys.derivatives(*t + c * h, &self.ystage, &mut self.fstage);
                }
                // rhs = h f_i + hJ Σ γ_ij k_j + γ_i h² f_t, γ_i = γ + Σ_j γ_ij.
                let gamma_i = GAMMA + GAMMA_OFF[i].iter().sum::<f64>();
                self.g.iter_mut().for_each(|v| *v = 0.0);
                for (&go, kj) in GAMMA_OFF[i].iter().zip(&self.k[..i]) {
                    for (g, kj) in self.g.iter_mut().zip(kj) {
                        *g += go * kj;
                    }
                }
                if i > 0 && self.jacobian_times_g(prescribed).is_none() {
                    ok = false;
                    break;
                }
                let jg_weight = if i > 0 { h } else { 0.0 };
                for ((f, ft), jg) in self.fstage.iter_mut().zip(&self.ft).zip(&self.jg) {
                    *f = h * *f + gamma_i * h * h * ft + jg_weight * jg;
                }
                let rhs = std::mem::take(&mut self.fstage);
                let mut ki = std::mem::take(&mut self.k[i]);
                let solved = self.stage_solve(h, &rhs, &mut ki, prescribed);
                self.fstage = rhs;
                self.k[i] = ki;
                if solved.is_none() {
                    ok = false;
                    break;
                }
            }
            let mut err = f64::INFINITY;
            if ok {
                let mut sum = 0.0;
                for (v, &xv) in x.iter().enumerate() {
                    let mut dy = 0.0;
                    let mut e = 0.0;
                    for ((b, b_hat), k) in B.iter().zip(&B_HAT).zip(&self.k) {
                        dy += b * k[v];
                        e += (b - b_hat) * k[v];
                    }
                    let ynew = xv + dy;
                    let sc = self.atol + self.rtol * xv.abs().max(ynew.abs());
                    sum += (e / sc).powi(2);
                    self.ynew[v] = ynew;
                    self.error[v] = e;
                }
                let (axial, count) = axial_error(sys, &self.error, self.rtol);
                err = ((sum + axial) / (n + count) as f64).sqrt();
            }
            if err <= 1.0 && self.ynew.iter().all(|v| v.is_finite()) {
                x.copy_from_slice(&self.ynew);
                *t = if last { t_stop } else { *t + h };
                self.counts.accepted += 1;
                self.counts.implicit += 1;
                self.since_jacobian += 1;
                self.rejected_in_a_row = 0;
                let h_new = self.control.accepted(h, err).min(self.max_step);
                self.h = if last { h_new.max(self.h) } else { h_new };
                return Ok(());
            }
            self.counts.rejected += 1;
            self.rejected_in_a_row += 1;
            self.h = self.control.rejected(h, err);
        }
    }
}

impl Stepper for RosenbrockW {
    fn reset(&mut self) {
        self.since_jacobian = usize::MAX;
    }

    fn counts(&self) -> StepCounts {
        self.counts
    }

    fn step_size(&self) -> f64 {
        self.h
    }

    fn set_step_size(&mut self, h: f64) {
        self.h = h.min(self.max_step);
    }

    fn strides_outputs(&self) -> bool {
        true
    }
}
