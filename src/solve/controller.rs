//! Step-size control, shared by both integrators: from the scaled error
//! norm `err` of a step of size `h` (accepted when `err ≤ 1`), the next step
//! `h · safety · err^(−α) · err_prev^β`, kept within a range (Hairer, Nørsett
//! & Wanner, "Solving ODEs I", §II.4, with the PI term of Gustafsson; β = 0
//! is the elementary controller).

/// One integrator's step-size controller.
#[derive(Clone, Debug)]
pub struct StepController {
    /// Exponents on this step's error and the last accepted step's.
    alpha: f64,
    beta: f64,
    safety: f64,
    /// Least and greatest factor after an accepted step and after a rejected one.
    after_accept: (f64, f64),
    after_reject: (f64, f64),
    /// The last accepted step's error, floored (for the PI term).
    err_prev: f64,
    prev_floor: f64,
}

impl StepController {
    /// Dormand–Prince 5(4): PI control with α = 0.2 − 0.75 β, β = 0.04.
    pub fn dormand_prince() -> Self {
        const BETA: f64 = 0.04;
        StepController {
            alpha: 0.2 - 0.75 * BETA,
            beta: BETA,
            safety: 0.9,
            after_accept: (0.1, 5.0),
            after_reject: (0.2, 0.9),
            err_prev: 1e-4,
            prev_floor: 1e-4,
        }
    }

    /// Rosenbrock–W 3(2): elementary control, α = 1/3.
    pub fn rosenbrock() -> Self {
        StepController {
            alpha: 1.0 / 3.0,
            beta: 0.0,
            safety: 0.9,
            after_accept: (0.2, 4.0),
            after_reject: (0.1, 0.9),
            err_prev: 1.0,
            prev_floor: 1e-10,
        }
    }

    /// The next step after accepting a step `h` of error `err` (an error
    /// of 0 grows it by the most allowed).
    pub fn accepted(&mut self, h: f64, err: f64) -> f64 {
        let (lo, hi) = self.after_accept;
        let memory = self.err_prev.powf(self.beta);
        let next = h * (self.safety * err.powf(-self.alpha) * memory).clamp(lo, hi);
        self.err_prev = err.max(self.prev_floor);
        next
    }

    /// The step to retry after rejecting a step `h` of error `err` (a
    /// non-finite error: a tenth of it).
    pub fn rejected(&self, h: f64, err: f64) -> f64 {
        let (lo, hi) = self.after_reject;
        if err.is_finite() {
            h * (self.safety * err.powf(-self.alpha)).clamp(lo, hi)
        } else {
            h * 0.1
        }
    }
}

#[cfg(test)]
mod tests {
    use super::StepController;

    /// The elementary controller's fixed point: a step whose error is
    /// exactly safety³ is kept the same size; larger errors shrink the next
    /// step, smaller grow it, within the bounds.
    #[test]
    fn steps_follow_the_error_within_their_bounds() {
        let mut c = StepController::rosenbrock();
        let h = 0.1;
        assert!((c.accepted(h, 0.9f64.powi(3)) - h).abs() < 1e-15);
        assert!(c.accepted(h, 0.5) > h && c.accepted(h, 0.5) < 4.0 * h);
        assert_eq!(c.accepted(h, 0.0), 4.0 * h);
        assert_eq!(c.rejected(h, 1e9), 0.1 * h);
        assert!(c.rejected(h, 2.0) < 0.9 * h);
        assert_eq!(c.rejected(h, f64::NAN), 0.1 * h);
        let mut d = StepController::dormand_prince();
        assert_eq!(d.accepted(h, 0.0), 5.0 * h);
        assert_eq!(d.rejected(h, 1e30), 0.2 * h);
    }
}
