//! Line segments that cross the water surface: every fluid load scales
//! with the segment's wetted fraction, so the forces vary continuously as a
//! lumped mass moves through the surface (MoorDyn's rule), and buoyancy stays
//! conservative (the energy balance is in `tests/dynamics.rs`).

use moorlab::physics::System;
use moorlab::scenario::{preset, MotionKind, Pose};
use moorlab::solve::initial_guess;

#[test]
fn line_forces_are_continuous_as_a_mass_moves_through_the_surface() {
    let mut s = preset("report-test").unwrap();
    s.current.speed = 1.0;
    let line = &mut s.lines[0];
    line.masses = 20;
    // Nearly no spring, so what remains of the force on the mass is weight,
    // buoyancy and the current's drag.
    line.modulus = 1e3;
    line.damping.value = 0.0;
    s.buoy.motion.kind = MotionKind::Prescribed;
    s.buoy.motion.amplitude = [0.0; 3];
    s.buoy.position = Pose { x: 20.0, z: Some(52.0), theta: 0.0 };
    let mut sys = System::new(&s).still_water();
    let mut x = initial_guess(&sys, sys.nominal_pose());
    let m = sys.dof();
    let k = 3 + 1; // z of the first mass
    let mut f = vec![0.0; m];
    let (steps, from, to) = (4000, 49.6, 50.4);
    let mut previous: Option<f64> = None;
    let mut largest_jump: f64 = 0.0;
    let (mut first, mut last) = (0.0, 0.0);
    for i in 0..=steps {
        x[k] = from + (to - from) * i as f64 / steps as f64;
        sys.generalized_forces(0.0, &x, &mut f);
        if let Some(p) = previous {
            largest_jump = largest_jump.max((f[k] - p).abs());
        } else {
            first = f[k];
        }
        previous = Some(f[k]);
        last = f[k];
    }
    // The old node-by-node rule switched a whole half segment's buoyancy at
    // once: ρ g A0 l / 2, computed here.
    let seg = 60.0 / 21.0;
    let half_buoyancy = 0.5 * 1025.0 * 9.81 * std::f64::consts::PI * 0.01 / 4.0 * seg;
    println!("vertical force on the mass: {first:.2} N at z = {from} m, {last:.2} N at {to} m; largest change per 0.2 mm step {largest_jump:.4} N (a half segment's buoyancy: {half_buoyancy:.1} N)");
    assert!(largest_jump < 1e-2 * half_buoyancy, "a jump of {largest_jump} N");
    // Rising out of the water it loses buoyancy: its net upward force falls.
    assert!(last < first - 0.05 * half_buoyancy, "{first} → {last}");
}
