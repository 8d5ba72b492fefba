//! Dynamics against conservation laws and limits: mechanical energy is
//! conserved without dissipation and never rises with structural damping; a
//! run released from an offset settles onto the static equilibrium; the
//! prescribed motions are followed exactly; what the outputs record of the
//! lines is what the whole evaluation gives.

use moorlab::scenario::{preset, DampingKind, MotionKind, Scenario, StartKind};
use moorlab::Simulation;
use nalgebra::Vector2;

/// The report's buoy on its line, with every dissipative and
/// velocity-dependent force removed and the added mass of the line off (its
/// direction-dependent mass matrix is not derived from an energy).
fn conservative() -> Scenario {
    let mut s = preset("report-test").unwrap();
    s.current.speed = 0.0;
    s.buoy.drag_sway = 0.0;
    s.buoy.drag_heave = 0.0;
    for l in &mut s.lines {
        l.cdn = 0.0;
        l.cdt = 0.0;
        l.can = 0.0;
        l.cat = 0.0;
        l.damping.value = 0.0;
        l.masses = 6;
    }
    s.solver.start = StartKind::Offset;
    s.solver.offset = [4.0, 0.6, 0.0];
    s.solver.duration = 20.0;
    s.solver.output_interval = 0.05;
    s.solver.rtol = 1e-11;
    s.solver.atol = 1e-11;
    s
}

/// Kinetic plus potential energy (gravity, buoyancy, seabed, springs),
/// written out from the model's definitions for a line attached at G.
fn energy(s: &Scenario, sim: &Simulation) -> (f64, f64) {
    let x = sim.state();
    let m = sim.model().dof();
    let (g, rho, dw) = (
        s.environment.gravity,
        s.environment.water_density,
        s.environment.depth,
    );
    let b = &s.buoy;
    let area = std::f64::consts::PI * b.diameter * b.diameter / 4.0;
    let hk = b.height / 2.0;
    let inertia = b.mass * (b.diameter * b.diameter / 16.0 + b.height * b.height / 12.0);
    let mut kinetic =
        0.5 * b.mass * (x[m] * x[m] + x[m + 1] * x[m + 1]) + 0.5 * inertia * x[m + 2] * x[m + 2];
    // Buoyancy potential: ρ g A ∫ clamp(dK) d(dK).
    let dk = dw - x[1] + hk;
    let f = if dk < 0.0 {
        0.0
    } else if dk <= b.height {
        dk * dk / 2.0
    } else {
        b.height * b.height / 2.0 + b.height * (dk - b.height)
    };
    let mut potential = b.mass * g * x[1] + rho * g * area * f;
    let layout = sim.model().layout();
    for (i, l) in s.lines.iter().enumerate() {
        let n = l.masses;
        let seg = l.length / (n as f64 + 1.0);
        let a0 = l.area();
        let k = l.axial_stiffness() / seg;
        let node_mass = l.mass_per_length * seg;
        // Buoyancy of a segment from depth da to db below the surface:
        // ρ g A l ∫₀¹ max(depth(s), 0) ds, depth linear along it.
        let wet_integral = |za: f64, zb: f64| {
            let (da, db) = (dw - za, dw - zb);
            match (da >= 0.0, db >= 0.0) {
                (true, true) => 0.5 * (da + db),
                (false, false) => 0.0,
                (true, false) => da * da / (2.0 * (da - db)),
                (false, true) => db * db / (2.0 * (db - da)),
            }
        };
        let buoyancy = rho * g * a0 * seg;
        // The half segment at P0 = G rides with the body.
        potential += 0.5 * node_mass * g * x[1];
        let mut prev = (x[0], x[1]);
        for j in 0..n {
            let (p, v) = (layout.node(x, i, j), layout.node(&x[m..], i, j));
            let (px, pz, vx, vz) = (p.x, p.y, v.x, v.y);
            kinetic += 0.5 * node_mass * (vx * vx + vz * vz);
            potential += node_mass * g * pz + buoyancy * wet_integral(prev.1, pz);
            if pz < 0.0 {
                potential += 0.5 * s.environment.seabed.stiffness * pz * pz;
            }
            let len = ((px - prev.0).powi(2) + (pz - prev.1).powi(2)).sqrt();
            potential += 0.5 * k * (len - seg).max(0.0).powi(2);
            prev = (px, pz);
        }
        let len = ((l.anchor[0] - prev.0).powi(2) + (l.anchor[1] - prev.1).powi(2)).sqrt();
        potential +=
            0.5 * k * (len - seg).max(0.0).powi(2) + buoyancy * wet_integral(prev.1, l.anchor[1]);
    }
    (kinetic, kinetic + potential)
}

#[test]
fn energy_is_conserved_without_dissipation() {
    let s = conservative();
    let mut sim = Simulation::new(&s).unwrap();
    let (_, e0) = energy(&s, &sim);
    let mut max_kinetic: f64 = 0.0;
    let mut max_drift: f64 = 0.0;
    let mut t = 0.0;
    while t < s.solver.duration {
        t += 0.5;
        sim.advance(t);
        let (k, e) = energy(&s, &sim);
        max_kinetic = max_kinetic.max(k);
        max_drift = max_drift.max((e - e0).abs());
    }
    println!("max kinetic energy {max_kinetic:.1} J, largest energy drift {max_drift:.3e} J");
    assert!(max_kinetic > 1e4, "the buoy really moves");
    assert!(
        max_drift < 1e-6 * max_kinetic,
        "drift {max_drift} J against {max_kinetic} J"
    );
}

#[test]
fn structural_damping_never_adds_energy() {
    let mut s = conservative();
    for l in &mut s.lines {
        l.damping.kind = DampingKind::Ratio;
        l.damping.value = 0.5;
    }
    s.solver.rtol = 1e-9;
    s.solver.atol = 1e-9;
    let mut sim = Simulation::new(&s).unwrap();
    let (_, mut last) = energy(&s, &sim);
    let first = last;
    let mut t = 0.0;
    while t < s.solver.duration {
        t += 0.25;
        sim.advance(t);
        let (_, e) = energy(&s, &sim);
        assert!(
            e <= last + 1e-3,
            "energy rose from {last} to {e} J at t = {t}"
        );
        last = e;
    }
    assert!(
        last < first - 1.0,
        "and it does dissipate: {first} → {last} J"
    );
}

#[test]
fn a_run_released_from_an_offset_settles_onto_the_static_equilibrium() {
    let mut s = preset("report-test").unwrap();
    s.solver.start = StartKind::Offset;
    s.solver.offset = [5.0, 0.0, 0.0];
    s.solver.duration = 300.0;
    s.solver.output_interval = 1.0;
    let mut sim = Simulation::new(&s).unwrap();
    let eq = sim.equilibrium().to_vec();
    assert!(
        (sim.state()[0] - eq[0] - 5.0).abs() < 1e-9,
        "starts 5 m downstream"
    );
    sim.run().unwrap();
    let x = sim.state();
    let m = sim.model().dof();
    println!(
        "after 300 s: G = ({:.4}, {:.4}); static ({:.4}, {:.4})",
        x[0], x[1], eq[0], eq[1]
    );
    assert!(
        (x[0] - eq[0]).abs() < 0.01 && (x[1] - eq[1]).abs() < 0.01,
        "settled onto the equilibrium"
    );
    assert!(x[m].abs() < 1e-3 && x[m + 1].abs() < 1e-3, "at rest");
}

#[test]
fn a_prescribed_buoy_follows_its_motion_exactly() {
    let mut s = preset("report-test").unwrap();
    s.buoy.motion.kind = MotionKind::Prescribed;
    s.buoy.motion.amplitude = [0.0, 1.5, 0.0];
    s.buoy.motion.period = 7.0;
    s.buoy.position.x = 28.8873;
    s.buoy.position.z = Some(50.3312);
    s.solver.duration = 14.0;
    let mut sim = Simulation::new(&s).unwrap();
    sim.run().unwrap();
    let r = sim.results();
    for (i, &t) in r.time.iter().enumerate() {
        let z = 50.3312 + 1.5 * (std::f64::consts::TAU * t / 7.0).sin();
        assert!((r.body[1][i] - z).abs() < 1e-9 && (r.body[0][i] - 28.8873).abs() < 1e-12);
    }
    let top = &r.lines[0].top_tension;
    let (lo, hi) = top
        .iter()
        .fold((f64::INFINITY, 0.0f64), |(a, b), &v| (a.min(v), b.max(v)));
    assert!(
        hi > 1.2 * lo,
        "heaving the fairlead varies the tension: {lo} .. {hi} N"
    );
}

/// The outputs' own evaluation of the lines (`Model::line_outputs`, which
/// skips the forces on the masses) gives exactly what the whole evaluation
/// gives for what is recorded: every segment's axial force, the slack
/// segments, the masses on the seabed and the forces on both ends. On
/// Appendix B's mooring in its wave, one line crossing the surface, with
/// slack segments and masses in the seabed, the other straight and taut;
/// then with the first line's top segment and the second's bottom one
/// broken.
#[test]
fn the_outputs_evaluation_of_the_lines_is_the_whole_ones() {
    use moorlab::physics::System;
    let s = preset("report-appendix-b").unwrap();
    let mut sys = System::new(&s);
    let m = sys.model.dof();
    let mut x = vec![0.0; 2 * m];
    (x[0], x[1], x[2]) = (28.0, 49.5, 0.1);
    (x[m], x[m + 1], x[m + 2]) = (0.4, -0.3, 0.05);
    let crossing = [
        (26.0, 51.5),
        (23.0, 46.0),
        (20.0, 40.0),
        (19.5, 39.8),
        (15.0, 30.0),
        (11.0, 21.0),
        (7.0, 12.0),
        (4.0, 5.0),
        (2.0, -0.05),
        (1.0, -0.02),
    ];
    let taut = (1..=10).map(|k| {
        let f = k as f64 / 11.0;
        (28.0 + (20.0 - 28.0) * f, 49.5 * (1.0 - f))
    });
    for (k, (px, pz)) in crossing.into_iter().chain(taut).enumerate() {
        let layout = sys.model.layout();
        layout.set_node(&mut x, 0, k, Vector2::new(px, pz));
        let v = Vector2::new(0.3 * (k as f64).sin(), -0.2 * (k as f64).cos());
        layout.set_node(&mut x[m..], 0, k, v);
    }
    let t = 7.3;
    let recorded = |sys: &System| {
        (0..2)
            .map(|i| {
                let l = sys.ws.line_loads(i);
                let n = l.tension.len() - 1;
                (
                    l.tension.clone(),
                    l.top_tension,
                    l.slack_segments,
                    l.seabed_nodes,
                    l.force[0],
                    l.force[n + 1],
                )
            })
            .collect::<Vec<_>>()
    };
    for broken in [false, true] {
        if broken {
            sys.model.break_line(0, 1);
            sys.model.break_line(1, 11);
        }
        sys.generalized_forces(t, &x, &mut vec![0.0; m]);
        let whole = recorded(&sys);
        sys.model.line_outputs(t, &x, &mut sys.ws);
        let outputs = recorded(&sys);
        assert_eq!(outputs, whole, "broken: {broken}");
        let (slack, seabed) = (whole[0].2 + whole[1].2, whole[0].3 + whole[1].3);
        assert!(slack > 0 && seabed > 0, "slack {slack}, seabed {seabed}");
    }
}
