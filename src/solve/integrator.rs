//! Time integration of `ẋ = f(t, x)` (docs/model.md, "Equations of motion").
//!
//! [`Integrator`] is the small interface every scheme implements: take one
//! accepted step, never past a given time. [`DormandPrince`] is the adaptive
//! explicit Runge–Kutta 5(4) pair the report used through MATLAB's ode45,
//! with the error per component scaled by `atol + rtol·|x|` and a PI step
//! controller ([`StepController`], shared with the Rosenbrock–W method).

use super::controller::StepController;

/// A system of first-order ODEs.
pub trait OdeSystem {
    /// `dx = f(t, x)`.
    fn derivatives(&mut self, t: f64, x: &[f64], dx: &mut [f64]);

    /// The error of a step in what the state's components alone do not
    /// weigh, scaled so that 1 is the relative tolerance `rtol`: `error` is
    /// the step's error estimate of each component, the last evaluation
    /// being at its end. By default nothing more is weighed.
    fn derived_error(&self, _error: &[f64], _rtol: f64) -> f64 {
        0.0
    }
}

impl OdeSystem for crate::physics::System {
    fn derivatives(&mut self, t: f64, x: &[f64], dx: &mut [f64]) {
        crate::physics::System::derivatives(self, t, x, dx)
    }

    /// The segments' axial forces ([`super::rosenbrock::axial_error`]).
    fn derived_error(&self, error: &[f64], rtol: f64) -> f64 {
        super::rosenbrock::axial_error(self, error, rtol)
    }
}

/// Why a step could not be taken.
#[derive(Clone, Debug, PartialEq, thiserror::Error)]
pub enum IntegratorError {
    #[error("the state became non-finite (NaN or infinite) at t = {t:.4} s")]
    NonFinite { t: f64 },
    #[error("the step size fell to {h:.3e} s at t = {t:.4} s: the tolerance can no longer be met")]
    StepUnderflow { t: f64, h: f64 },
}

/// Counters of an integrator's work.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq)]
pub struct StepCounts {
    pub accepted: u64,
    pub rejected: u64,
    /// Of the accepted steps, those the linearly implicit method took.
    pub implicit: u64,
}

/// What every integrator keeps and reports, whatever system it steps.
pub trait Stepper {
    /// Forget any derivative cached from the last step (after the state was
    /// changed from outside).
    fn reset(&mut self);
    fn counts(&self) -> StepCounts;
    /// The step size it would try next (s).
    fn step_size(&self) -> f64;
    /// Sets the step size to try next (s), within its largest step.
    fn set_step_size(&mut self, h: f64);
    /// Whether its steps may stride over output times, the outputs being
    /// interpolated (true for schemes whose steps are much longer than the
    /// output interval); otherwise every output time is a step's end.
    fn strides_outputs(&self) -> bool {
        false
    }
}

/// One accepted step at a time, of a system of type `S`: an explicit
/// scheme takes any [`OdeSystem`]; the implicit one needs the coupled
/// [`crate::physics::System`] itself, for its mass matrix and Jacobian
/// blocks, and says so in its type.
pub trait Integrator<S: ?Sized>: Stepper {
    /// Advances `x` from `*t` by one accepted step, never beyond `t_stop`.
    fn step(
        &mut self,
        sys: &mut S,
        t: &mut f64,
        x: &mut [f64],
        t_stop: f64,
    ) -> Result<(), IntegratorError>;
}

/// The step to try from `*t`: `h` capped by `max_step` and cut to land on
/// `t_stop` (`last`). `None` when already at `t_stop` to rounding (then `*t`
/// is set to it); an error when the step has collapsed.
pub(crate) fn next_step(
    h: f64,
    max_step: f64,
    t: &mut f64,
    t_stop: f64,
) -> Result<Option<(f64, bool)>, IntegratorError> {
    let remaining = t_stop - *t;
    let h_try = h.min(max_step);
    let last = h_try >= remaining;
    let h = if last { remaining } else { h_try };
    let h_min = 1e-12 * t.abs().max(1.0);
    if h < h_min {
        if remaining <= h_min {
            *t = t_stop;
            return Ok(None);
        }
        return Err(IntegratorError::StepUnderflow { t: *t, h });
    }
    Ok(Some((h, last)))
}

// Dormand–Prince 5(4) tableau.
const C: [f64; 7] = [0.0, 1.0 / 5.0, 3.0 / 10.0, 4.0 / 5.0, 8.0 / 9.0, 1.0, 1.0];
const A: [[f64; 6]; 7] = [
    [0.0; 6],
    [1.0 / 5.0, 0.0, 0.0, 0.0, 0.0, 0.0],
    [3.0 / 40.0, 9.0 / 40.0, 0.0, 0.0, 0.0, 0.0],
    [44.0 / 45.0, -56.0 / 15.0, 32.0 / 9.0, 0.0, 0.0, 0.0],
    [
        19372.0 / 6561.0,
        -25360.0 / 2187.0,
        64448.0 / 6561.0,
        -212.0 / 729.0,
        0.0,
        0.0,
    ],
    [
        9017.0 / 3168.0,
        -355.0 / 33.0,
        46732.0 / 5247.0,
        49.0 / 176.0,
        -5103.0 / 18656.0,
        0.0,
    ],
    [
        35.0 / 384.0,
        0.0,
        500.0 / 1113.0,
        125.0 / 192.0,
        -2187.0 / 6784.0,
        11.0 / 84.0,
    ],
];
/// Fifth-order minus embedded fourth-order weights.
const E: [f64; 7] = [
    71.0 / 57600.0,
    0.0,
    -71.0 / 16695.0,
    71.0 / 1920.0,
    -17253.0 / 339200.0,
    22.0 / 525.0,
    -1.0 / 40.0,
];

/// Adaptive Dormand–Prince 5(4) with first-same-as-last.
#[derive(Clone, Debug)]
pub struct DormandPrince {
    pub rtol: f64,
    pub atol: f64,
    /// Relative tolerance of the system's derived error
    /// ([`OdeSystem::derived_error`]: a mooring's axial forces).
    pub tension_rtol: f64,
    pub max_step: f64,
    h: f64,
    control: StepController,
    k: [Vec<f64>; 7],
    stage: Vec<f64>,
    /// The last step's error estimate of each component.
    error: Vec<f64>,
    fsal_valid: bool,
    counts: StepCounts,
}

impl DormandPrince {
    pub fn new(dim: usize, rtol: f64, atol: f64, max_step: f64) -> Self {
        DormandPrince {
            rtol,
            atol,
            tension_rtol: crate::scenario::Solver::default().tension_rtol,
            max_step,
            h: (1e-3f64).min(max_step),
            control: StepController::dormand_prince(),
            k: std::array::from_fn(|_| vec![0.0; dim]),
            stage: vec![0.0; dim],
            error: vec![0.0; dim],
            fsal_valid: false,
            counts: StepCounts::default(),
        }
    }
}

impl DormandPrince {
    /// The length of the state it steps.
    pub fn dimension(&self) -> usize {
        self.stage.len()
    }
}

impl<S: OdeSystem + ?Sized> Integrator<S> for DormandPrince {
    fn step(
        &mut self,
        sys: &mut S,
        t: &mut f64,
        x: &mut [f64],
        t_stop: f64,
    ) -> Result<(), IntegratorError> {
        let n = x.len();
        if !self.fsal_valid {
            let (k0, _) = self.k.split_at_mut(1);
            sys.derivatives(*t, x, &mut k0[0]);
            self.fsal_valid = true;
            if !k0[0].iter().all(|v| v.is_finite()) {
                return Err(IntegratorError::NonFinite { t: *t });
            }
        }
        loop {
            let Some((h, last)) = next_step(self.h, self.max_step, t, t_stop)? else {
                return Ok(());
            };
            for s in 1..7 {
                for (i, (stage, xi)) in self.stage.iter_mut().zip(x.iter()).enumerate() {
                    let mut acc = 0.0;
                    for (a, k) in A[s][..s].iter().zip(&self.k) {
                        acc += a * k[i];
                    }
                    *stage = xi + h * acc;
                }
                let (_, rest) = self.k.split_at_mut(s);
                sys.derivatives(*t + C[s] * h, &self.stage, &mut rest[0]);
            }
            // stage now holds the fifth-order solution; estimate its error.
            let mut sum = 0.0;
            for (i, (xi, stage)) in x.iter().zip(&self.stage).enumerate() {
                let mut e = 0.0;
                for (ej, k) in E.iter().zip(&self.k) {
                    e += ej * k[i];
                }
                self.error[i] = h * e;
                let sc = self.atol + self.rtol * xi.abs().max(stage.abs());
                let r = h * e / sc;
                sum += r * r;
            }
            // The last stage was evaluated at the step's end (FSAL).
            let derived = sys.derived_error(&self.error, self.tension_rtol);
            let err = (sum / n as f64).sqrt().max(derived);
            if !err.is_finite() {
                self.counts.rejected += 1;
                self.h = self.control.rejected(h, err);
                if self.h < 1e-12 * t.abs().max(1.0) {
                    return Err(IntegratorError::NonFinite { t: *t });
                }
                continue;
            }
            if err <= 1.0 {
                let h_new = self.control.accepted(h, err).min(self.max_step);
                x.copy_from_slice(&self.stage);
                self.k.swap(0, 6);
                *t = if last { t_stop } else { *t + h };
                self.counts.accepted += 1;
                // A step cut short to land on t_stop does not shrink the next one.
                self.h = if last { h_new.max(self.h) } else { h_new };
                return Ok(());
            }
            self.counts.rejected += 1;
            self.h = self.control.rejected(h, err);
        }
    }
}

impl Stepper for DormandPrince {
    fn reset(&mut self) {
        self.fsal_valid = false;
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
}

#[cfg(test)]
mod tests {
    use super::*;

    struct Oscillator {
        omega: f64,
    }

    impl OdeSystem for Oscillator {
        fn derivatives(&mut self, _t: f64, x: &[f64], dx: &mut [f64]) {
            dx[0] = x[1];
            dx[1] = -self.omega * self.omega * x[0];
        }
    }

    #[test]
    fn harmonic_oscillator_matches_closed_form() {
        let mut sys = Oscillator { omega: 2.0 };
        let mut ig = DormandPrince::new(2, 1e-10, 1e-12, 1.0);
        let (mut t, mut x) = (0.0, vec![1.0, 0.0]);
        while t < 10.0 {
            ig.step(&mut sys, &mut t, &mut x, 10.0).unwrap();
        }
        assert_eq!(t, 10.0);
        assert!((x[0] - (20.0f64).cos()).abs() < 1e-8, "{}", x[0]);
        assert!((x[1] + 2.0 * (20.0f64).sin()).abs() < 1e-8);
        assert!(ig.counts().accepted > 10);
    }

    #[test]
    fn blow_up_is_reported_not_returned() {
        struct Blow;
        impl OdeSystem for Blow {
            fn derivatives(&mut self, _t: f64, x: &[f64], dx: &mut [f64]) {
                dx[0] = x[0] * x[0];
            }
        }
        let mut ig = DormandPrince::new(1, 1e-8, 1e-8, 1.0);
        let (mut t, mut x) = (0.0, vec![1.0]);
        let mut result = Ok(());
        while t < 2.0 && result.is_ok() {
            result = ig.step(&mut Blow, &mut t, &mut x, 2.0);
        }
        assert!(result.is_err(), "x = 1/(1 − t) blows up at t = 1");
        assert!(x[0].is_finite(), "the last good state is kept");
    }
}
