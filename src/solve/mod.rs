//! Solvers: time integration ([`integrator`]), static equilibrium
//! ([`statics`]), and the structured Jacobians both use ([`blocks`]).

pub mod blocks;
pub mod integrator;
pub mod statics;

pub use integrator::{DormandPrince, Integrator, IntegratorError, OdeSystem, StepCounts};
pub use statics::{initial_guess, solve_static, StaticError, StaticOptions, StaticSolution};
