//! Line failure (beyond the report): a line cut at a given time, or broken
//! where its axial force first exceeds its minimum breaking load.

use moorlab::results::BreakCause;
use moorlab::scenario::preset;
use moorlab::Simulation;

fn run(s: &moorlab::Scenario) -> Simulation {
    let mut sim = Simulation::new(s).unwrap();
    sim.run().unwrap();
    sim
}

#[test]
fn a_line_cut_at_a_time_lets_the_buoy_drift_with_the_current() {
    // The report's buoy on its one line in a 1 m/s current; the line is cut at 10 s.
    let mut s = preset("report-test").unwrap();
    s.solver.duration = 70.0;
    let intact = run(&s);
    s.lines[0].break_time = Some(10.0);
    let cut = run(&s);
    let (a, b) = (intact.results(), cut.results());
    assert_eq!(b.breaks.len(), 1);
    let e = b.breaks[0];
    assert!(
        (e.time - 10.0).abs() < 1e-12 && e.segment == 1 && e.cause == BreakCause::Time,
        "{e:?}"
    );
    // Until the cut the runs agree; after it the line holds nothing.
    for i in 0..a.len() {
        let t = a.time[i];
        if t < 10.0 {
            assert!(
                (a.body[0][i] - b.body[0][i]).abs() < 1e-6
                    && (a.lines[0].top_tension[i] - b.lines[0].top_tension[i]).abs()
                        < 1e-3 * a.lines[0].top_tension[i],
                "t = {t}"
            );
        } else if t > 10.0 {
            assert_eq!(b.lines[0].top_tension[i], 0.0, "t = {t}");
        }
    }
    // Freed, the buoy is carried by the current: (M + Axx) v̇r = −½ ρ Cd A vr²
    // for its speed vr relative to the water, so from rest in a current U
    // x(t) − x(0) = U t − ln(1 + c U t)/c with c = ½ ρ Cd A/(M + Axx) and
    // A = draft × D at the free-floating draft M/(ρ π D²/4).
    let (rho, u) = (s.environment.water_density, s.current.speed);
    let bu = &s.buoy;
    let draft = bu.mass / (rho * std::f64::consts::PI * bu.diameter * bu.diameter / 4.0);
    let c = 0.5 * rho * bu.drag_sway * draft * bu.diameter
        / (bu.mass + bu.added_mass[0][0].expect("the preset gives it"));
    let drift = |t: f64| u * t - (1.0 + c * u * t).ln() / c;
    let at = |t: f64| b.time.iter().position(|&x| (x - t).abs() < 1e-9).unwrap();
    let (x10, x70) = (b.body[0][at(10.0)], b.body[0][at(70.0)]);
    let want = drift(60.0);
    println!(
        "drift in 60 s after the cut: {:.2} m; closed form {want:.2} m",
        x70 - x10
    );
    assert!(
        ((x70 - x10) / want - 1.0).abs() < 0.1,
        "drift {} m vs {want} m",
        x70 - x10
    );
    // The intact buoy stays within a metre of where it was.
    assert!((a.body[0][at(70.0)] - a.body[0][at(10.0)]).abs() < 1.0);
}

#[test]
fn a_line_breaks_where_its_tension_first_exceeds_its_breaking_load() {
    // Appendix B: line 1 peaks at about 242 kN; give it 200 kN.
    let mut s = preset("report-appendix-b").unwrap();
    s.solver.duration = 60.0;
    let intact = run(&s);
    let mbl = 2.0e5;
    s.lines[0].breaking_load = Some(mbl);
    let broken = run(&s);
    let (a, b) = (intact.results(), broken.results());
    // The first output at which any segment of line 1 carries more than the MBL.
    let first = (0..a.len())
        .find(|&i| a.segment_tensions(i, 0).iter().any(|&f| f as f64 > mbl))
        .expect("the intact line exceeds 200 kN");
    assert_eq!(b.breaks.len(), 1, "{:?}", b.breaks);
    let e = b.breaks[0];
    println!("line 1 broke at t = {:.3} s in segment {} at {:.0} N; the intact line first exceeds {mbl} N at output t = {:.2} s", e.time, e.segment, e.tension, a.time[first]);
    assert!(
        e.cause == BreakCause::Overload && e.line == 0 && e.tension > mbl,
        "{e:?}"
    );
    assert!(
        e.time <= a.time[first] + 1e-9 && e.time > a.time[first] - 5.0,
        "{e:?}"
    );
    // Line 2 never had a breaking load and is whole; line 1 carries nothing
    // across its broken segment afterwards.
    for i in (0..b.len()).filter(|&i| b.time[i] > e.time) {
        assert_eq!(b.segment_tensions(i, 0)[e.segment - 1], 0.0);
    }
    assert!(b.lines[1].top_tension.iter().all(|v| v.is_finite()));
}

#[test]
fn a_break_between_outputs_keeps_the_outputs_on_their_times() {
    // The integrator stops at the break, 10.013 s, which is no output time.
    let mut s = preset("report-test").unwrap();
    s.solver.duration = 12.0;
    s.solver.output_interval = 0.05;
    s.lines[0].break_time = Some(10.013);
    let sim = run(&s);
    let r = sim.results();
    assert_eq!(r.len(), 241, "one output per 0.05 s and t = 0");
    for (i, &t) in r.time.iter().enumerate() {
        assert!((t - i as f64 * 0.05).abs() < 1e-9, "output {i} at {t}");
    }
    assert!((r.breaks[0].time - 10.013).abs() < 1e-12);
}

#[test]
fn breaking_inputs_are_validated() {
    let mut s = preset("report-test").unwrap();
    s.lines[0].breaking_load = Some(-1.0);
    s.lines[0].break_time = Some(f64::NAN);
    let text = moorlab::check::validate(&s).unwrap_err().to_string();
    assert!(
        text.contains("lines[0].breaking_load = -1: must be > 0 N"),
        "{text}"
    );
    assert!(text.contains("lines[0].break_time = NaN"), "{text}");
}
