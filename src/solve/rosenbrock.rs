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
//! The stages are taken in the transformed variables `u_i = Σ_j γ_ij k_j`
//! (Hairer and Wanner, IV.7.25), which need no product with J:
//!
//! ```text
//! (I/(γh) − J) u_i = f(t + α_i h, y + Σ_j a_ij u_j) + Σ_j (c_ij/h) u_j + γ_i h ∂f/∂t
//! ```
//!
//! with `a = α Γ⁻¹`, `c = diag(1/γ) − Γ⁻¹`, and `y' = y + Σ m_i u_i`,
//! `m = b Γ⁻¹`. For `q̇ = u, M u̇ = F(q, u)` with `J = [[0, I], [M⁻¹K, M⁻¹C]]`,
//! `K = ∂F/∂q`, `C = ∂F/∂u`, a stage `(I/(γh) − J)[a; b] = [r1; r2]` reduces
//! to `(M − γh C − γ²h² K) b = γh (M r2 + γh K r1)`, `a = γh (r1 + b)`: one
//! [`BlockMatrix`] solve in O(masses). K and C are built by coloured finite
//! differences and kept for several steps (the W-property makes that safe);
//! they are rebuilt every few steps, after rejected steps, and whenever a
//! mass touches or leaves the seabed. The
//! stiff part — the axial springs and dampers, whose direction turns with
//! the line — is replaced every step by its analytic value
//! ([`BlockMatrix::fill_spring_jacobian`]), and M is refreshed every step.
//! Errors are measured on the state (its root mean square) and on the
//! worst segment's axial force ([`axial_error`]), and the step is capped
//! at a few radians of the slowest axial mode. The explicit time
//! dependence enters through ∂f/∂t: in a steady sea, where it comes from
//! the prescribed motions alone, from the springs and dampers they pull on
//! ([`Model::forcing_rate`]); in waves, by a forward difference.

use nalgebra::Matrix3;

use super::blocks::{BlockFactors, BlockMatrix};
use super::controller::StepController;
use super::integrator::{next_step, Integrator, IntegratorError, StepCounts, Stepper};
use crate::physics::{Model, System};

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

/// The tableau in the transformed variables `u = Γ k` (Hairer and Wanner,
/// IV.7.25): stage weights `a = α Γ⁻¹`, `c = diag(1/γ) − Γ⁻¹`, solution
/// weights `m = b Γ⁻¹` and error weights `(b − b̂) Γ⁻¹`, with each stage's
/// time `Σ_j α_ij` and `γ_i = γ + Σ_j γ_ij`.
struct Transformed {
    a: [[f64; 4]; 4],
    c: [[f64; 4]; 4],
    m: [f64; 4],
    e: [f64; 4],
    time: [f64; 4],
    gamma: [f64; 4],
}

impl Transformed {
    /// Computed at compile time (hence the `while` loops).
    const fn new() -> Self {
        // Γ⁻¹ by forward substitution: Γ is lower triangular, γ on its diagonal.
        let mut inv = [[0.0; 4]; 4];
        let mut col = 0;
        while col < 4 {
            let mut i = col;
            while i < 4 {
                let mut sum = if i == col { 1.0 } else { 0.0 };
                let mut j = col;
                while j < i {
                    sum -= GAMMA_OFF[i][j] * inv[j][col];
                    j += 1;
                }
                inv[i][col] = sum / GAMMA;
                i += 1;
            }
            col += 1;
        }
        let mut tab = Transformed {
            a: [[0.0; 4]; 4],
            c: [[0.0; 4]; 4],
            m: [0.0; 4],
            e: [0.0; 4],
            time: [0.0; 4],
            gamma: [GAMMA; 4],
        };
        let mut i = 0;
        while i < 4 {
            let mut j = 0;
            while j < 4 {
                // a = α Γ⁻¹ (α is strictly lower, of three columns).
                let mut l = 0;
                while l < 3 {
                    tab.a[i][j] += ALPHA[i][l] * inv[l][j];
                    l += 1;
                }
                // c, strictly lower: its diagonal multiplies no earlier stage.
                if j < i {
                    tab.c[i][j] = -inv[i][j];
                }
                tab.m[j] += B[i] * inv[i][j];
                tab.e[j] += (B[i] - B_HAT[i]) * inv[i][j];
                j += 1;
            }
            let mut l = 0;
            while l < 3 {
                tab.time[i] += ALPHA[i][l];
                tab.gamma[i] += GAMMA_OFF[i][l];
                l += 1;
            }
            i += 1;
        }
        tab
    }
}

/// The transformed tableau.
const TABLEAU: Transformed = Transformed::new();

/// Accepted steps between finite-difference rebuilds (the springs are
/// analytic every step). 100 rather than 50: on the forced-heave line with
/// 10, 400 and 1 000 masses and 8 × 100, the same steps within 1% and the
/// same tensions within 2e-5, in 1.5% fewer instructions.
const REFRESH: usize = 100;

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
    /// K, the mass matrix M, and the stage matrix A.
    stiffness: Option<BlockMatrix>,
    mass: Option<BlockMatrix>,
    stage: Option<BlockMatrix>,
    since_jacobian: usize,
    topology: usize,
    rejected_in_a_row: usize,
    /// Jacobian rebuilds so far.
    pub jacobians: u64,
    /// Stage unknowns u_i, stage state and slope, ∂f/∂t.
    u: [Vec<f64>; 4],
    ystage: Vec<f64>,
    fstage: Vec<f64>,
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

/// The largest error of any segment's axial force, `max |δN| / sc`, from
/// the error `e` of the state: positions alone are a poor guide, since a
/// millimetre of stretch is tens of kilonewtons. `δN = k t·(δb − δa) +
/// c t·(δv_b − δv_a)` at the points and tensions of the system's last
/// evaluation, scaled by `rtol (|N| + W)` with `W` the line's submerged
/// weight, the natural scale of its tension.
///
/// The largest, not a mean: a mean over the segments lets a local error (a
/// snap near the anchor, a mass meeting the seabed) shrink as the line is
/// refined. Measured on the report's line in forced heave with 1 000 masses
/// (5 s from its static start, whose first half second carries slack
/// waves): at a tolerance of 1e-3 the root mean square let the peak tension
/// reach 253 kN against 103.0 kN for Dormand–Prince at 1e-8; the largest
/// keeps it within 0.3%.
pub(crate) fn axial_error(sys: &System, e: &[f64], rtol: f64) -> f64 {
    let m = sys.model.dof();
    let mut largest = 0.0f64;
    let g = sys.model.sea.gravity;
    let layout = sys.model.layout();
    for (i, line) in sys.model.lines.iter().enumerate() {
        let (pos, tension) = (sys.ws.line_points(i), &sys.ws.line_loads(i).tension);
        let weight = line
            .weight_in_water(sys.model.sea.density, g)
            .abs()
            .max(1.0);
        // Error of point p's position and velocity (P0 with the body's translation; the far end is exact).
        let at = |p: usize, shift: usize| -> nalgebra::Vector2<f64> {
            match p {
                0 => nalgebra::Vector2::new(e[shift], e[shift + 1]),
                p if p <= line.n => layout.node(&e[shift..], i, p - 1),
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
            let seg = &line.segments[j - 1];
            let dn = seg.stiffness * t.dot(&(at(j, 0) - at(j - 1, 0)))
                + seg.damping * t.dot(&(at(j, m) - at(j - 1, m)));
            largest = largest.max((dn / (rtol * (tension[j - 1].abs() + weight))).abs());
        }
    }
    largest
}

/// A matrix [`RosenbrockW::rebuild`] made.
fn built(m: &Option<BlockMatrix>) -> &BlockMatrix {
    m.as_ref().expect("built by rebuild")
}

/// The matrix in `slot`, taken for a rebuild to fill again, or a new one
/// shaped for `sys` the first time.
fn reuse(slot: &mut Option<BlockMatrix>, sys: &Model) -> BlockMatrix {
    slot.take().unwrap_or_else(|| BlockMatrix::zeros(sys))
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
            mass: None,
            stage: None,
            since_jacobian: usize::MAX,
            topology: usize::MAX,
            rejected_in_a_row: 0,
            jacobians: 0,
            u: std::array::from_fn(|_| v()),
            ystage: v(),
            fstage: v(),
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
        (0..sys.model.lines.len())
            .map(|i| sys.ws.line_loads(i).seabed_nodes)
            .fold(0usize, |a, v| a.wrapping_mul(31).wrapping_add(v))
    }

    /// Rebuilds K = ∂F/∂q, C = ∂F/∂u and M at (t, x).
    fn rebuild(&mut self, sys: &mut System, t: f64, x: &[f64]) {
        let m = sys.model.dof();
        let skip_body = sys.model.body_is_prescribed();
        // F at (t, x), in the space of the stage solves' products.
        let base = &mut self.tmp[..m];
        sys.generalized_forces(t, x, base);
        self.topology = Self::topology(sys);
        // Mass blocks at this state.
        let mut mass = reuse(&mut self.mass, &sys.model);
        mass.body = sys.model.body.mass_block();
        for (i, lb) in mass.lines.iter_mut().enumerate() {
            lb.diag.copy_from_slice(&sys.ws.line_loads(i).mass);
        }
        let scratch = &mut self.scratch;
        scratch.copy_from_slice(x);
        // K's and C's differences go into K's and A's space (both are
        // rebuilt from the rest at every step), the rest into its own.
        let mut k = reuse(&mut self.stiffness, &sys.model);
        k.fill_finite_difference(&x[..m], base, 1e-9, skip_body, false, |q, out| {
            out.resize(m, 0.0);
            scratch[..m].copy_from_slice(q);
            sys.generalized_forces(t, scratch, out);
        });
        scratch.copy_from_slice(x);
        let mut c = reuse(&mut self.stage, &sys.model);
        c.fill_finite_difference(&x[m..], base, 1e-7, skip_body, false, |u, out| {
            out.resize(m, 0.0);
            scratch[m..].copy_from_slice(u);
            sys.generalized_forces(t, scratch, out);
        });
        // The springs' share, analytic, at the same state.
        sys.generalized_forces(t, x, base);
        let (mut sk, mut sc) = (
            reuse(&mut self.spring_k, &sys.model),
            reuse(&mut self.spring_c, &sys.model),
        );
        sk.fill_spring_jacobian(&mut sc, (&sys.model, &sys.ws), t, x);
        let (mut rest_k, mut rest_c) = (
            reuse(&mut self.rest_k, &sys.model),
            reuse(&mut self.rest_c, &sys.model),
        );
        rest_k.assign_sum(&[(1.0, &k), (-1.0, &sk)]);
        rest_c.assign_sum(&[(1.0, &c), (-1.0, &sc)]);
        self.stiffness = Some(k);
        self.stage = Some(c);
        self.rest_k = Some(rest_k);
        self.rest_c = Some(rest_c);
        self.spring_k = Some(sk);
        self.spring_c = Some(sc);
        self.mass = Some(mass);
        self.since_jacobian = 0;
        self.jacobians += 1;
    }

    /// K = rest + springs now, the springs' C, and M, from the system's
    /// last evaluation, which must be at (t, x).
    fn update_linearisation(&mut self, sys: &System, t: f64, x: &[f64]) -> Option<()> {
        let (sk, sc) = (self.spring_k.as_mut()?, self.spring_c.as_mut()?);
        sk.fill_spring_jacobian(sc, (&sys.model, &sys.ws), t, x);
        let k = self.stiffness.as_mut()?;
        k.assign_sum(&[(1.0, self.rest_k.as_ref()?), (1.0, sk)]);
        let mass = self.mass.as_mut()?;
        for (i, lb) in mass.lines.iter_mut().enumerate() {
            lb.diag.copy_from_slice(&sys.ws.line_loads(i).mass);
        }
        if sys.model.body_is_prescribed() {
            // The body's motion is given: its rows and columns drop out.
            k.decouple_body(Matrix3::zeros());
            mass.decouple_body(Matrix3::identity());
        }
        Some(())
    }

    /// Solves (I/(γh) − J) [a; b] = [r1; r2] for `r = [r1; r2]`, into `out`.
    fn stage_solve(&mut self, h: f64, r: &[f64], out: &mut [f64], prescribed: bool) -> Option<()> {
        let m = r.len() / 2;
        let gh = GAMMA * h;
        let (r1, r2) = r.split_at(m);
        let (k, mass, a) = (
            self.stiffness.as_ref()?,
            self.mass.as_ref()?,
            self.stage.as_ref()?,
        );
        // rhs = γh (M r2 + γh K r1)
        mass.mul_block_diagonal(r2, &mut self.rhs[..m]);
        k.mul(r1, &mut self.tmp[..m]);
        for (rhs, kr) in self.rhs[..m].iter_mut().zip(&self.tmp[..m]) {
            *rhs = gh * (*rhs + gh * kr);
        }
        if prescribed {
            // A given motion: the body's rows of J are zero, and A's body block is I.
            for (rhs, r2) in self.rhs[..3].iter_mut().zip(&r2[..3]) {
                *rhs = gh * r2;
            }
        }
        // A was factored by the step.
        a.solve_factored(&self.factors, &self.rhs[..m], &mut self.sol[..m])?;
        let (oa, ob) = out.split_at_mut(m);
        ob.copy_from_slice(&self.sol[..m]);
        for ((oa, r1), b) in oa.iter_mut().zip(r1).zip(ob.iter()) {
            *oa = gh * (r1 + b);
        }
        if prescribed {
            for (oa, r1) in oa[..3].iter_mut().zip(&r1[..3]) {
                *oa = gh * r1;
            }
        }
        Some(())
    }
}

impl RosenbrockW {
    /// Stage `i` of a step of `h` from `(t, x)`, with `self.f0 = f(t, x)`,
    /// `self.ft = ∂f/∂t` and A factored: `self.u[i]`.
    fn stage(
        &mut self,
        sys: &mut System,
        t: f64,
        x: &[f64],
        h: f64,
        i: usize,
        prescribed: bool,
    ) -> Option<()> {
        let (a, c) = (TABLEAU.a[i], TABLEAU.c[i]);
        if i == 0 {
            self.fstage.copy_from_slice(&self.f0);
        } else {
            self.ystage.copy_from_slice(x);
            for (&a, uj) in a.iter().zip(&self.u[..i]) {
                for (y, uj) in self.ystage.iter_mut().zip(uj) {
                    *y += a * uj;
                }
            }
            let time = t + TABLEAU.time[i] * h;
            sys.derivatives(time, &self.ystage, &mut self.fstage);
        }
        // r = f_i + Σ_j (c_ij/h) u_j + γ_i h f_t
        let gamma_h = TABLEAU.gamma[i] * h;
        for (f, ft) in self.fstage.iter_mut().zip(&self.ft) {
            *f += gamma_h * ft;
        }
        for (&c, uj) in c.iter().zip(&self.u[..i]) {
            let c_h = c / h;
            for (f, uj) in self.fstage.iter_mut().zip(uj) {
                *f += c_h * uj;
            }
        }
        let rhs = std::mem::take(&mut self.fstage);
        let mut ui = std::mem::take(&mut self.u[i]);
        let solved = self.stage_solve(h, &rhs, &mut ui, prescribed);
        self.fstage = rhs;
        self.u[i] = ui;
        solved
    }
}

impl RosenbrockW {
    /// f0 = f(t, x), the Jacobian's parts (rebuilt when due) and ∂f/∂t.
    fn linearise(&mut self, sys: &mut System, t: f64, x: &[f64]) -> Result<(), IntegratorError> {
        sys.derivatives(t, x, &mut self.f0);
        if !self.f0.iter().all(|v| v.is_finite()) {
            return Err(IntegratorError::NonFinite { t });
        }
        if self.since_jacobian >= REFRESH
            || self.rejected_in_a_row >= 2
            || Self::topology(sys) != self.topology
        {
            self.rebuild(sys, t, x);
            sys.derivatives(t, x, &mut self.f0);
        }
        self.update_linearisation(sys, t, x)
            .expect("built by rebuild");
        if sys.model.sea_is_steady() {
            // ∂f/∂t through the prescribed motions, at f0's evaluation.
            sys.model.forcing_rate(t, &sys.ws, &mut self.ft);
        } else {
            // Waves drive every segment and the hull: ∂f/∂t by a forward
            // difference.
            let dt = 1e-7 * t.abs().max(1.0);
            sys.derivatives(t + dt, x, &mut self.ft);
            for (ft, f0) in self.ft.iter_mut().zip(&self.f0) {
                *ft = (*ft - f0) / dt;
            }
        }
        Ok(())
    }

    /// A = M − γh C − γ²h² K, C = rest + springs (a given motion: the
    /// body's block I, its couplings zero, as M's and K's), factored.
    /// Whether it could be.
    fn factor_stage_matrix(&mut self, h: f64, prescribed: bool) -> bool {
        let (mass, k) = (built(&self.mass), built(&self.stiffness));
        let (rest_c, spring_c) = (built(&self.rest_c), built(&self.spring_c));
        let a = self.stage.as_mut().expect("built by rebuild");
        let gh = GAMMA * h;
        a.assign_sum(&[(1.0, mass), (-gh, rest_c), (-gh, spring_c), (-gh * gh, k)]);
        if prescribed {
            a.decouple_body(Matrix3::identity());
        }
        a.factor(false, &mut self.factors).is_some()
    }

    /// y' = y + Σ m_i u_i into `ynew` and the error Σ e_i u_i, the terms in
    /// the stages' order; the error's norm: the state's root mean square,
    /// or the worst axial force.
    fn combine(&mut self, sys: &System, x: &[f64]) -> f64 {
        let n = x.len();
        let (m, w) = (TABLEAU.m, TABLEAU.e);
        let [u0, u1, u2, u3] = &self.u;
        let (u0, u1, u2, u3) = (&u0[..n], &u1[..n], &u2[..n], &u3[..n]);
        let (ynew, error) = (&mut self.ynew[..n], &mut self.error[..n]);
        for v in 0..n {
            ynew[v] = x[v] + (0.0 + m[0] * u0[v] + m[1] * u1[v] + m[2] * u2[v] + m[3] * u3[v]);
            error[v] = 0.0 + w[0] * u0[v] + w[1] * u1[v] + w[2] * u2[v] + w[3] * u3[v];
        }
        let mut sum = 0.0;
        for ((&xv, &yv), &e) in x.iter().zip(ynew.iter()).zip(error.iter()) {
            let sc = self.atol + self.rtol * xv.abs().max(yv.abs());
            sum += (e / sc).powi(2);
        }
        (sum / n as f64)
            .sqrt()
            .max(axial_error(sys, &self.error, self.rtol))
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
        let prescribed = sys.model.body_is_prescribed();
        loop {
            let Some((h, last)) = next_step(self.h, self.max_step, t, t_stop)? else {
                return Ok(());
            };
            self.linearise(sys, *t, x)?;
            let mut ok = self.factor_stage_matrix(h, prescribed);
            for i in 0..4 {
                if !ok {
                    break;
                }
                ok = self.stage(sys, *t, x, h, i, prescribed).is_some();
            }
            let err = if ok {
                self.combine(sys, x)
            } else {
                f64::INFINITY
            };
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

#[cfg(test)]
mod tests {
    use super::*;

    /// One step of the transformed method on `y' = λy` from `y = 1`, with
    /// the exact Jacobian: the stability function R(z), z = hλ, and the
    /// embedded solution's.
    fn stability(z: f64) -> (f64, f64) {
        let tab = TABLEAU;
        let h = 1.0;
        let mut u = [0.0; 4];
        for i in 0..4 {
            let y: f64 = 1.0 + (0..i).map(|j| tab.a[i][j] * u[j]).sum::<f64>();
            let r = z * y + (0..i).map(|j| tab.c[i][j] / h * u[j]).sum::<f64>();
            u[i] = r / (1.0 / (GAMMA * h) - z);
        }
        let y1 = 1.0 + (0..4).map(|i| tab.m[i] * u[i]).sum::<f64>();
        let embedded = y1 - (0..4).map(|i| tab.e[i] * u[i]).sum::<f64>();
        (y1, embedded)
    }

    #[test]
    fn the_transformed_tableau_is_third_order_with_a_second_order_estimate() {
        // Halving z divides the error by 2^(p+1): 16 for p = 3, 8 for p = 2.
        let err = |z: f64| {
            let (r, embedded) = stability(z);
            ((r - z.exp()).abs(), (embedded - z.exp()).abs())
        };
        let (big, small) = (err(0.02), err(0.01));
        let (ratio, embedded_ratio) = (big.0 / small.0, big.1 / small.1);
        assert!((ratio - 16.0).abs() < 0.5, "ratio {ratio}");
        assert!((embedded_ratio - 8.0).abs() < 0.5, "ratio {embedded_ratio}");
    }

    #[test]
    fn the_transformed_tableau_is_l_stable() {
        for z in [-1e2, -1e4, -1e8] {
            let (r, _) = stability(z);
            assert!(r.abs() < 20.0 / z.abs(), "R({z}) = {r}");
        }
        for z in [-0.1, -1.0, -10.0] {
            assert!(stability(z).0.abs() < 1.0);
        }
    }
}
