//! Static equilibrium against closed forms: a line between fixed ends
//! against Irvine's elastic catenary; the report's test problem (§5) against
//! its printed position and the exact continuous solution; Appendix A's
//! load–excursion curve for a stiff line with touchdown.

mod common;

use moorlab::report::static_report;
use moorlab::scenario::{preset, Line, MotionKind, Pose, Scenario};

/// A scenario whose buoy is held at `(x, z)` so that its lines hang between fixed ends.
fn held_at(mut s: Scenario, x: f64, z: f64) -> Scenario {
    s.buoy.motion.kind = MotionKind::Prescribed;
    s.buoy.motion.amplitude = [0.0; 3];
    s.buoy.position = Pose {
        x,
        z: Some(z),
        theta: 0.0,
    };
    s
}

#[test]
fn lumped_line_between_fixed_ends_converges_to_the_irvine_catenary() {
    let (top_x, top_z, anchor_z) = (35.0, 45.0, 5.0);
    let mut s = preset("report-test").unwrap();
    s.current.speed = 0.0;
    s.lines[0].anchor = [0.0, anchor_z];
    let line = s.lines[0].clone();
    let w = common::submerged_weight(line.mass_per_length, line.diameter, 1025.0, 9.81);
    let ea = line.axial_stiffness();
    let (h, v) = common::irvine_forces(top_x, top_z - anchor_z, line.length, w, ea, (2.0e4, 6.0e4));
    let mut last_error = f64::INFINITY;
    println!("masses  H (N)       V (N)       H error   V error");
    for &n in &[3usize, 5, 10, 20, 40, 80] {
        let mut sn = held_at(s.clone(), top_x, top_z);
        sn.lines[0].masses = n;
        let r = static_report(&sn).unwrap();
        let f = r.lines[0].fairlead_force;
        let (eh, ev) = ((-f[0] - h).abs() / h, (-f[1] - v).abs() / v);
        println!("{n:6}  {:10.1}  {:10.1}  {eh:8.5}  {ev:8.5}", -f[0], -f[1]);
        let error = eh.max(ev);
        assert!(
            error < last_error,
            "the error falls as masses are added: {n} masses, {error} after {last_error}"
        );
        if n == 10 {
            assert!(
                eh < 0.015 && ev < 0.015,
                "at 10 masses H and V within 1.5%: {eh}, {ev}"
            );
        }
        last_error = error;
    }
    assert!(last_error < 1e-3, "80 masses: {last_error}");
}

/// The exact continuous solution of §5 with the current on the buoy alone:
/// buoy drag = H, net buoyancy = V at draft dK, and G on the Irvine catenary.
fn report_exact() -> (f64, f64) {
    let (rho, g, d, h_buoy, m0, cd, u) = (1025.0, 9.81, 12.0, 6.0, 3.0e5, 1.5, 1.0);
    let area = std::f64::consts::PI * d * d / 4.0;
    let w = common::submerged_weight(150.0, 0.1, rho, g);
    let ea = std::f64::consts::PI * 0.01 / 4.0 * 1.0e10;
    let forces = |dk: f64| (0.5 * rho * dk * d * cd * u * u, (rho * area * dk - m0) * g);
    // G's height is 50 + h/2 − dK; find dK where the catenary's top is there.
    let mismatch = |dk: f64| {
        let (h, v) = forces(dk);
        let (_, b) = common::irvine_end(h, v, 60.0, w, ea);
        b - (50.0 + h_buoy / 2.0 - dk)
    };
    let (mut lo, mut hi) = (2.6, 2.8);
    assert!(mismatch(lo) * mismatch(hi) < 0.0);
    for _ in 0..100 {
        let mid = 0.5 * (lo + hi);
        if mismatch(lo) * mismatch(mid) <= 0.0 {
            hi = mid;
        } else {
            lo = mid;
        }
    }
    let dk = 0.5 * (lo + hi);
    let (h, v) = forces(dk);
    (
        common::irvine_end(h, v, 60.0, w, ea).0,
        50.0 + h_buoy / 2.0 - dk,
    )
}

#[test]
fn report_test_problem_matches_the_report_at_ten_masses() {
    let r = static_report(&preset("report-test").unwrap()).unwrap();
    let (dx, dz) = (r.body.x - 28.8873, r.body.z - 50.3312);
    println!(
        "10 masses: G = ({:.4}, {:.4}); report (28.8873, 50.3312); off by ({dx:+.4}, {dz:+.4}) m",
        r.body.x, r.body.z
    );
    assert!(dx.abs() < 0.6, "horizontal {dx} m");
    assert!(dz.abs() < 0.01, "vertical {dz} m");
    assert!(r.body.theta.abs() < 1e-9, "attached at G: no roll");
    // Balance of the buoy: its drag and net buoyancy carry the line's pull.
    let f = r.lines[0].fairlead_force;
    let dk = 53.0 - r.body.z;
    let drag = 0.5 * 1025.0 * dk * 12.0 * 1.5;
    let buoyancy = (1025.0 * std::f64::consts::PI * 36.0 * dk - 3.0e5) * 9.81;
    assert!((drag + f[0]).abs() < 1e-5 * drag && (buoyancy + f[1]).abs() < 1e-5 * buoyancy);
}

#[test]
fn report_test_problem_converges_to_the_exact_continuous_solution() {
    let (x_exact, z_exact) = report_exact();
    println!("exact continuous solution: G = ({x_exact:.4}, {z_exact:.4})");
    println!("masses  x (m)      z (m)      |Δx| (m)  |Δz| (m)   H (N)     V (N)");
    let mut s = preset("report-test").unwrap();
    // The exact solution puts the current on the buoy alone.
    s.lines[0].cdn = 0.0;
    s.lines[0].cdt = 0.0;
    let mut last = f64::INFINITY;
    for &n in &[5usize, 10, 20, 40, 80, 160] {
        s.lines[0].masses = n;
        let r = static_report(&s).unwrap();
        let f = r.lines[0].fairlead_force;
        let (ex, ez) = ((r.body.x - x_exact).abs(), (r.body.z - z_exact).abs());
        println!(
            "{n:6}  {:9.4}  {:9.4}  {ex:8.4}  {ez:8.5}  {:8.1}  {:8.1}",
            r.body.x, r.body.z, -f[0], -f[1]
        );
        assert!(ex < last, "the error falls with n");
        last = ex;
    }
    assert!(
        last < 0.01,
        "160 masses within 1 cm of the exact solution: {last}"
    );
}

#[test]
fn stiff_line_with_touchdown_follows_the_appendix_a_load_excursion_curve() {
    // Figure 6: depth 50 m, length 150 m, submerged weight 918.75 N/m; a
    // very stiff line (E = 1e12 Pa, EA = 7.9e9 N) on a stiff seabed approximates the
    // inextensible one.
    let (w, length, z0) = (918.75, 150.0, 50.0);
    let diameter: f64 = 0.1;
    let area = std::f64::consts::PI * diameter * diameter / 4.0;
    let line = Line {
        length,
        diameter,
        mass_per_length: w / 9.81 + 1025.0 * area,
        modulus: 1.0e12,
        masses: 100,
        cdn: 0.0,
        cdt: 0.0,
        anchor: [0.0, 0.0],
        ..Line::default()
    };
    let mut s = preset("report-test").unwrap();
    s.current.speed = 0.0;
    s.environment.depth = 60.0;
    s.environment.seabed.stiffness = 1.0e7;
    s.lines = vec![line];
    println!("scope (m)  H closed form (N)  H lumped (N)  error");
    for &d in &[105.0, 110.0, 115.0, 120.0, 125.0, 130.0, 135.0] {
        let h_ref = appendix_a_h(w, length, z0, d);
        let r = static_report(&held_at(s.clone(), d, z0)).unwrap();
        let h = -r.lines[0].fairlead_force[0];
        let err = (h - h_ref).abs() / h_ref;
        println!("{d:9.1}  {h_ref:17.1}  {h:12.1}  {err:.5}");
        assert!(err < 0.01, "scope {d} m: {h} N vs {h_ref} N");
        assert!(
            (r.lines[0].anchor_force[0] - h).abs() < 1e-6 * h + 1e-3,
            "no friction: the anchor feels H"
        );
    }
}

/// H at scope d from eq. 92, λ = c asinh(√(1+2c)/c) − √(1+2c) + γ, by bisection.
fn appendix_a_h(w: f64, length: f64, z0: f64, d: f64) -> f64 {
    let lambda =
        |c: f64| c * ((1.0 + 2.0 * c).sqrt() / c).asinh() - (1.0 + 2.0 * c).sqrt() + length / z0;
    let (mut lo, mut hi) = (1e-9, 100.0);
    for _ in 0..200 {
        let mid = 0.5 * (lo + hi);
        if lambda(mid) * z0 < d {
            lo = mid;
        } else {
            hi = mid;
        }
    }
    0.5 * (lo + hi) * w * z0
}

/// A fairlead at the deck's edge, the buoy started 4 m beyond where the
/// line reaches: the nearest stable equilibrium is upright, not the
/// capsized one a Newton step can climb to (a cylinder balances upside down
/// too). Released there, the buoy stays: the run's motion over 20 s is
/// the check, independent of the static solver.
#[test]
fn statics_find_the_upright_equilibrium_nearest_the_start() {
    let s = moorlab::check::from_json(
        r#"{"buoy":{"hydrodynamics":"hull","position":{"x":28}},"lines":[{"attachment":[6,3]}],"solver":{"duration":20}}"#,
    )
    .unwrap();
    let r = static_report(&s).unwrap();
    assert!(r.body.theta.abs() < 0.5, "upright: θ = {}", r.body.theta);
    let mut sim = moorlab::Simulation::new(&s).unwrap();
    sim.run().unwrap();
    let end = sim.results();
    let last = |name: &str| {
        let c = end.columns();
        *c.iter()
            .find(|c| c.header() == name)
            .unwrap()
            .values
            .last()
            .unwrap()
    };
    assert!(
        (last("x [m]") - r.body.x).abs() < 0.01,
        "x {} vs {}",
        last("x [m]"),
        r.body.x
    );
    assert!((last("theta [rad]") - r.body.theta).abs() < 1e-3);
    // G raised to 0.5 m below the deck: with the line at the deck's edge
    // the only balance is rolled over; with it at the keel the upright
    // balance is unstable (released 0.05 rad off it, the buoy rolls past
    // 4 rad within 60 s). Each is said, never returned.
    let top_heavy = |attachment: &str| {
        let s = moorlab::check::from_json(&format!(
            r#"{{"buoy":{{"hydrodynamics":"hull","gk":5.5,"position":{{"x":28}}}},"lines":[{{"attachment":{attachment}}}]}}"#
        ))
        .unwrap();
        static_report(&s).unwrap_err().to_string()
    };
    let e = top_heavy("[6,3]");
    assert!(e.contains("the buoy capsizes"), "{e}");
    let e = top_heavy("[0,-5.5]");
    assert!(e.contains("the buoy is unstable"), "{e}");
}

/// A seabed too soft to hold the line: statics refuse the equilibrium by
/// the same rule as the run (a mass deeper than 10% of the water depth),
/// naming the field to change.
#[test]
fn a_seabed_too_soft_for_the_line_is_refused_by_statics_and_run_alike() {
    let s = moorlab::check::from_json(
        r#"{"environment":{"seabed":{"stiffness":1}},"lines":[{"length":150,"masses":1000}],"solver":{"duration":1}}"#,
    )
    .unwrap();
    let e = static_report(&s).unwrap_err().to_string();
    assert!(e.contains("too soft for the line"), "{e}");
    assert!(e.contains("environment.seabed.stiffness"), "{e}");
    let mut held = s.clone();
    held.solver.start = moorlab::scenario::StartKind::Position;
    held.buoy.position.z = Some(50.0);
    let said = match moorlab::Simulation::new(&held).map(|mut sim| sim.run()) {
        Err(e) | Ok(Err(e)) => e.to_string(),
        Ok(Ok(())) => panic!("the run went on"),
    };
    assert!(said.contains("too soft for the line"), "{said}");
}
