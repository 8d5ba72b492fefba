//! Solvers: time integration ([`integrator`]) and static equilibrium ([`statics`]).

pub mod integrator;
pub mod statics;

pub use integrator::{DormandPrince, Integrator, IntegratorError, OdeSystem, StepCounts};
pub use statics::{initial_guess, solve_static, StaticError, StaticOptions, StaticSolution};
