//! Moorlab side of the MoorDyn comparison (bench/compare.sh): the report's
//! test line with its fairlead held at (28.8873, 50.3312) m and driven in
//! heave, 1.5 m at 7 s, for 300 s; no current, no waves; Cdn 1.2, Cdt 0.008,
//! Can 1, Cat 0, structural damping 0.8 × critical (MoorDyn's BA = −0.8).
//! Prints JSON: the median wall time of the stepping loop over the runs (the
//! static start, timed apart as `init_seconds`, is excluded, as MoorDyn's
//! initialisation is on its side), steps, RHS evaluations, and the steady
//! (second half of the run) max and min top-segment tension, read every
//! 50 ms, and the most slack segments and masses on the seabed at any output.
//!
//! `cargo run --release --example heave_line -- [RUNS] [MASSES] [LINES] [DURATION] [auto|dopri5|rosenbrock] [TOL]`
//! Without an integrator, the scenario format's default integrator and
//! tolerances: what a user gets.

use moorlab::scenario::{preset, IntegratorKind, MotionKind, Pose};
use moorlab::Simulation;

fn main() {
    let words: Vec<String> = std::env::args().skip(1).collect();
    let defaults = moorlab::scenario::Solver::default();
    let integrator = if words.iter().any(|w| w == "rosenbrock") {
        IntegratorKind::Rosenbrock
    } else if words.iter().any(|w| w == "dopri5") {
        IntegratorKind::Dopri5
    } else if words.iter().any(|w| w == "auto") {
        IntegratorKind::Auto
    } else {
        defaults.integrator
    };
    let args: Vec<f64> = words.iter().filter_map(|a| a.parse().ok()).collect();
    let tol = args.get(4).copied().unwrap_or(defaults.rtol);
    let runs = args.first().map_or(5, |&v| v as usize).max(1);
    let masses = args.get(1).map_or(10, |&v| v as usize);
    let lines = args.get(2).map_or(1, |&v| v as usize);
    let duration = args.get(3).copied().unwrap_or(300.0);
    let mut s = preset("report-test").expect("preset exists");
    s.current.speed = 0.0;
    s.buoy.motion.kind = MotionKind::Prescribed;
    s.buoy.motion.amplitude = [0.0, 1.5, 0.0];
    s.buoy.motion.period = 7.0;
    s.buoy.position = Pose {
        x: 28.8873,
        z: Some(50.3312),
        theta: 0.0,
    };
    s.lines[0].masses = masses;
    // More lines: copies of the first (the cost scales; each hangs the same way).
    let first = s.lines[0].clone();
    s.lines = (0..lines).map(|_| first.clone()).collect();
    s.solver.duration = duration;
    s.solver.integrator = integrator;
    s.solver.rtol = tol;
    s.solver.atol = tol;
    s.solver.output_interval = 0.05;
    let mut walls = Vec::new();
    let mut init = Vec::new();
    let mut last = None;
    for _ in 0..runs {
        let start = std::time::Instant::now();
        let mut sim = Simulation::new(&s).expect("the scenario is valid");
        init.push(start.elapsed().as_secs_f64());
        let start = std::time::Instant::now();
        sim.run().expect("the run completes");
        walls.push(start.elapsed().as_secs_f64());
        last = Some(sim);
    }
    init.sort_by(f64::total_cmp);
    walls.sort_by(f64::total_cmp);
    let sim = last.expect("at least one run");
    let r = sim.results();
    let steady: Vec<f64> = r
        .time
        .iter()
        .zip(&r.lines[0].top_tension)
        .filter(|(t, _)| **t > duration / 2.0)
        .map(|(_, v)| *v)
        .collect();
    let (steps, rhs) = sim.work();
    println!(
        "{}",
        serde_json::json!({
            "integrator": integrator,
            "tolerance": tol,
            "wall_seconds": walls[walls.len() / 2],
            "walls": walls,
            "init_seconds": init[init.len() / 2],
            "steps": steps,
            "rhs_evaluations": rhs,
            "masses_per_line": masses,
            "lines": lines,
            "simulated_seconds": duration,
            "max_tension": steady.iter().copied().fold(f64::NEG_INFINITY, f64::max),
            "min_tension": steady.iter().copied().fold(f64::INFINITY, f64::min),
            "slack_segments_max": r.lines[0].slack_segments.iter().copied().fold(0.0, f64::max),
            "seabed_nodes_max": r.lines[0].seabed_nodes.iter().copied().fold(0.0, f64::max),
        })
    );
}
