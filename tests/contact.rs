//! Tension-only segments and seabed contact behave as docs/model.md specifies
//! (forces 1 and 4): a slack segment carries nothing, a taut one pulls with
//! EA/l times its elongation, and a mass below the seabed is pushed up with
//! kE times its depth.

use moorlab::physics::System;
use moorlab::scenario::{preset, MotionKind, Pose, Scenario};

/// One line of two 25 m segments hung from a buoy held at (0, 40), no
/// current: the single lumped mass is wherever the test puts it.
fn one_mass() -> Scenario {
    let mut s = preset("report-test").unwrap();
    s.current.speed = 0.0;
    s.buoy.motion.kind = MotionKind::Prescribed;
    s.buoy.position = Pose {
        x: 0.0,
        z: Some(40.0),
        theta: 0.0,
    };
    s.lines[0].masses = 1;
    s.lines[0].length = 50.0;
    s.lines[0].anchor = [0.0, 0.0];
    s
}

fn force_on_mass(s: &Scenario, x: f64, z: f64) -> (f64, f64, usize, usize, f64) {
    let mut sys = System::new(s);
    let m = sys.model.dof();
    let mut state = vec![0.0; 2 * m];
    state[3] = x;
    state[4] = z;
    let mut f = vec![0.0; m];
    sys.generalized_forces(0.0, &state, &mut f);
    let loads = sys.ws.line_loads(0);
    (
        f[3],
        f[4],
        loads.slack_segments,
        loads.seabed_nodes,
        loads.top_tension,
    )
}

#[test]
fn slack_segments_carry_nothing() {
    let s = one_mass();
    let l = &s.lines[0];
    let seg = 25.0;
    // Both chords (20 m) shorter than 25 m: only weight and buoyancy act.
    let (fx, fz, slack, bed, top) = force_on_mass(&s, 0.0, 20.0);
    let net_weight = (l.mass_per_length - 1025.0 * l.area()) * seg * 9.81;
    assert_eq!((slack, bed), (2, 0));
    assert_eq!(top, 0.0);
    assert!(
        fx.abs() < 1e-12 && (fz + net_weight).abs() < 1e-9,
        "{fz} vs {}",
        -net_weight
    );
}

#[test]
fn a_taut_segment_pulls_with_ea_over_l_times_its_elongation() {
    let s = one_mass();
    let l = &s.lines[0];
    let k = l.axial_stiffness() / 25.0;
    // Upper chord 30 m (5 m stretch upward), lower 10 m (slack).
    let (fx, fz, slack, _, top) = force_on_mass(&s, 0.0, 10.0);
    let net_weight = (l.mass_per_length - 1025.0 * l.area()) * 25.0 * 9.81;
    assert_eq!(slack, 1);
    assert!((top - k * 5.0).abs() < 1e-6 * k);
    assert!(fx.abs() < 1e-9 && (fz - (k * 5.0 - net_weight)).abs() < 1e-6 * k);
}

#[test]
fn a_mass_below_the_seabed_is_pushed_up_with_ke_times_its_depth() {
    let mut s = one_mass();
    s.lines[0].length = 90.0; // both segments 45 m: slack at any depth here
    let l = &s.lines[0];
    let ke = s.environment.seabed.stiffness;
    let net_weight = (l.mass_per_length - 1025.0 * l.area()) * 45.0 * 9.81;
    let (_, above, _, bed_above, _) = force_on_mass(&s, 3.0, 0.02);
    assert_eq!(bed_above, 0);
    assert!((above + net_weight).abs() < 1e-9);
    let (fx, below, slack, bed, _) = force_on_mass(&s, 3.0, -0.05);
    assert_eq!((slack, bed), (2, 1));
    assert!(
        fx.abs() < 1e-12 && (below - (ke * 0.05 - net_weight)).abs() < 1e-6,
        "{below}"
    );
}
