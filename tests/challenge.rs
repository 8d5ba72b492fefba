//! The page's design challenges (src/challenge.rs): each has a design that
//! passes, a light one that fails for a named reason at the time it
//! happened, and its verdict agrees with the run's own records, read here
//! from the results directly.

use moorlab::challenge::{challenges, mooring_mass, Challenge, Failure, Verdict};
use moorlab::results::Results;
use moorlab::Simulation;

fn run(c: &Challenge, design: &[f64]) -> (moorlab::scenario::Scenario, Results, Verdict) {
    let s = c.design(design).unwrap();
    let mut sim = Simulation::new(&s).unwrap();
    sim.run().unwrap();
    let r = sim.results().clone();
    let v = c.verdict(&s, &r, None);
    (s, r, v)
}

/// The largest |x − x(0)| of G over the recorded samples, and the first
/// time it passes `limit`.
fn offsets(r: &Results, limit: f64) -> (f64, Option<f64>) {
    let x0 = r.body[0][0];
    let max = r.body[0].iter().map(|x| (x - x0).abs()).fold(0.0, f64::max);
    let first = r
        .time
        .iter()
        .zip(&r.body[0])
        .find(|(_, x)| (*x - x0).abs() > limit)
        .map(|(t, _)| *t);
    (max, first)
}

/// The starting design passes, with figures that are the run's: the
/// largest offset from the recorded x, each line's largest tension from its
/// step-by-step record (no line near its breaking load), the mass from the
/// lines' lengths and masses per length.
#[test]
fn every_challenge_starts_with_a_design_that_passes() {
    for c in challenges() {
        let design: Vec<f64> = c.controls.iter().map(|k| k.value).collect();
        let (s, r, v) = run(&c, &design);
        assert!(v.passed, "{}: {:?}", c.id, v.text);
        assert!(v.failures.is_empty());
        assert_eq!(r.time.last().copied(), Some(s.solver.duration));
        let (max, first) = offsets(&r, c.max_offset);
        assert_eq!(v.max_offset, max);
        assert!(first.is_none() && max <= c.max_offset, "{max}");
        for (i, l) in v.lines.iter().enumerate() {
            let peak = r.lines[i].between.peak().unwrap().tension;
            assert_eq!(l.max_tension, peak);
            assert!(peak < l.breaking_load.unwrap(), "{}: {peak}", l.name);
        }
        let mass: f64 = s.lines.iter().map(|l| l.length * l.mass_per_length).sum();
        assert_eq!(v.mass, mass);
        println!(
            "{}: starts passing with {:.2} t, offset {:.2} m of {} m, peak tensions {:?} kN",
            c.id,
            mass / 1e3,
            max,
            c.max_offset,
            v.lines
                .iter()
                .map(|l| (l.max_tension / 1e3).round())
                .collect::<Vec<_>>()
        );
    }
}

/// The lightest design the controls allow (short, thin chains close in)
/// fails: a chain snaps and breaks, and the buoy, held by the other alone,
/// drifts off station. The verdict names both, in the order and at the
/// times the run recorded them.
#[test]
fn the_lightest_design_fails_with_what_broke_and_when() {
    let c = &challenges()[0];
    let lightest: Vec<f64> = c.controls.iter().map(|k| k.control.min).collect();
    let (s, r, v) = run(c, &lightest);
    assert!(!v.passed);
    assert!(v.mass < 0.05 * mooring_mass(&c.scenario), "{}", v.mass);
    let b = r.breaks.first().expect("a chain breaks");
    let broke = v
        .failures
        .iter()
        .find_map(|f| match f {
            Failure::Broke {
                time,
                tension,
                breaking_load,
                line,
            } => Some((*time, *tension, *breaking_load, line.clone())),
            _ => None,
        })
        .expect("the verdict names the break");
    assert_eq!(broke.0, b.time);
    assert_eq!(broke.3, s.lines[b.line].name);
    assert!(broke.1 > broke.2 && broke.2 == s.lines[b.line].breaking_load.unwrap());
    let (_, first) = offsets(&r, c.max_offset);
    let drifted = v.failures.iter().find_map(|f| match f {
        Failure::Drifted { time, max, .. } => Some((*time, *max)),
        _ => None,
    });
    assert_eq!(drifted.map(|d| d.0), first);
    assert_eq!(drifted.map(|d| d.1), Some(offsets(&r, 0.0).0));
    let times: Vec<f64> = v
        .failures
        .iter()
        .map(|f| match f {
            Failure::Broke { time, .. }
            | Failure::Drifted { time, .. }
            | Failure::Stopped { time, .. } => *time,
            Failure::CannotStart { .. } => 0.0,
        })
        .collect();
    assert!(times.windows(2).all(|w| w[0] <= w[1]), "{times:?}");
    assert_eq!(v.text.len(), v.failures.len());
    println!("{:?}", v.text);
}

#[test]
fn a_design_outside_its_controls_is_refused_by_name() {
    let c = &challenges()[0];
    let e = c.design(&[70.0, 200.0, 120.0]).unwrap_err();
    assert_eq!(e, "Chain size = 200: must be from 16 to 76 mm");
    assert!(c.design(&[70.0]).unwrap_err().contains("3 values"));
    let e = c.design(&[f64::NAN, 30.0, 120.0]).unwrap_err();
    assert!(e.starts_with("Chain length = NaN"), "{e}");
    // As the page takes it.
    let d = c.try_design(&[70.0, 200.0, 120.0]);
    assert!(!d.ok && d.scenario.is_none());
    assert_eq!(
        d.error.as_deref(),
        Some("Chain size = 200: must be from 16 to 76 mm")
    );
    let d = c.try_design(&[70.0, 20.0, 120.0]);
    // 2 × 70 m of 20 mm chain, 20 000 d² = 8 kg/m (MoorPy's studless chain).
    assert!(
        d.ok && (d.mass - 2.0 * 70.0 * 8.0).abs() < 1e-9,
        "{}",
        d.mass
    );
}

/// A run cut short (here by hand, at 60 s of 180) passes nothing, and one
/// that stopped says why.
#[test]
fn an_unfinished_or_stopped_run_does_not_pass() {
    let c = &challenges()[0];
    let s = c.scenario.clone();
    let mut sim = Simulation::new(&s).unwrap();
    sim.advance(60.0);
    let v = c.verdict(&s, sim.results(), None);
    assert!(!v.passed && v.failures.is_empty() && v.text.is_empty());
    let v = c.verdict(&s, sim.results(), Some("diverged"));
    assert!(!v.passed);
    assert_eq!(v.text, ["The run stopped at 60.0 s: diverged"]);
}
