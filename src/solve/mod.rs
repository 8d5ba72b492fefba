//! Solvers: time integration ([`integrator`]: the interface and
//! Dormand–Prince; [`rosenbrock`]: linearly implicit ROS34PW2; their shared
//! step-size control, [`controller`]; [`automatic`]: the default, which
//! hands the steps from one to the other as the stiffness asks), static equilibrium ([`statics`]), and
//! the structured Jacobians both use ([`blocks`]).

pub mod automatic;
pub mod blocks;
pub mod controller;
pub mod integrator;
pub mod rosenbrock;
pub mod statics;

pub use automatic::Automatic;
pub use integrator::{DormandPrince, Integrator, IntegratorError, OdeSystem, StepCounts, Stepper};
pub use rosenbrock::RosenbrockW;
pub use statics::{initial_guess, solve_static, StaticError, StaticOptions, StaticSolution};
