//! The linearly implicit Rosenbrock–W integrator, and the automatic default
//! that hands steps to it, against tight-tolerance Dormand–Prince on the
//! same problems: the forced-heave line of the MoorDyn comparison and the
//! report's buoy released from an offset.

use moorlab::scenario::{preset, IntegratorKind, MotionKind, Pose, Scenario, StartKind};
use moorlab::Simulation;
use nalgebra::Vector2;

fn heave_line() -> Scenario {
    let mut s = preset("report-test").unwrap();
    s.current.speed = 0.0;
    s.buoy.motion.kind = MotionKind::Prescribed;
    s.buoy.motion.amplitude = [0.0, 1.5, 0.0];
    s.buoy.motion.period = 7.0;
    s.buoy.position = Pose {
        x: 28.8873,
        z: Some(50.3312),
        theta: 0.0,
    };
    s.solver.duration = 120.0;
    s.solver.output_interval = 0.02;
    s
}

/// Max and min top tension after t = 60 s, and the accepted steps.
fn steady_tension(s: Scenario, kind: IntegratorKind, tol: f64) -> (f64, f64, u64) {
    let sim = run_with(&s, kind, tol);
    let (max, min) = extremes_after(&sim, 60.0);
    (max, min, sim.work().0)
}

/// Max and min top tension of a run after `t0`.
fn extremes_after(sim: &Simulation, t0: f64) -> (f64, f64) {
    let r = sim.results();
    let t: Vec<f64> = r
        .time
        .iter()
        .zip(&r.lines[0].top_tension)
        .filter(|(t, _)| **t > t0)
        .map(|(_, v)| *v)
        .collect();
    (
        t.iter().copied().fold(f64::NEG_INFINITY, f64::max),
        t.iter().copied().fold(f64::INFINITY, f64::min),
    )
}

#[test]
fn rosenbrock_tensions_match_tight_dormand_prince_under_forced_heave() {
    let (ref_max, ref_min, ref_steps) = steady_tension(heave_line(), IntegratorKind::Dopri5, 1e-9);
    for tol in [1e-3, 1e-4] {
        let (max, min, steps) = steady_tension(heave_line(), IntegratorKind::Rosenbrock, tol);
        let (em, en) = (
            (max - ref_max).abs() / ref_max,
            (min - ref_min).abs() / ref_min,
        );
        println!("rtol {tol:e}: max {max:.0} N ({:+.3}%), min {min:.0} N ({:+.3}%), {steps} steps (reference {ref_steps})", 100.0 * em, 100.0 * en);
        assert!(em < 0.01 && en < 0.01, "within 1% of the reference");
    }
}

/// Runs `s` to its end with the given integrator and tolerance.
fn run_with(s: &Scenario, kind: IntegratorKind, tol: f64) -> Simulation {
    let mut s = s.clone();
    s.solver.integrator = kind;
    s.solver.rtol = tol;
    s.solver.atol = tol;
    let mut sim = Simulation::new(&s).unwrap();
    sim.run().unwrap();
    sim
}

#[test]
fn rosenbrock_release_from_an_offset_follows_dormand_prince() {
    let mut s = preset("report-test").unwrap();
    s.solver.start = StartKind::Offset;
    s.solver.offset = [5.0, 0.0, 0.0];
    s.solver.duration = 60.0;
    let run = |kind, tol| run_with(&s, kind, tol).results().clone();
    let reference = run(IntegratorKind::Dopri5, 1e-9);
    let ros = run(IntegratorKind::Rosenbrock, 1e-4);
    assert_eq!(reference.len(), ros.len());
    let worst = reference.body[0]
        .iter()
        .zip(&ros.body[0])
        .map(|(a, b)| (a - b).abs())
        .fold(0.0, f64::max);
    let tmax = reference.lines[0]
        .top_tension
        .iter()
        .copied()
        .fold(0.0, f64::max);
    let worst_t = reference.lines[0]
        .top_tension
        .iter()
        .zip(&ros.lines[0].top_tension)
        .map(|(a, b)| (a - b).abs())
        .fold(0.0, f64::max);
    println!("largest difference: x {worst:.4} m, top tension {worst_t:.0} N of {tmax:.0} N");
    assert!(worst < 0.01, "buoy path within 1 cm: {worst} m");
    assert!(
        worst_t < 0.01 * tmax,
        "tension within 1% of its peak: {worst_t} N"
    );
}

/// The report's presets, as shipped: the steady (second half) max and min
/// tension of every line under Rosenbrock–W at rtol 1e-4 within 1 % (of the
/// max) of Dormand–Prince at 1e-8, and the steps each took. Not
/// `slack-chain`: there snap loads as segments go slack and taut again are
/// 8.6 % low under Rosenbrock–W at 1e-4 (measured), which is why the
/// automatic default hands back to Dormand–Prince wherever a segment is
/// slack or a mass is on the seabed.
#[test]
fn rosenbrock_matches_tight_dormand_prince_on_the_report_presets() {
    for name in ["report-test", "report-appendix-b"] {
        let mut s = preset(name).unwrap();
        s.solver.duration = s.solver.duration.min(120.0);
        let half = s.solver.duration / 2.0;
        let run = |kind, tol| {
            let sim = run_with(&s, kind, tol);
            let r = sim.results();
            let extremes: Vec<(f64, f64)> = r
                .lines
                .iter()
                .map(|l| {
                    let steady = r
                        .time
                        .iter()
                        .zip(&l.top_tension)
                        .filter(|(t, _)| **t > half)
                        .map(|(_, v)| *v);
                    steady.fold((f64::NEG_INFINITY, f64::INFINITY), |(hi, lo), v| {
                        (hi.max(v), lo.min(v))
                    })
                })
                .collect();
            (extremes, sim.work().0)
        };
        let (reference, ref_steps) = run(IntegratorKind::Dopri5, 1e-8);
        let (ros, steps) = run(IntegratorKind::Rosenbrock, 1e-4);
        for (i, ((rmax, rmin), (max, min))) in reference.iter().zip(&ros).enumerate() {
            let (emax, emin) = ((max - rmax) / rmax, (min - rmin) / rmax);
            println!("{name} line {i}: max {max:.0} N ({:+.3}%), min {min:.0} N ({:+.3}% of max); {steps} steps against {ref_steps}", 100.0 * emax, 100.0 * emin);
            assert!(
                emax.abs() < 0.01 && emin.abs() < 0.01,
                "{name} line {i}: max {max} vs {rmax}, min {min} vs {rmin}"
            );
        }
    }
}

/// Rosenbrock–W's error on a fine line is its worst segment's, not a mean
/// that a local error hides in: at the default's implicit tolerance (1e-3),
/// the heave line refined to 400 masses through the first 5 s from its
/// static start, whose first half second carries slack waves, keeps its
/// peak and trough top tensions after 2.5 s within 1% of Dormand–Prince at
/// 1e-7. (Measured with the root mean square over the segments instead:
/// 5.7% high and 4.0% low.)
#[test]
fn rosenbrock_on_a_fine_line_follows_dormand_prince_through_slack_waves() {
    let mut s = heave_line();
    s.lines[0].masses = 400;
    s.solver.duration = 5.0;
    s.solver.output_interval = 0.05;
    let reference = run_with(&s, IntegratorKind::Dopri5, 1e-7);
    let implicit = run_with(&s, IntegratorKind::Rosenbrock, 1e-3);
    let ((ref_max, ref_min), (max, min)) = (
        extremes_after(&reference, 2.5),
        extremes_after(&implicit, 2.5),
    );
    println!(
        "400 masses: Rosenbrock–W 1e-3 {} steps, max {max:.0} N, min {min:.0} N; Dormand–Prince 1e-7 {} steps, max {ref_max:.0} N, min {ref_min:.0} N",
        implicit.work().0,
        reference.work().0
    );
    assert!((max - ref_max).abs() < 0.01 * ref_max, "peak");
    assert!((min - ref_min).abs() < 0.01 * ref_min, "trough");
}

/// The default on the forced-heave line, taut and clear of the seabed, with
/// the preset's 10 masses and with 50: Rosenbrock–W takes over, in under a
/// third of Dormand–Prince's steps at the same tolerance, and the steady
/// tensions stay within 0.5% of Dormand–Prince at 1e-9.
#[test]
fn the_automatic_default_hands_a_taut_stiff_line_to_rosenbrock() {
    for masses in [10, 50] {
        let mut s = heave_line();
        s.lines[0].masses = masses;
        let (ref_max, ref_min, _) = steady_tension(s.clone(), IntegratorKind::Dopri5, 1e-9);
        let (_, _, explicit_steps) = steady_tension(s.clone(), IntegratorKind::Dopri5, 1e-6);
        let (max, min, steps) = steady_tension(s, IntegratorKind::Auto, 1e-6);
        let (em, en) = (
            (max - ref_max).abs() / ref_max,
            (min - ref_min).abs() / ref_min,
        );
        println!("{masses} masses: auto {steps} steps, max {:+.3}%, min {:+.3}%; Dormand–Prince 1e-6 {explicit_steps} steps", 100.0 * em, 100.0 * en);
        assert!(
            3 * steps < explicit_steps,
            "{steps} against {explicit_steps} steps"
        );
        assert!(em < 0.005 && en < 0.005, "within 0.5% of the reference");
    }
}

/// Where the implicit method barely pays, the default costs no more than
/// Dormand–Prince: the heave line with 3 masses driven at 1 s, 5 cm, whose
/// step is set by the forcing. Its trials are mostly given back, and the
/// implicit steps it keeps replace a little more than their own cost in
/// explicit ones, so it takes no more steps and no more right-hand sides
/// than Dormand–Prince (within 5%) and agrees with it. (Measured with
/// callgrind on `moorlab run` of this case: 624.2 million instructions for
/// the default, 14 383 steps of which 2 680 implicit, against 623.8
/// million for Dormand–Prince's 18 083 steps.)
#[test]
fn where_the_implicit_method_barely_pays_the_default_costs_what_dormand_prince_does() {
    let mut s = heave_line();
    s.lines[0].masses = 3;
    s.buoy.motion.period = 1.0;
    s.buoy.motion.amplitude = [0.0, 0.05, 0.0];
    let (dp, auto) = (
        run_with(&s, IntegratorKind::Dopri5, 1e-6),
        run_with(&s, IntegratorKind::Auto, 1e-6),
    );
    let ((dp_steps, dp_rhs), (steps, rhs)) = (dp.work(), auto.work());
    let ((dp_max, dp_min), (max, min)) = (extremes_after(&dp, 60.0), extremes_after(&auto, 60.0));
    println!(
        "auto {steps} steps ({} implicit), {rhs} right-hand sides; Dormand–Prince {dp_steps}, {dp_rhs}; max {max:.1} against {dp_max:.1} N, min {min:.1} against {dp_min:.1} N",
        auto.implicit_steps()
    );
    assert!((steps as f64) < 1.05 * dp_steps as f64, "steps");
    assert!((rhs as f64) < 1.05 * dp_rhs as f64, "right-hand sides");
    // Both within 0.1% of the peak tension, the scale of issue #12's test of
    // the presets: the trough, near slack at 2% of the peak, differs by 30 N.
    assert!((max - dp_max).abs() < 1e-3 * dp_max && (min - dp_min).abs() < 1e-3 * dp_max);
}

/// A line with masses on the seabed never leaves Dormand–Prince: on
/// `slack-chain` the default's run is Dormand–Prince's, value for value.
#[test]
fn the_default_keeps_dormand_prince_where_lines_touch_the_seabed() {
    let mut s = preset("slack-chain").unwrap();
    s.solver.duration = 20.0;
    let (auto, dp) = (
        run_with(&s, IntegratorKind::Auto, 1e-6),
        run_with(&s, IntegratorKind::Dopri5, 1e-6),
    );
    assert_eq!(auto.work(), dp.work());
    assert_eq!(auto.implicit_steps(), 0);
    for (a, d) in auto.results().lines.iter().zip(&dp.results().lines) {
        assert_eq!(a.top_tension, d.top_tension);
    }
}

/// Rosenbrock–W's ∂f/∂t in a steady sea, `Model::forcing_rate`, against
/// a central difference in time of the right-hand side itself: a body
/// driven in sway, heave and roll (the line 3.6 m off G) and a far end
/// driven both ways pull a taut, moving line of three masses. Drag and added mass are off, the
/// loads whose dependence on an end's motion the rate leaves out; so the
/// two must agree in every row (the body's are its acceleration and jerk).
#[test]
fn the_forcing_rate_is_the_time_derivative_through_the_prescribed_motions() {
    use moorlab::physics::System;
    let mut s = heave_line();
    s.buoy.motion.amplitude = [1.0, 1.5, 0.1];
    s.buoy.motion.phase = 0.4;
    let line = &mut s.lines[0];
    (line.masses, line.length, line.attachment) = (3, 52.0, [2.0, -3.0]);
    (line.cdn, line.cdt, line.can, line.cat) = (0.0, 0.0, 0.0, 0.0);
    line.anchor_motion.amplitude = [0.6, 0.4];
    line.anchor_motion.period = 5.0;
    let mut sys = System::new(&s);
    let m = sys.model.dof();
    let t = 3.7;
    // The line straight from its fairlead to its far end at t (58 m apart,
    // 52 m long: every segment stretched), each mass moving.
    let mut x = vec![0.0; 2 * m];
    sys.derivatives(t, &x, &mut vec![0.0; 2 * m]);
    let (p0, pe) = (sys.ws.line_points(0)[0], sys.ws.line_points(0)[4]);
    for k in 0..3 {
        let p = p0 + (pe - p0) * ((k + 1) as f64 / 4.0);
        let layout = sys.model.layout();
        layout.set_node(&mut x, 0, k, p);
        let v = Vector2::new(0.3 - 0.2 * k as f64, 0.1 * k as f64 - 0.25);
        layout.set_node(&mut x[m..], 0, k, v);
    }
    let f = |sys: &mut System, t: f64| {
        let mut out = vec![0.0; 2 * m];
        sys.derivatives(t, &x, &mut out);
        out
    };
    let dt = 1e-5;
    let (ahead, behind) = (f(&mut sys, t + dt), f(&mut sys, t - dt));
    f(&mut sys, t);
    let mut rate = vec![0.0; 2 * m];
    sys.model.forcing_rate(t, &sys.ws, &mut rate);
    let scale = rate.iter().fold(0.0f64, |a, v| a.max(v.abs()));
    assert!(scale > 1.0, "the motions drive the line: {rate:?}");
    for (i, r) in rate.iter().enumerate() {
        let central = (ahead[i] - behind[i]) / (2.0 * dt);
        assert!(
            (r - central).abs() <= 1e-6 * scale,
            "row {i}: {r} against {central} (scale {scale})"
        );
    }
}
