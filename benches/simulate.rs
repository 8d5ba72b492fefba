//! Speed figures: 300 s of the report's test problem (§5, from a 5 m offset
//! so that it moves) and of the Appendix B sea state, with the default integrator.
//! Prints steps and right-hand-side evaluations per scenario, then divan's
//! wall-time statistics. Run with `cargo bench`.

use moorlab::scenario::{preset, Scenario, StartKind};
use moorlab::Simulation;

fn report_test() -> Scenario {
    let mut s = preset("report-test").unwrap();
    s.solver.start = StartKind::Offset;
    s.solver.offset = [5.0, 0.0, 0.0];
    s
}

fn appendix_b() -> Scenario {
    preset("report-appendix-b").unwrap()
}

fn simulate(s: &Scenario) -> Simulation {
    let mut sim = Simulation::new(s).unwrap();
    sim.run().unwrap();
    sim
}

fn main() {
    println!("scenario                 simulated  wall (s)   steps   rhs evals  rhs/s");
    for (name, s) in [
        ("report-test (offset 5 m)", report_test()),
        ("report-appendix-b", appendix_b()),
    ] {
        let start = std::time::Instant::now();
        let sim = simulate(&s);
        let wall = start.elapsed().as_secs_f64();
        let (steps, rhs) = sim.work();
        println!(
            "{name:24} {:7.0} s  {wall:8.3}  {steps:7}  {rhs:9}  {:.3e}",
            sim.time(),
            rhs as f64 / wall
        );
    }
    println!();
    divan::main();
}

#[divan::bench(sample_count = 5)]
fn report_test_300s() -> Simulation {
    simulate(&report_test())
}

#[divan::bench(sample_count = 3)]
fn report_appendix_b_300s() -> Simulation {
    simulate(&appendix_b())
}
