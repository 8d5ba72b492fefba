//! A run that leaves physics stops at its last good state with a message
//! naming the likely cause and what to change, and its results hold only
//! finite numbers (docs/model.md is silent here; the brief: "a simulation that
//! diverges stops with a message, never with garbage").

use moorlab::scenario::{preset, MotionKind, Pose, Scenario, StartKind};
use moorlab::{SimError, Simulation, Status};

/// Runs `s` to its end and returns the divergence message, checking that
/// every recorded number is finite and that time stopped before the end.
fn diverges(s: &Scenario) -> String {
    let mut sim = Simulation::new(s).expect("the start is found");
    let err = sim.run().expect_err("the run must stop");
    assert!(
        matches!(sim.status(), Status::Failed(SimError::Diverged { .. })),
        "{:?}",
        sim.status()
    );
    let r = sim.results();
    assert!(r.time.last().copied().unwrap_or(0.0) < s.solver.duration);
    for c in r.columns() {
        assert!(
            c.values.iter().all(|v| v.is_finite()),
            "{} holds a non-finite value",
            c.name
        );
    }
    assert!(
        sim.state().iter().all(|v| v.is_finite()),
        "the last good state is finite"
    );
    err.to_string()
}

#[test]
fn a_buoy_too_heavy_to_float_sinks_to_the_seabed_and_says_so() {
    let mut s = preset("report-test").unwrap();
    // Held at its nominal position for the start, then released: its
    // weight is twice what the whole hull displaces.
    let hull = std::f64::consts::PI / 4.0
        * s.buoy.diameter.powi(2)
        * s.buoy.height
        * s.environment.water_density;
    s.buoy.mass = 2.0 * hull;
    s.buoy.position = Pose {
        x: 30.0,
        z: Some(50.0),
        theta: 0.0,
    };
    s.solver.start = StartKind::Position;
    s.solver.duration = 120.0;
    let message = diverges(&s);
    assert!(
        message.contains("the buoy's hull reached into the seabed")
            && message.contains("lower buoy.mass"),
        "{message}"
    );
}

#[test]
fn a_line_dragged_far_beyond_its_length_stops_with_what_to_change() {
    let mut s = preset("report-test").unwrap();
    s.current.speed = 0.0;
    s.lines[0].modulus = 1e8;
    s.buoy.motion.kind = MotionKind::Prescribed;
    s.buoy.motion.amplitude = [200.0, 0.0, 0.0];
    s.buoy.motion.period = 60.0;
    s.solver.duration = 60.0;
    let message = diverges(&s);
    assert!(
        message.contains("stretched to more than twice its length")
            && message.contains("lengthen it"),
        "{message}"
    );
}

/// A buoy of (almost) no mass in still water stays at rest on its lines:
/// its heave is far faster than any step, and the outputs interpolated
/// inside the Rosenbrock method's long steps must not bring that mode back
/// (they once swung the top tension by ±7.6e7 N about 7.3e4 N).
#[test]
fn a_massless_buoy_stays_at_rest_with_either_integrator_or_stops() {
    for mass in [1e-10, 1e-100] {
        let mut s = Scenario::default();
        s.buoy.mass = mass;
        s.solver.integrator = moorlab::scenario::IntegratorKind::Rosenbrock;
        s.solver.rtol = 1e-4;
        s.solver.atol = 1e-4;
        s.solver.duration = 20.0;
        let mut sim = Simulation::new(&s).expect("the start is found");
        sim.run().expect("the run ends");
        let r = sim.results();
        let top = &r.lines[0].top_tension;
        let at_rest = top[0];
        let worst = top.iter().map(|t| (t - at_rest).abs()).fold(0.0, f64::max);
        assert!(
            worst < 1e-6 * at_rest,
            "mass {mass}: top tension strays {worst} N from {at_rest} N"
        );
        // Dormand–Prince cannot step this stiffly: refused before the run,
        // naming the mass and the integrator that can.
        for explicit in [
            moorlab::scenario::IntegratorKind::Dopri5,
            moorlab::scenario::IntegratorKind::Auto,
        ] {
            s.solver.integrator = explicit;
            let message = Simulation::new(&s).err().expect("refused").to_string();
            assert!(
                message.contains("buoy.mass") && message.contains("\"rosenbrock\""),
                "{message}"
            );
        }
    }
}
