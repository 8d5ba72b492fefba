//! Line segments that cross the water surface: every fluid load scales
//! with the segment's wetted fraction, so the forces vary continuously as a
//! lumped mass moves through the surface (MoorDyn's rule), buoyancy stays
//! conservative (the energy balance is in `tests/dynamics.rs`), and a line
//! heaved through the surface hardly rings: the 1–5 Hz content of its top
//! tension, against the same heave deeper down, by a discrete Fourier
//! transform computed here.

use moorlab::physics::{Model, System};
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
    s.buoy.position = Pose {
        x: 20.0,
        z: Some(52.0),
        theta: 0.0,
    };
    let mut sys = System::of(Model::new(&s).still_water());
    let mut x = initial_guess(&sys.model, sys.model.nominal_pose());
    let m = sys.model.dof();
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
    // A node-by-node wet-or-dry rule switches a whole half segment's buoyancy at
    // once: ρ g A0 l / 2, computed here.
    let seg = 60.0 / 21.0;
    let half_buoyancy = 0.5 * 1025.0 * 9.81 * std::f64::consts::PI * 0.01 / 4.0 * seg;
    println!("vertical force on the mass: {first:.2} N at z = {from} m, {last:.2} N at {to} m; largest change per 0.2 mm step {largest_jump:.4} N (a half segment's buoyancy: {half_buoyancy:.1} N)");
    assert!(
        largest_jump < 1e-2 * half_buoyancy,
        "a jump of {largest_jump} N"
    );
    // Rising out of the water it loses buoyancy: its net upward force falls.
    assert!(last < first - 0.05 * half_buoyancy, "{first} → {last}");
}

/// The largest amplitude (N) of the top tension's spectrum between 1 and
/// 5 Hz over 30–150 s, the line's top heaved 5 m at 30 s about `centre`.
fn ringing(centre: f64) -> (f64, f64) {
    let mut s = preset("report-test").unwrap();
    s.current.speed = 0.0;
    let line = &mut s.lines[0];
    line.masses = 20;
    // Fully suspended between an anchor 10 m up and the buoy, never slack,
    // never on the seabed: only the surface can make it ring.
    line.anchor = [0.0, 10.0];
    line.length = 62.0;
    s.buoy.motion.kind = MotionKind::Prescribed;
    s.buoy.motion.amplitude = [0.0, 5.0, 0.0];
    s.buoy.motion.period = 30.0;
    // Starting at rest at the top of the motion: no start transient.
    s.buoy.motion.phase = std::f64::consts::FRAC_PI_2;
    s.buoy.position = Pose {
        x: 40.0,
        z: Some(centre),
        theta: 0.0,
    };
    s.solver.duration = 150.0;
    s.solver.output_interval = 0.01;
    let mut sim = moorlab::Simulation::new(&s).unwrap();
    sim.run().unwrap();
    let r = sim.results();
    let (t, tension) = (&r.time, &r.lines[0].top_tension);
    let samples: Vec<(f64, f64)> = t
        .iter()
        .zip(tension)
        .filter(|(t, _)| **t >= 30.0 && **t < 150.0)
        .map(|(t, v)| (*t, *v))
        .collect();
    let mean = samples.iter().map(|s| s.1).sum::<f64>() / samples.len() as f64;
    let mut largest: f64 = 0.0;
    let mut f = 1.0;
    while f <= 5.0 {
        let w = std::f64::consts::TAU * f;
        let (c, sn) = samples.iter().fold((0.0, 0.0), |(c, sn), (t, v)| {
            (
                c + (v - mean) * (w * t).cos(),
                sn + (v - mean) * (w * t).sin(),
            )
        });
        largest = largest.max(2.0 * c.hypot(sn) / samples.len() as f64);
        f += 1.0 / 120.0;
    }
    (largest, mean)
}

#[test]
fn a_line_heaved_through_the_surface_hardly_rings() {
    let (through, mean) = ringing(50.0);
    let (submerged, _) = ringing(40.0);
    println!("largest 1–5 Hz amplitude of the top tension: {through:.2} N heaved through the surface, {submerged:.2} N heaved 10 m deeper (mean tension {mean:.0} N)");
    // Measured 2.5 N (0.05 N submerged); the node-by-node rule rang at 7.3 N.
    assert!(
        through < 5e-5 * mean,
        "{through} N against a mean of {mean} N"
    );
    assert!(submerged < 5e-6 * mean, "{submerged} N");
}
