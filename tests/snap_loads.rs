//! Snap loads between the outputs (`results::steps`): `slack-chain`'s
//! chains snap taut in pulses of about 40 ms at the top, and its outputs
//! are 0.1 s apart. The top tension the run records between its outputs
//! against the same run sampled every millisecond, an independent record
//! of the same pulses: its extremes, mean and standard deviation within
//! 1%.
//!
//! The largest tension of any segment is sharper: a chain's seventh
//! segment snapping taut, where the damper's force jumps from zero to
//! c·v and decays by about a third each millisecond (the west chain: 0 at
//! 28.406 s, 298.6 kN at 28.407, 214.0 at 28.408, 134.7 at 28.409). A
//! millisecond's sampling catches it wherever its grid falls after the
//! jump; the steps cluster at the jump, where the explicit method's
//! error control shrinks them. So that figure is held to be no lower
//! than the millisecond's samples here, and within 1% of Dormand–Prince
//! at 1e-9 in `tests/default_accuracy.rs`.

use moorlab::results::Results;
use moorlab::scenario::{preset, IntegratorKind, Motion, MotionKind, WaveKind};
use moorlab::Simulation;

/// `slack-chain`'s first 30 s (its first snaps come at 20.8 and 21.1 s),
/// its outputs `interval` (s) apart.
fn run(interval: f64) -> Results {
    let mut s = preset("slack-chain").expect("a preset");
    s.solver.duration = 30.0;
    s.solver.output_interval = interval;
    let mut sim = Simulation::new(&s).expect("valid");
    sim.run().expect("runs to its end");
    sim.results().clone()
}

/// Maximum, minimum, mean and population standard deviation.
fn figures(v: impl Iterator<Item = f64> + Clone) -> [f64; 4] {
    let n = v.clone().count() as f64;
    let mean = v.clone().sum::<f64>() / n;
    let std = (v.clone().map(|x| (x - mean).powi(2)).sum::<f64>() / n).sqrt();
    let max = v.clone().fold(f64::NEG_INFINITY, f64::max);
    [max, v.fold(f64::INFINITY, f64::min), mean, std]
}

#[test]
fn snap_loads_between_outputs_match_a_millisecond_sampling() {
    let (coarse, fine) = (run(0.1), run(1e-3));
    for (i, (line, dense)) in coarse.lines.iter().zip(&fine.lines).enumerate() {
        let steps = &line.between;
        let top = steps.top().expect("many steps");
        let got = [top.max, top.min, top.mean, top.std];
        let want = figures(dense.top_tension.iter().copied());
        let sampled = figures(coarse.lines[i].top_tension.iter().copied());
        println!(
            "line {}: top tension between the outputs {got:.0?} N, every millisecond {want:.0?}, at the outputs {sampled:.0?}",
            i + 1
        );
        for (k, (g, w)) in got.iter().zip(&want).enumerate() {
            let scale = if k == 3 { want[3] } else { want[0] };
            assert!(
                (g - w).abs() <= 0.01 * scale,
                "line {}: figure {k} {g} N against {w} N",
                i + 1
            );
        }
        // The outputs are among the instants kept.
        assert!(top.max >= sampled[0] && top.min <= sampled[1]);
        let largest = (0..fine.len())
            .flat_map(|k| fine.segment_tensions(k, i).iter().map(|&v| f64::from(v)))
            .fold(0.0, f64::max);
        let peak = steps.peak().expect("many steps");
        println!(
            "line {}: largest tension of any segment {:.0} N (segment {}, {:.3} s), every millisecond {largest:.0} N",
            i + 1,
            peak.tension,
            peak.segment,
            peak.time
        );
        assert!(
            peak.tension >= largest,
            "line {}: {} N against {largest} N",
            i + 1,
            peak.tension
        );
    }
}

/// `composite-clump` in still water, its buoy driven in surge by 2 m at
/// 12 s for 60 s: the largest tension of each line's segments.
fn driven_largest(rtol: f64, tension_rtol: f64, integrator: IntegratorKind) -> Vec<f64> {
    let mut s = preset("composite-clump").expect("a preset");
    s.waves.kind = WaveKind::None;
    s.buoy.motion = Motion {
        kind: MotionKind::Prescribed,
        amplitude: [2.0, 0.0, 0.0],
        period: 12.0,
        phase: 0.0,
    };
    s.solver.duration = 60.0;
    (s.solver.rtol, s.solver.atol) = (rtol, rtol);
    s.solver.tension_rtol = tension_rtol;
    s.solver.integrator = integrator;
    let mut sim = Simulation::new(&s).expect("valid");
    sim.run().expect("runs to its end");
    let lines = sim.results().line_summaries(&s.lines);
    lines.iter().map(|l| l.max_tension).collect()
}

/// A loose tolerance on the state does not let a stiff chain's tension
/// run away: the step is held to `solver.tension_rtol` on every segment's
/// axial force. At rtol = atol = 1e-2 the largest tensions stay within 2%
/// of Dormand–Prince at 1e-9, by the default and by Dormand–Prince alone;
/// with the force's tolerance opened to 0.1 they do not (measured: 211
/// and 199 kN against 108 and 75 kN).
#[test]
fn a_loose_tolerance_keeps_a_driven_chain_s_tension() {
    let reference = driven_largest(1e-9, 1e-3, IntegratorKind::Dopri5);
    let apart = |got: &[f64]| {
        got.iter()
            .zip(&reference)
            .map(|(g, r)| (g / r - 1.0).abs())
            .fold(0.0, f64::max)
    };
    for integrator in [IntegratorKind::Auto, IntegratorKind::Dopri5] {
        let got = driven_largest(1e-2, 1e-3, integrator);
        println!("{integrator:?} at 1e-2: largest tensions {got:.0?} against {reference:.0?}");
        assert!(
            apart(&got) < 0.02,
            "{integrator:?}: {got:?} against {reference:?}"
        );
    }
    let open = driven_largest(1e-2, 0.1, IntegratorKind::Dopri5);
    println!("tension tolerance 0.1: {open:.0?}");
    assert!(apart(&open) > 0.5, "{open:?} against {reference:?}");
}
