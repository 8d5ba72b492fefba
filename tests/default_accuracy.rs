//! What a user gets (issue #12): on every preset as shipped, the default
//! integrator and tolerances against Dormand–Prince at 1e-9, the converged
//! reference. For every recorded motion: the maximum, minimum and mean
//! within 1% of its range, the standard deviation within 1% of its own.
//! For every line's tension, between the outputs too (`LineSeries::between`): the
//! top segment's maximum, minimum and mean within 1% of its peak, its
//! standard deviation within 1% of its own, and the largest tension of any
//! segment within 1%. The same lines broken at times within 1%. Prints
//! each preset's largest difference and both runs' cost.
//!
//! Why tensions at the steps and not at the outputs: `slack-chain`'s snap
//! loads last about 40 ms, and its outputs are 0.1 s apart. Sampled there,
//! the west chain's largest top tension was 87.7, 107.4, 110.5, 92.0 and
//! 104.5 kN at Dormand–Prince 1e-6 to 1e-10 — wherever a millisecond's
//! difference in a snap's timing put the samples. Sampled every
//! millisecond it is 126.7, 126.2, 126.5 and 126.5 kN at 1e-6, 1e-8, 1e-9
//! and 1e-10, and its standard deviation 12.91–12.92 kN (12.69–13.01 at
//! the outputs). The motions agree to every digit shown at either spacing.

use moorlab::results::{Results, Stats};
use moorlab::scenario::{preset, preset_names, IntegratorKind, Scenario};
use moorlab::Simulation;

/// Issue #12's 1%, on every preset.
const TOLERANCE: f64 = 0.01;

/// The run of `s` and its wall time (s).
fn run(s: &Scenario) -> (Simulation, f64) {
    let start = std::time::Instant::now();
    let mut sim = Simulation::new(s).expect("a preset is valid");
    sim.run().expect("a preset runs to its end");
    (sim, start.elapsed().as_secs_f64())
}

/// A compared figure: its name, and its four values (maximum, minimum,
/// mean, standard deviation) or one (a peak).
struct Figure {
    name: String,
    values: Vec<f64>,
    is_force: bool,
}

/// The compared figures: the motions at the outputs; per line, the top
/// tension at every step and the largest tension of any segment.
fn compared(r: &Results) -> Vec<Figure> {
    let mut figures: Vec<Figure> = r
        .columns()
        .into_iter()
        .filter(|c| ["x", "z", "theta"].contains(&c.name.as_str()))
        .map(|c| {
            let s = Stats::of(c.values).expect("recorded");
            Figure {
                name: c.name.clone(),
                values: vec![s.max, s.min, s.mean, s.std],
                is_force: false,
            }
        })
        .collect();
    for (i, line) in r.lines.iter().enumerate() {
        let (steps, top) = (
            &line.between,
            line.between.top().expect("a run of many steps"),
        );
        figures.push(Figure {
            name: format!("line{}_top_tension", i + 1),
            values: vec![top.max, top.min, top.mean, top.std],
            is_force: true,
        });
        figures.push(Figure {
            name: format!("line{}_largest_tension", i + 1),
            values: vec![steps.peak().expect("a run of many steps").tension],
            is_force: true,
        });
    }
    figures
}

/// The largest difference of `got` from `want`, each as a fraction of its
/// scale: a force's size, a motion's range (its size if it does not move:
/// a still preset's motions); a standard deviation, its own.
fn worst_difference(got: &Figure, want: &Figure) -> f64 {
    let w = &want.values;
    let size = w[..w.len().min(2)]
        .iter()
        .fold(0.0f64, |a, v| a.max(v.abs()));
    let scale = if want.is_force || w.len() == 1 {
        size
    } else {
        w[0] - w[1]
    };
    let scale = if scale > 1e-9 * size.max(1.0) {
        scale
    } else {
        size.max(1.0)
    };
    got.values
        .iter()
        .zip(w)
        .enumerate()
        .map(|(k, (g, w))| {
            let own = if k == 3 { w.max(1e-3 * scale) } else { scale };
            (g - w).abs() / own
        })
        .fold(0.0, f64::max)
}

#[test]
fn the_default_integrator_matches_tight_dormand_prince_on_every_preset() {
    for &name in preset_names() {
        let shipped = preset(name).expect("a listed preset");
        let mut tight = shipped.clone();
        tight.solver.integrator = IntegratorKind::Dopri5;
        (tight.solver.rtol, tight.solver.atol) = (1e-9, 1e-9);
        let ((sim, wall), (reference, ref_wall)) = (run(&shipped), run(&tight));
        let (got, want) = (compared(sim.results()), compared(reference.results()));
        assert_eq!(got.len(), want.len(), "{name}: the same figures");
        let mut worst = (0.0, String::new());
        for (g, w) in got.iter().zip(&want) {
            let d = worst_difference(g, w);
            assert!(
                d <= TOLERANCE,
                "{name}: {} differs by {:.3}% of its scale: {:?} against {:?}",
                g.name,
                100.0 * d,
                g.values,
                w.values
            );
            if d > worst.0 {
                worst = (d, g.name.clone());
            }
        }
        let (breaks, ref_breaks) = (&sim.results().breaks, &reference.results().breaks);
        assert_eq!(
            breaks.len(),
            ref_breaks.len(),
            "{name}: the same lines break"
        );
        for (b, r) in breaks.iter().zip(ref_breaks) {
            assert_eq!(b.line, r.line, "{name}: the same lines break");
            assert!(
                (b.time - r.time).abs() <= TOLERANCE * r.time,
                "{name}: break at {} s against {} s",
                b.time,
                r.time
            );
        }
        let ((steps, rhs), (ref_steps, ref_rhs)) = (sim.work(), reference.work());
        println!(
            "{name}: {:?} rtol {:e}: largest difference {:.4}% ({}); {steps} steps, {rhs} right-hand sides, {wall:.2} s; Dormand–Prince 1e-9: {ref_steps} steps, {ref_rhs} right-hand sides, {ref_wall:.2} s",
            shipped.solver.integrator,
            shipped.solver.rtol,
            100.0 * worst.0,
            worst.1,
        );
    }
}
