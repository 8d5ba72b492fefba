//! Property tests over random valid scenarios within the limits: every run
//! either completes with finite results or stops with a message; the static
//! solver either converges or says that it did not; nothing panics.

use moorlab::scenario::{
    preset, Current, CurrentKind, DampingKind, Line, Pose, Scenario, StructuralDamping,
    WaveCurrent, WaveKind, Waves,
};
use moorlab::{SimError, Simulation, Status};
use proptest::prelude::*;

/// A buoy that floats (draft 20–80% of its height), 1–3 lines anchored on
/// the seabed on either side, of 0.9–1.6 times the straight distance; still
/// water, a regular Stokes wave or an irregular JONSWAP sea; a current.
fn scenario() -> impl Strategy<Value = Scenario> {
    (
        (10.0f64..150.0, 2.0f64..20.0, 1.0f64..10.0, 0.2f64..0.8),
        prop::collection::vec(
            (
                0.3f64..3.0,
                prop::bool::ANY,
                0.9f64..1.6,
                2usize..12,
                1.0e8f64..1.0e11,
                0.02f64..0.2,
                5.0f64..300.0,
                0.0f64..1.5,
            ),
            1..=3,
        ),
        (
            0usize..3,
            0.0f64..0.12,
            4.0f64..14.0,
            -1.5f64..1.5,
            1.0f64..7.0,
            0u64..1000,
        ),
    )
        .prop_map(
            |(
                (depth, diameter, height, draft),
                lines,
                (waves, steepness, period, current, gamma, seed),
            )| {
                let mut s = preset("report-test").unwrap();
                s.environment.depth = depth;
                s.buoy.diameter = diameter;
                s.buoy.height = height;
                s.buoy.mass =
                    1025.0 * std::f64::consts::PI * diameter * diameter / 4.0 * height * draft;
                s.buoy.position = Pose {
                    x: 0.0,
                    z: None,
                    theta: 0.0,
                };
                s.lines = lines
                    .into_iter()
                    .map(|(reach, right, slack, masses, modulus, d, mu, ratio)| {
                        let x = if right { reach * depth } else { -reach * depth };
                        let chord = (x * x + depth * depth).sqrt();
                        Line {
                            anchor: [x, 0.0],
                            length: chord * slack,
                            masses,
                            modulus,
                            diameter: d,
                            mass_per_length: mu,
                            damping: StructuralDamping {
                                kind: DampingKind::Ratio,
                                value: ratio,
                            },
                            ..Line::default()
                        }
                    })
                    .collect();
                let lambda = 9.81 * period * period / std::f64::consts::TAU;
                match waves {
                    1 => {
                        s.waves = Waves {
                            kind: WaveKind::Stokes2,
                            height: (steepness * lambda).max(0.01),
                            period: Some(period),
                            ..Waves::default()
                        }
                    }
                    2 => {
                        // Hs up to 6% of the deep-water peak wavelength, any γ and seed.
                        let hs = (0.5 * steepness * lambda).max(0.01);
                        s.waves = Waves {
                            kind: WaveKind::Jonswap,
                            significant_height: hs,
                            peak_period: period,
                            gamma,
                            seed,
                            components: 16,
                            ..Waves::default()
                        };
                    }
                    _ => {}
                }
                s.current = Current {
                    kind: CurrentKind::Uniform,
                    speed: current,
                    ..Current::default()
                };
                // Short waves against a strong current are blocked (and
                // refused): those ride on it as the report has them.
                let on = moorlab::physics::system::current_of(&s);
                if moorlab::physics::system::waves_of(&s, &on).is_err() {
                    s.current.interaction = WaveCurrent::Superposed;
                }
                // A regular wave past its breaking height is refused: the
                // steepest kept at 95% of it in the depth chosen.
                if let Ok(Some(moorlab::physics::fluid::WaveTrain::Stokes(w))) =
                    moorlab::physics::system::waves_of(&s, &on)
                {
                    s.waves.height = s.waves.height.min(0.95 * w.breaking_height());
                }
                s.solver.duration = 4.0;
                s.solver.output_interval = 0.1;
                s
            },
        )
}

fn all_finite(sim: &Simulation) -> bool {
    let r = sim.results();
    r.columns()
        .iter()
        .all(|c| c.values.iter().all(|v| v.is_finite()))
        && r.frames.iter().all(|v| v.is_finite())
}

proptest! {
    // 100 cases by default; PROPTEST_CASES=N for a longer search.
    #![proptest_config(ProptestConfig {
        cases: std::env::var("PROPTEST_CASES").ok().and_then(|v| v.parse().ok()).unwrap_or(100),
        failure_persistence: None,
        ..ProptestConfig::default()
    })]

    #[test]
    fn every_valid_scenario_runs_to_the_end_or_stops_with_a_message(s in scenario()) {
        prop_assert!(moorlab::check::validate(&s).is_ok(), "the generator makes valid scenarios: {:?}", moorlab::check::validate(&s));
        match Simulation::new(&s) {
            Err(SimError::Static(e)) => prop_assert!(!e.to_string().is_empty()),
            Err(SimError::BadStart { fault }) => prop_assert!(!fault.to_string().is_empty() && !fault.hint().is_empty()),
            Err(e) => prop_assert!(false, "unexpected error {e}"),
            Ok(mut sim) => {
                let outcome = sim.run();
                prop_assert!(all_finite(&sim), "no NaN or infinity is recorded");
                match (outcome, sim.status()) {
                    (Ok(()), Status::Finished) => prop_assert!((sim.time() - s.solver.duration).abs() < 1e-9),
                    (Err(SimError::Diverged { fault, .. }), Status::Failed(_)) => {
                        prop_assert!(!fault.to_string().is_empty() && !fault.hint().is_empty());
                        prop_assert!(sim.state().iter().all(|v| v.is_finite()), "stopped at its last good state");
                    }
                    (o, st) => prop_assert!(false, "inconsistent end: {o:?} with {st:?}"),
                }
            }
        }
    }

    #[test]
    fn scenario_json_round_trips(s in scenario()) {
        let back = moorlab::check::from_json(&s.to_json()).unwrap();
        prop_assert_eq!(back, s);
    }
}

/// Found by `scenario_json_round_trips`: without serde_json's exact float
/// parsing, 12.582714672173353 came back as 12.582714672173351, so a share
/// link or a saved file did not restore the scenario exactly.
#[test]
fn regression_json_floats_round_trip_exactly() {
    let mut s = preset("report-test").unwrap();
    s.waves = Waves {
        kind: WaveKind::Stokes2,
        height: 12.582714672173353,
        period: Some(8.942946714479517),
        ..Waves::default()
    };
    let back = moorlab::check::from_json(&s.to_json()).unwrap();
    assert_eq!(back.waves.height.to_bits(), 12.582714672173353f64.to_bits());
}
