//! Damped Newton's method, the one driver of both of the statics' searches:
//! the whole lumped system ([`super::lumped`]) and the buoy's pose alone
//! ([`super::settle`]). Each step solves the linearised balance with
//! Levenberg–Marquardt damping μ, is cut to a trust region (no coordinate
//! moves more than its limit), and is backtracked until its merit falls
//! below the worst of the last few (a non-monotone line search, Grippo et
//! al., so that a kink crossed on the way does not stall the search). μ
//! falls tenfold after a full step and rises tenfold when no step helps.

use std::collections::VecDeque;

/// A problem damped Newton can solve: what its residual, merit, step and
/// stopping rule are. `Vector` is a point, a residual and a step alike.
pub(super) trait Damped {
    type Vector;

    /// The residual at `q`, or `None` where it does not exist (that trial
    /// is refused).
    fn residual(&mut self, q: &Self::Vector) -> Option<Self::Vector>;

    /// The scaled size of a residual, that the search lowers.
    fn merit(&self, r: &Self::Vector) -> f64;

    /// Whether `q`, where the residual is `r` of merit `merit`, is the
    /// answer; asked once at the start of every iteration.
    fn converged(
        &mut self,
        q: &Self::Vector,
        r: &Self::Vector,
        merit: f64,
        iteration: usize,
    ) -> bool;

    /// Linearises the residual at `q` (where it is `r`) for the steps that
    /// follow; `refused` says the last iteration had to raise the damping.
    /// `false` when it cannot be linearised there (the search stops).
    fn linearise(&mut self, q: &Self::Vector, r: &Self::Vector, refused: bool) -> bool;

    /// The step δ of the damped linear system (−J + μ D) δ = r, or `None`
    /// when it is singular or refused at this damping.
    fn step(&self, r: &Self::Vector, mu: f64) -> Option<Self::Vector>;

    /// The largest of the step's moves, each over its coordinate's limit.
    fn reach(&self, delta: &Self::Vector) -> f64;

    /// The point `alpha` of the way along `delta` from `q`.
    fn trial(&self, q: &Self::Vector, delta: &Self::Vector, alpha: f64) -> Self::Vector;
}

/// How a search damps and backtracks.
#[derive(Clone, Copy, Debug)]
pub(super) struct Damping {
    /// The least damping, and the first.
    pub floor: f64,
    /// A damping below this is none at all.
    pub cutoff: f64,
    /// Halvings of a step tried before the damping is raised.
    pub halvings: usize,
    /// How many past merits a step is measured against (1: it must lower
    /// the last).
    pub memory: usize,
}

/// The largest damping tried before a search gives up.
const MAX_DAMPING: f64 = 1e12;

/// How a search ended, with the iterations it took.
#[derive(Clone, Copy, Debug, PartialEq)]
pub(super) enum Outcome {
    Converged(usize),
    /// Out of iterations, or no step lowered the merit.
    Stopped(usize),
}

/// Where a search stands: the point, its residual and merit, and the
/// merits the line search measures against.
struct Iterate<V> {
    q: V,
    r: V,
    merit: f64,
    recent: VecDeque<f64>,
}

/// Damped Newton from `start`, at most `max_iterations` iterations: the
/// last point, its residual and how it ended; `None` when the residual does
/// not exist at `start`.
pub(super) fn damped_newton<P: Damped>(
    problem: &mut P,
    start: P::Vector,
    damping: Damping,
    max_iterations: usize,
) -> Option<(P::Vector, P::Vector, Outcome)> {
    let r = problem.residual(&start)?;
    let merit = problem.merit(&r);
    let mut at = Iterate {
        q: start,
        r,
        merit,
        recent: VecDeque::from([merit]),
    };
    let mut mu = damping.floor;
    let mut refused = false;
    for iteration in 0..max_iterations {
        if problem.converged(&at.q, &at.r, at.merit, iteration) {
            return Some((at.q, at.r, Outcome::Converged(iteration)));
        }
        if !problem.linearise(&at.q, &at.r, refused) {
            return Some((at.q, at.r, Outcome::Stopped(iteration + 1)));
        }
        let before = mu;
        let accepted = advance(problem, &mut at, &mut mu, damping);
        refused = mu > before;
        if !accepted {
            return Some((at.q, at.r, Outcome::Stopped(iteration + 1)));
        }
    }
    Some((at.q, at.r, Outcome::Stopped(max_iterations)))
}

/// One iteration's step: damped, cut to the trust region, backtracked;
/// the damping raised until a step is accepted. Whether one was.
fn advance<P: Damped>(
    problem: &mut P,
    at: &mut Iterate<P::Vector>,
    mu: &mut f64,
    damping: Damping,
) -> bool {
    while *mu <= MAX_DAMPING {
        let Some(delta) = problem.step(&at.r, *mu) else {
            *mu = (*mu * 10.0).max(1e-6);
            continue;
        };
        let reach = problem.reach(&delta);
        let full = if reach > 1.0 { 1.0 / reach } else { 1.0 };
        let mut alpha = full;
        let mut accepted = false;
        for _ in 0..damping.halvings {
            let trial = problem.trial(&at.q, &delta, alpha);
            if let Some(r) = problem.residual(&trial) {
                let merit = problem.merit(&r);
                let reference = at.recent.iter().copied().fold(0.0, f64::max);
                if merit.is_finite() && merit < reference * (1.0 - 1e-4 * alpha) {
                    (at.q, at.r, at.merit) = (trial, r, merit);
                    at.recent.push_back(merit);
                    if at.recent.len() > damping.memory {
                        at.recent.pop_front();
                    }
                    accepted = true;
                    break;
                }
            }
            alpha *= 0.5;
        }
        *mu = match (accepted, alpha == full) {
            (true, true) => *mu * 0.1,
            (true, false) => *mu,
            (false, _) => (*mu * 10.0).max(1e-6),
        };
        *mu = if *mu < damping.cutoff { 0.0 } else { *mu }.max(damping.floor);
        if accepted {
            return true;
        }
    }
    false
}
