//! A linearly implicit integrator whose step is limited by accuracy, not by
//! the stiff axial modes of short segments (MODEL.md, "Equations of motion").
//!
//! ROS2, the two-stage Rosenbrock–W method of Verwer, Spee, Blom and
//! Hundsdorfer (SIAM J. Sci. Comput. 20, 1999), γ = 1 + 1/√2: second order
//! with any approximation of the Jacobian, L-stable, with an embedded
//! first-order solution for error control:
//!
//! ```text
//! (I − γhJ) k1 = f(t, y) + γh ∂f/∂t
//! (I − γhJ) k2 = f(t + h, y + h k1) − 2 k1 − γh ∂f/∂t
//! y' = y + h (3/2 k1 + 1/2 k2),   error ≈ h/2 (k1 + k2)
//! ```
//!
//! For `q̇ = u, M u̇ = F(q, u)` with `J = [[0, I], [M⁻¹K, M⁻¹C]]`,
//! `K = ∂F/∂q`, `C = ∂F/∂u`, a stage `(I − γhJ)[a; b] = [r1; r2]` reduces to
//! `(M − γh C − γ²h² K) b = M r2 + γh K r1`, `a = r1 + γh b`: one
//! [`BlockMatrix`] solve in O(masses). K and C are built by coloured finite
//! differences and kept for several steps (the W-property makes that safe);
//! they are rebuilt every few steps, after rejected steps, and whenever a
//! segment goes slack or taut or a mass touches or leaves the seabed. The
//! explicit time dependence (prescribed motions, waves) enters through
//! ∂f/∂t, by a forward difference: without it the stiff line components
//! lose an order under a moving fairlead.

use nalgebra::Matrix3;

use super::blocks::BlockMatrix;
use super::integrator::{Integrator, IntegratorError, OdeSystem, StepCounts};
use crate::physics::System;

const GAMMA: f64 = 1.0 + std::f64::consts::FRAC_1_SQRT_2;
/// Accepted steps between Jacobian rebuilds.
const REFRESH: usize = 12;

pub struct RosenbrockW {
    pub rtol: f64,
    pub atol: f64,
    pub max_step: f64,
    h: f64,
    counts: StepCounts,
    /// K, C, the mass matrix M, and the stage matrix A.
    stiffness: Option<BlockMatrix>,
    damping: Option<BlockMatrix>,
    mass: Option<BlockMatrix>,
    stage: Option<BlockMatrix>,
    since_jacobian: usize,
    topology: usize,
    rejected_in_a_row: usize,
    /// Jacobian rebuilds so far.
    pub jacobians: u64,
    f0: Vec<f64>,
    f1: Vec<f64>,
    ft: Vec<f64>,
    k1: Vec<f64>,
    k2: Vec<f64>,
    y1: Vec<f64>,
    rhs: Vec<f64>,
    tmp: Vec<f64>,
    sol: Vec<f64>,
    scratch: Vec<f64>,
}

impl RosenbrockW {
    pub fn new(dim: usize, rtol: f64, atol: f64, max_step: f64) -> Self {
        let v = || vec![0.0; dim];
        RosenbrockW {
            rtol,
            atol,
            max_step,
            h: (1e-3f64).min(max_step),
            counts: StepCounts::default(),
            stiffness: None,
            damping: None,
            mass: None,
            stage: None,
            since_jacobian: usize::MAX,
            topology: usize::MAX,
            rejected_in_a_row: 0,
            jacobians: 0,
            f0: v(),
            f1: v(),
            ft: v(),
            k1: v(),
            k2: v(),
            y1: v(),
            rhs: v(),
            tmp: v(),
            sol: v(),
            scratch: v(),
        }
    }

    /// Slack segments plus masses on the seabed at the last evaluation: when
    /// this changes, the Jacobian's contact pattern is out of date.
    fn topology(sys: &System) -> usize {
        (0..sys.lines.len()).map(|i| {
            let l = sys.line_loads(i);
            l.slack_segments * 7919 + l.seabed_nodes
        })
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
        let mut k = self.stiffness.take().unwrap_or_else(|| BlockMatrix::zeros(sys));
        k.fill_finite_difference(&x[..m], &base, 1e-9, skip_body, |q, out| {
            out.resize(m, 0.0);
            scratch[..m].copy_from_slice(q);
            sys.generalized_forces(t, scratch, out);
        });
        scratch.copy_from_slice(x);
        let mut c = self.damping.take().unwrap_or_else(|| BlockMatrix::zeros(sys));
        c.fill_finite_difference(&x[m..], &base, 1e-7, skip_body, |u, out| {
            out.resize(m, 0.0);
            scratch[m..].copy_from_slice(u);
            sys.generalized_forces(t, scratch, out);
        });
        if skip_body {
            // The body's motion is given: its rows and columns drop out.
            k.decouple_body(Matrix3::zeros());
            c.decouple_body(Matrix3::zeros());
            mass.decouple_body(Matrix3::identity());
        }
        self.stage.get_or_insert_with(|| mass.clone());
        self.stiffness = Some(k);
        self.damping = Some(c);
        self.mass = Some(mass);
        self.since_jacobian = 0;
        self.jacobians += 1;
    }

    /// Solves (I − γhJ) [a; b] = [r1; r2] for `r = [r1; r2]`, into `out`.
    fn stage_solve(&mut self, h: f64, r: &[f64], out: &mut [f64], prescribed: bool) -> Option<()> {
        let m = r.len() / 2;
        let (r1, r2) = r.split_at(m);
        let (k, mass, a) = (self.stiffness.as_ref()?, self.mass.as_ref()?, self.stage.as_ref()?);
        // rhs = M r2 + γh K r1
        mass.mul(r2, &mut self.rhs[..m]);
        k.mul(r1, &mut self.tmp[..m]);
        for i in 0..m {
            self.rhs[i] += GAMMA * h * self.tmp[i];
        }
        if prescribed {
            self.rhs[..3].copy_from_slice(&r2[..3]);
        }
        a.solve(&self.rhs[..m], false, &mut self.sol[..m])?;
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

impl Integrator for RosenbrockW {
    fn step(&mut self, ode: &mut dyn OdeSystem, t: &mut f64, x: &mut [f64], t_stop: f64) -> Result<(), IntegratorError> {
        let sys = ode.as_system().expect("the Rosenbrock–W integrator needs the coupled system's structure");
        let n = x.len();
        let prescribed = sys.body_is_prescribed();
        loop {
            let remaining = t_stop - *t;
            let h_try = self.h.min(self.max_step);
            let last = h_try >= remaining;
            let h = if last { remaining } else { h_try };
            let h_min = 1e-12 * t.abs().max(1.0);
            if h < h_min {
                if remaining <= h_min {
                    *t = t_stop;
                    return Ok(());
                }
                return Err(IntegratorError::StepUnderflow { t: *t, h });
            }
            sys.derivatives(*t, x, &mut self.f0);
            if !self.f0.iter().all(|v| v.is_finite()) {
                return Err(IntegratorError::NonFinite { t: *t });
            }
            if self.since_jacobian >= REFRESH || self.rejected_in_a_row >= 2 || Self::topology(sys) != self.topology {
                self.rebuild(sys, *t, x);
                sys.derivatives(*t, x, &mut self.f0);
            }
            // ∂f/∂t by a forward difference.
            let dt = 1e-7 * t.abs().max(1.0);
            sys.derivatives(*t + dt, x, &mut self.ft);
            for i in 0..n {
                self.ft[i] = (self.ft[i] - self.f0[i]) / dt;
            }
            // A = M − γh C − γ²h² K
            {
                let (mass, c, k) = (self.mass.as_ref().expect("built"), self.damping.as_ref().expect("built"), self.stiffness.as_ref().expect("built"));
                let a = self.stage.as_mut().expect("built");
                a.clone_from(mass);
                a.combine(1.0, c, -GAMMA * h);
                a.combine(1.0, k, -GAMMA * GAMMA * h * h);
            }
            for i in 0..n {
                self.f0[i] += GAMMA * h * self.ft[i];
            }
            let f0 = std::mem::take(&mut self.f0);
            let mut k1 = std::mem::take(&mut self.k1);
            let ok1 = self.stage_solve(h, &f0, &mut k1, prescribed);
            self.f0 = f0;
            if ok1.is_none() {
                self.k1 = k1;
                self.counts.rejected += 1;
                self.rejected_in_a_row += 1;
                self.h = h * 0.25;
                continue;
            }
            for i in 0..n {
                self.y1[i] = x[i] + h * k1[i];
            }
            sys.derivatives(*t + h, &self.y1, &mut self.f1);
            for i in 0..n {
                self.f1[i] -= 2.0 * k1[i] + GAMMA * h * self.ft[i];
            }
            let f1 = std::mem::take(&mut self.f1);
            let mut k2 = std::mem::take(&mut self.k2);
            let ok2 = self.stage_solve(h, &f1, &mut k2, prescribed);
            self.f1 = f1;
            let mut sum = 0.0;
            if ok2.is_some() {
                for i in 0..n {
                    let ynew = x[i] + h * (1.5 * k1[i] + 0.5 * k2[i]);
                    let e = 0.5 * h * (k1[i] + k2[i]);
                    let sc = self.atol + self.rtol * x[i].abs().max(ynew.abs());
                    sum += (e / sc).powi(2);
                    self.y1[i] = ynew;
                }
            }
            let err = if ok2.is_some() { (sum / n as f64).sqrt() } else { f64::INFINITY };
            if err <= 1.0 && self.y1.iter().all(|v| v.is_finite()) {
                x.copy_from_slice(&self.y1);
                *t = if last { t_stop } else { *t + h };
                self.counts.accepted += 1;
                self.since_jacobian += 1;
                self.rejected_in_a_row = 0;
                let fac = (0.9 / err.max(1e-10).sqrt()).clamp(0.2, 4.0);
                let h_new = (h * fac).min(self.max_step);
                self.h = if last { h_new.max(self.h) } else { h_new };
                self.k1 = k1;
                self.k2 = k2;
                return Ok(());
            }
            self.k1 = k1;
            self.k2 = k2;
            self.counts.rejected += 1;
            self.rejected_in_a_row += 1;
            let fac = if err.is_finite() { (0.9 / err.sqrt()).clamp(0.1, 0.9) } else { 0.1 };
            self.h = h * fac;
        }
    }

    fn reset(&mut self) {
        self.since_jacobian = usize::MAX;
    }

    fn counts(&self) -> StepCounts {
        self.counts
    }

    fn step_size(&self) -> f64 {
        self.h
    }
}
