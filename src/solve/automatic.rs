//! The default integrator: Dormand–Prince, handing over to Rosenbrock–W
//! where the linearly implicit method takes much longer steps (docs/model.md,
//! "Equations of motion").
//!
//! An explicit step must resolve the fastest axial mode of the lines: with
//! short, taut segments that, and not the forcing, sets Dormand–Prince's
//! step, whatever the tolerance. Rosenbrock–W is not held by it (only by
//! [`RosenbrockW::AXIAL_STEP`] radians of the slowest axial mode), but where
//! the forcing sets the step its third order needs more, dearer steps, and
//! across slack–taut snaps and seabed contacts it is the less accurate of
//! the two. So:
//!
//! - the implicit method is tried only while every segment is taut and no
//!   mass is on the seabed, and handed back the moment that stops;
//! - a trial lasts [`TRIAL`] steps, and it is kept only if its steps are on
//!   average at least [`GAIN`] times the explicit ones (a Rosenbrock–W step
//!   costs 1.7–2.5 explicit ones, measured on the report's line with its 10
//!   masses and with 8 lines × 100); a failed trial waits twice as long as the last before
//!   the next one;
//! - a kept implicit method hands back when its steps fall below half that
//!   margin, and a failed implicit step hands back at once (the explicit
//!   method retries from the same state).
//!
//! Rosenbrock–W runs at [`IMPLICIT_TOLERANCE`] times the requested
//! tolerance, at most 1e-3: its error is measured on every segment's axial
//! force as well as the state, and at the same number is far stricter than
//! Dormand–Prince's (measured on the report's line in forced heave, 300 s:
//! at 1e-3 the peak and trough tensions within 0.01% and 0.2% of the
//! converged ones, in 4 578 steps against Dormand–Prince's 46 987 at 1e-6;
//! refined to 400 and 1 000 masses, within 0.5% through the slack waves of
//! its start). The choice is made from the state and the step sizes alone,
//! so a run is reproducible.

use super::integrator::{DormandPrince, Integrator, IntegratorError, StepCounts, Stepper};
use super::rosenbrock::RosenbrockW;
use crate::physics::System;

/// Implicit steps in a trial.
pub const TRIAL: usize = 30;
/// How many times longer the implicit steps must be, on average.
pub const GAIN: f64 = 3.0;
/// Rosenbrock–W's tolerance, relative to the requested one (at most 1e-3).
pub const IMPLICIT_TOLERANCE: f64 = 1000.0;
/// Weight of the newest step in the running means of the step sizes.
const MEAN_WEIGHT: f64 = 1.0 / 16.0;

/// Which method takes the steps now.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
enum Method {
    Explicit,
    Implicit,
}

pub struct Automatic {
    explicit: DormandPrince,
    implicit: RosenbrockW,
    method: Method,
    /// Running means of each method's step size (s).
    explicit_step: f64,
    implicit_step: f64,
    /// Explicit steps since the last trial, and how many to wait for the next.
    since_trial: usize,
    wait: usize,
    /// Implicit steps of the current trial (`None` once it is kept).
    trial: Option<usize>,
}

/// Whether every segment of every line is taut and no mass is on the seabed,
/// at the system's last evaluation.
fn smooth(sys: &System) -> bool {
    (0..sys.model.lines.len()).all(|i| {
        let loads = sys.ws.line_loads(i);
        loads.slack_segments == 0 && loads.seabed_nodes == 0
    })
}

fn running_mean(mean: f64, h: f64) -> f64 {
    if mean == 0.0 {
        h
    } else {
        mean + MEAN_WEIGHT * (h - mean)
    }
}

impl Automatic {
    /// `explicit` handing over to Rosenbrock–W at its loosened tolerances,
    /// whose largest step is `implicit_cap` (its axial-mode cap).
    pub fn new(explicit: DormandPrince, implicit_cap: f64) -> Self {
        let loose = |tol: f64| (tol * IMPLICIT_TOLERANCE).min(1e-3);
        let (dim, rtol, atol) = (explicit.dimension(), explicit.rtol, explicit.atol);
        Automatic {
            explicit,
            implicit: RosenbrockW::new(dim, loose(rtol), loose(atol), implicit_cap),
            method: Method::Explicit,
            explicit_step: 0.0,
            implicit_step: 0.0,
            since_trial: 0,
            wait: TRIAL,
            trial: None,
        }
    }

    fn hand_to_implicit(&mut self) {
        self.method = Method::Implicit;
        self.implicit.reset();
        self.implicit.set_step_size(2.0 * self.explicit_step);
        self.implicit_step = 0.0;
        self.trial = Some(0);
    }

    fn hand_to_explicit(&mut self) {
        self.method = Method::Explicit;
        self.explicit.reset();
        self.explicit.set_step_size(self.explicit_step);
        self.since_trial = 0;
    }

    /// After an accepted explicit step: whether a trial is due.
    fn after_explicit(&mut self, sys: &System) {
        self.explicit_step = running_mean(self.explicit_step, self.explicit.step_size());
        self.since_trial += 1;
        let room = self.implicit.max_step >= GAIN * self.explicit_step;
        if self.since_trial >= self.wait && room && smooth(sys) {
            self.hand_to_implicit();
        }
    }

    /// After an accepted implicit step: whether to hand back.
    fn after_implicit(&mut self, sys: &System) {
        self.implicit_step = running_mean(self.implicit_step, self.implicit.step_size());
        if !smooth(sys) {
            self.trial = None;
            self.hand_to_explicit();
            return;
        }
        let ratio = self.implicit_step / self.explicit_step;
        match self.trial {
            Some(n) if n + 1 < TRIAL => self.trial = Some(n + 1),
            Some(_) if ratio < GAIN => {
                self.wait = self.wait.max(TRIAL).saturating_mul(2);
                self.trial = None;
                self.hand_to_explicit();
            }
            Some(_) => self.trial = None,
            None if ratio < 0.5 * GAIN => self.hand_to_explicit(),
            None => {}
        }
    }
}

impl Integrator<System> for Automatic {
    fn step(
        &mut self,
        sys: &mut System,
        t: &mut f64,
        x: &mut [f64],
        t_stop: f64,
    ) -> Result<(), IntegratorError> {
        match self.method {
            Method::Explicit => {
                self.explicit.step(sys, t, x, t_stop)?;
                self.after_explicit(sys);
            }
            Method::Implicit => match self.implicit.step(sys, t, x, t_stop) {
                Ok(()) => self.after_implicit(sys),
                // A failed implicit step leaves the state as it was: the
                // explicit method tries from there, and reports if it fails.
                Err(_) => {
                    self.trial = None;
                    self.wait = self.wait.max(TRIAL).saturating_mul(2);
                    self.hand_to_explicit();
                    self.explicit.step(sys, t, x, t_stop)?;
                }
            },
        }
        Ok(())
    }
}

impl Stepper for Automatic {
    fn reset(&mut self) {
        self.explicit.reset();
        self.implicit.reset();
    }

    fn counts(&self) -> StepCounts {
        let (e, i) = (self.explicit.counts(), self.implicit.counts());
        StepCounts {
            accepted: e.accepted + i.accepted,
            rejected: e.rejected + i.rejected,
            implicit: i.implicit,
        }
    }

    fn step_size(&self) -> f64 {
        match self.method {
            Method::Explicit => self.explicit.step_size(),
            Method::Implicit => self.implicit.step_size(),
        }
    }

    fn set_step_size(&mut self, h: f64) {
        match self.method {
            Method::Explicit => self.explicit.set_step_size(h),
            Method::Implicit => self.implicit.set_step_size(h),
        }
    }

    fn strides_outputs(&self) -> bool {
        self.method == Method::Implicit
    }
}
