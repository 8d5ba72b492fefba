//! Composite lines (sections of different material, clump weights and
//! floats) against closed forms, conservation laws and peers: the statics of
//! a chain–polyester–chain line with a clump weight against the
//! multi-segment elastic catenary with touchdown; a lazy wave's floats
//! against the force balance of the whole line, and grown until one rides
//! at the surface, partly out of the water; mechanical energy conserved
//! without dissipation on a line of two materials carrying a clump and a
//! float; both lines exported as MoorDyn files and solved by MoorDyn 2.7.2
//! (the same lumped masses) and by MoorPy 1.3 (continuous catenaries,
//! against the line refined), and the presets' top tensions under a
//! prescribed surge against MoorDyn's run; a hand-written MoorDyn file of
//! three lines joined at two free points imported as one line.
//!
//! `cargo test --release --test composite -- --nocapture` prints the
//! figures of docs/validation.md.

use moorlab::catenary::composite::{CatenarySection, CompositeCatenary};
use moorlab::report::static_report;
use moorlab::scenario::line_types::{Grade, Material};
use moorlab::scenario::{preset, Line, MotionKind, PointBody, Pose, Scenario, Section, StartKind};
use moorlab::Simulation;

const RHO: f64 = 1025.0;
const G: f64 = 9.81;

/// A section of `material` at nominal diameter `d` (m), `length` long with
/// `masses` inside.
fn section(material: Material, d: f64, length: f64, masses: usize) -> Section {
    let mut line = Line::default();
    material.properties(d).apply(&mut line);
    Section {
        length,
        masses,
        ..line.first_section()
    }
}

/// The line of `sections` (from the anchor up) as a scenario line.
fn line_of(sections: &[Section], points: Vec<PointBody>) -> Line {
    Line {
        name: "composite".into(),
        points,
        ..Line::default()
    }
    .with_sections(sections)
}

/// The buoy held with its G (and the fairlead) at `(x, z)`, in still water
/// 100 m deep on a stiff seabed.
fn held(line: Line, x: f64, z: f64) -> Scenario {
    let mut s = preset("report-test").unwrap();
    s.current.speed = 0.0;
    s.environment.depth = 100.0;
    s.environment.seabed.stiffness = 1.0e8;
    s.buoy.motion.kind = MotionKind::Prescribed;
    s.buoy.motion.amplitude = [0.0; 3];
    s.buoy.position = Pose {
        x,
        z: Some(z),
        theta: 0.0,
    };
    s.lines = vec![line];
    s
}

/// Chain on the seabed, polyester in the water column, chain at the
/// fairlead; a 20 t clump weight at the lower joint.
fn chain_polyester_chain(per_section: usize) -> (Vec<Section>, Vec<PointBody>) {
    let chain = Material::StudlessChain(Grade::R3);
    let sections = vec![
        section(chain, 0.076, 150.0, per_section),
        section(Material::Polyester, 0.16, 120.0, per_section),
        section(chain, 0.076, 30.0, per_section),
    ];
    let clump = PointBody {
        name: "clump".into(),
        at: 150.0,
        mass: 20.0e3,
        volume: 2.6,
        ..PointBody::default()
    };
    (sections, vec![clump])
}

#[test]
fn a_chain_polyester_chain_line_with_a_clump_follows_the_multi_segment_catenary() {
    let (sections, points) = chain_polyester_chain(10);
    let closed = CompositeCatenary {
        sections: sections
            .iter()
            .map(|s| CatenarySection {
                length: s.length,
                weight: (s.mass_per_length - RHO * s.area()) * G,
                ea: s.axial_stiffness(),
            })
            .collect(),
        point_loads: points
            .iter()
            .map(|p| (p.at, (p.mass - RHO * p.volume) * G))
            .collect(),
    };
    // The clump on the seabed, then lifted off it.
    for (x, z) in [(240.0, 95.0), (270.0, 95.0)] {
        let (h, v) = closed.solve_end_forces(x, z).unwrap();
        let profile = closed.profile(h, v);
        let clump = profile.iter().find(|p| (p.0 - 150.0).abs() < 1e-9).unwrap();
        println!(
            "fairlead at ({x}, {z}) m, closed form: H = {h:.1} N, V = {v:.1} N, the clump at ({:.3}, {:.3}) m",
            clump.1, clump.2
        );
        println!("masses/section  H (N)       V (N)       force error  clump error (m)");
        let mut errors = Vec::new();
        for per_section in [5, 10, 20, 40, 80, 160] {
            let (sections, points) = chain_polyester_chain(per_section);
            let r = static_report(&held(line_of(&sections, points), x, z)).unwrap();
            let f = r.lines[0].fairlead_force;
            // Relative to the whole force: H alone is small on a slack line.
            let error = (-f[0] - h).hypot(-f[1] - v) / h.hypot(v);
            // The clump's lumped mass: the joint above the first section's masses.
            let p = r.lines[0].nodes[r.lines[0].nodes.len() - 2 - per_section];
            let ec = (p[0] - clump.1).hypot(p[1] - clump.2);
            println!(
                "{per_section:14}  {:10.1}  {:10.1}  {error:11.2e}  {ec:8.4}",
                -f[0], -f[1]
            );
            errors.push(error);
            if per_section == 160 {
                assert!(
                    error < 1e-4,
                    "the fairlead force within 0.01% at 160 masses a section: {error}"
                );
                assert!(
                    ec < 5e-3,
                    "the clump within 5 mm of the closed form's: {ec} m"
                );
            }
            // The frictionless seabed passes H to the anchor unchanged.
            let anchor = r.lines[0].anchor_force;
            assert!(
                (anchor[0] + f[0]).abs() < 1e-6 * h.max(1.0),
                "anchor H {} vs fairlead {}",
                anchor[0],
                -f[0]
            );
        }
        assert!(
            errors[0] > 10.0 * errors[errors.len() - 1],
            "the error falls with refinement: {errors:?}"
        );
    }
}

/// A lazy wave: chain from the anchor, a middle section held up by
/// floats, chain up to the fairlead; segments 10/k m long, so that every
/// float (one each 10 m along the middle section) sits on a lumped mass
/// at any k.
fn lazy_wave(k: usize) -> Line {
    let chain = Material::StudlessChain(Grade::R3);
    let sections = [
        section(chain, 0.076, 150.0, 15 * k - 1),
        section(chain, 0.076, 60.0, 6 * k - 1),
        section(chain, 0.076, 120.0, 12 * k - 1),
    ];
    // Each float lifts 15 kN net: 105 kN against the section's 59 kN in water.
    let floats = (0..=6)
        .map(|j| PointBody {
            name: format!("float {}", j + 1),
            at: 150.0 + 10.0 * j as f64,
            mass: 300.0,
            volume: (15.0e3 / G + 300.0) / RHO,
            cda: 0.8,
            ca: 0.5,
        })
        .collect();
    line_of(&sections, floats)
}

#[test]
fn a_lazy_wave_s_floats_hold_its_middle_up_and_the_line_balances() {
    let s = held(lazy_wave(2), 200.0, 95.0);
    let r = static_report(&s).unwrap();
    let line = &r.lines[0];
    let model = moorlab::physics::line::LineModel::new(&s.lines[0]);
    // Newton's law on the whole line: the end forces and the seabed carry
    // its weight in water, floats included; no current, no friction: one H.
    let weight = model.weight_in_water(RHO, G);
    let (top, bottom) = (line.fairlead_force, line.anchor_force);
    let seabed: f64 = line.nodes[1..line.nodes.len() - 1]
        .iter()
        .map(|p| s.environment.seabed.stiffness * (-p[1]).max(0.0))
        .sum();
    println!(
        "fairlead ({:.1}, {:.1}) N, anchor ({:.1}, {:.1}) N, seabed {seabed:.1} N, weight in water {weight:.1} N",
        -top[0], -top[1], bottom[0], bottom[1]
    );
    let vertical = -top[1] - bottom[1] + seabed;
    assert!(
        (vertical - weight).abs() < 1e-6 * weight.abs(),
        "ΣV = {vertical} N against the weight in water {weight} N"
    );
    assert!(
        (top[0] + bottom[0]).abs() < 1e-6 * weight.abs(),
        "ΣH = {} N",
        top[0] + bottom[0]
    );
    // Heights along the line from the anchor, by arc length.
    let height = |arc: f64| line.nodes[model.node_nearest(model.length() - arc)][1];
    let floated: Vec<f64> = (0..=12).map(|k| height(150.0 + 5.0 * k as f64)).collect();
    let upper: Vec<f64> = (1..24).map(|k| height(210.0 + 5.0 * k as f64)).collect();
    let hump = floated.iter().copied().fold(f64::MIN, f64::max);
    let sag = upper.iter().copied().fold(f64::MAX, f64::min);
    println!("the floats' section from {:.2} m up to {hump:.2} m above the seabed; the chain above it sags to {sag:.2} m", floated[0]);
    assert!(
        floated.iter().all(|&z| z > 1.0),
        "the floated section is off the seabed: {floated:?}"
    );
    assert!(
        sag < hump - 1.0,
        "a wave: the chain above the floats sags below them ({sag} m against {hump} m)"
    );
    // Without its floats the same line lies on the seabed there.
    let mut sunk = s.clone();
    sunk.lines[0].points.clear();
    let bare = &static_report(&sunk).unwrap().lines[0];
    let z = bare.nodes[model.node_nearest(model.length() - 160.0)][1];
    assert!(
        z < 0.01,
        "without floats the middle lies on the seabed: {z} m"
    );
}

/// Kinetic plus potential energy of the buoy and one composite line
/// attached at G, written out from the model's definitions (gravity,
/// buoyancy of a submerged line, springs, the seabed).
/// A segment's strain energy (J) at a stretch (m).
type Spring = Box<dyn Fn(f64) -> f64>;

/// The kinetic and the whole mechanical energy (J), and the largest strain
/// of a segment (–).
fn energy(s: &Scenario, sim: &Simulation) -> (f64, f64, f64) {
    let x = sim.state();
    let m = sim.model().dof();
    let b = &s.buoy;
    let dw = s.environment.depth;
    let area = std::f64::consts::PI * b.diameter * b.diameter / 4.0;
    let inertia = b.mass * (b.diameter * b.diameter / 16.0 + b.height * b.height / 12.0);
    let mut kinetic =
        0.5 * b.mass * (x[m] * x[m] + x[m + 1] * x[m + 1]) + 0.5 * inertia * x[m + 2] * x[m + 2];
    // Buoyancy potential ρ g A ∫ clamp(dK) d(dK), dK = dw − z + h/2 the
    // draft; the buoy stays partly wet.
    let dk = dw - x[1] + b.height / 2.0;
    assert!(
        dk > 0.0 && dk < b.height,
        "the buoy stays partly wet: draft {dk} m"
    );
    let mut potential = b.mass * G * x[1] + RHO * G * area * dk * dk / 2.0;
    let line = &s.lines[0];
    // Segments from the anchor up: (length, its strain energy at a
    // stretch, mass, displaced mass).
    let mut segments: Vec<(f64, Spring, f64, f64)> = Vec::new();
    for sec in line.all_sections() {
        let l = sec.length / (sec.masses + 1) as f64;
        for _ in 0..=sec.masses {
            let spring: Spring = match sec.tension_strain.clone() {
                None => {
                    let k = sec.axial_stiffness() / l;
                    Box::new(move |d: f64| 0.5 * k * d * d)
                }
                Some(table) => Box::new(move |d: f64| l * area_under(&table, d / l)),
            };
            segments.push((l, spring, sec.mass_per_length * l, RHO * sec.area() * l));
        }
    }
    segments.reverse();
    let layout = sim.model().layout();
    let n = layout.masses(0);
    let mut points = vec![(x[0], x[1], x[m], x[m + 1])];
    for k in 0..n {
        let (p, v) = (layout.node(x, 0, k), layout.node(&x[m..], 0, k));
        points.push((p.x, p.y, v.x, v.y));
    }
    points.push((line.anchor[0], line.anchor[1], 0.0, 0.0));
    let total: f64 = segments.iter().map(|s| s.0).sum();
    let mut arc_from_top = 0.0;
    let mut largest_strain = 0.0f64;
    for (j, (l, spring, mass, displaced)) in segments.iter().enumerate() {
        let (l, mass, displaced) = (*l, *mass, *displaced);
        let (a, bb) = (points[j], points[j + 1]);
        // Half the segment's weight at each end; its buoyancy potential
        // ρ g A l ∫₀¹ max(depth(s), 0) ds, depth linear along it (the top
        // segment reaches the buoy above the surface).
        potential += 0.5 * mass * G * (a.1 + bb.1);
        let (da, db) = (dw - a.1, dw - bb.1);
        let wet_integral = match (da >= 0.0, db >= 0.0) {
            (true, true) => 0.5 * (da + db),
            (false, false) => 0.0,
            (true, false) => da * da / (2.0 * (da - db)),
            (false, true) => db * db / (2.0 * (db - da)),
        };
        potential += displaced * G * wet_integral;
        let len = (bb.0 - a.0).hypot(bb.1 - a.1);
        potential += spring((len - l).max(0.0));
        largest_strain = largest_strain.max(len / l - 1.0);
        // Kinetic energy: half of each segment's mass at each free end.
        for (end, p) in [(j, a), (j + 1, bb)] {
            if end >= 1 && end <= n {
                kinetic += 0.25 * mass * (p.2 * p.2 + p.3 * p.3);
            }
        }
        arc_from_top += l;
    }
    assert!((arc_from_top - total).abs() < 1e-9);
    for p in &points[1..=n] {
        if p.1 < 0.0 {
            potential += 0.5 * s.environment.seabed.stiffness * p.1.powi(2);
        }
    }
    // The objects: their mass moves with their lumped mass; fully submerged,
    // their net weight (m − ρV) g.
    let model = moorlab::physics::line::LineModel::new(line);
    for o in &model.objects {
        let p = points[o.node];
        kinetic += 0.5 * o.mass * (p.2 * p.2 + p.3 * p.3);
        potential += (o.mass - RHO * o.volume) * G * p.1;
    }
    (kinetic, kinetic + potential, largest_strain)
}

/// `∫₀^e T dε` under a tension–strain table, linear between its points and
/// at its last slope beyond, by the midpoint rule on 4000 strips (each
/// strip's midpoint value exact where the table is linear across it).
fn area_under(table: &[moorlab::scenario::StrainPoint], e: f64) -> f64 {
    let tension = |x: f64| {
        let i = table
            .iter()
            .position(|p| p.strain >= x)
            .unwrap_or(table.len() - 1)
            .max(1);
        let (a, b) = (table[i - 1], table[i]);
        a.tension + (b.tension - a.tension) * (x - a.strain) / (b.strain - a.strain)
    };
    let strips = 4000;
    let h = e / strips as f64;
    (0..strips).map(|k| tension((k as f64 + 0.5) * h) * h).sum()
}

#[test]
fn energy_is_conserved_on_a_composite_line_with_a_clump_and_a_float() {
    energy_is_conserved_with(None);
}

/// As above, its rope stiffening by a tension–strain table: the spring's
/// energy is the area under the table.
#[test]
fn energy_is_conserved_on_a_rope_with_a_tension_strain_table() {
    let table = [
        (0.0, 0.0),
        (0.002, 2.0e4),
        (0.005, 8.0e4),
        (0.01, 2.0e5),
        (0.02, 5.0e5),
    ]
    .map(|(strain, tension)| moorlab::scenario::StrainPoint { strain, tension });
    energy_is_conserved_with(Some(table.to_vec()));
}

fn energy_is_conserved_with(table: Option<Vec<moorlab::scenario::StrainPoint>>) {
    let mut s = preset("report-test").unwrap();
    s.current.speed = 0.0;
    s.buoy.drag_sway = 0.0;
    s.buoy.drag_heave = 0.0;
    s.environment.seabed.damping = 0.0;
    let mut rope = Section {
        length: 25.0,
        masses: 3,
        diameter: 0.12,
        mass_per_length: 14.0,
        modulus: 4.0e9,
        ..Section::default()
    };
    let mut first = Line {
        length: 40.0,
        masses: 4,
        anchor: [0.0, 0.0],
        ..Line::default()
    };
    for (cdn, cdt, can, cat, damping) in [
        (
            &mut first.cdn,
            &mut first.cdt,
            &mut first.can,
            &mut first.cat,
            &mut first.damping.value,
        ),
        (
            &mut rope.cdn,
            &mut rope.cdt,
            &mut rope.can,
            &mut rope.cat,
            &mut rope.damping.value,
        ),
    ] {
        (*cdn, *cdt, *can, *cat, *damping) = (0.0, 0.0, 0.0, 0.0, 0.0);
    }
    let tabled = table.is_some();
    rope.tension_strain = table;
    first.sections = vec![rope];
    first.points = vec![
        PointBody {
            name: "clump".into(),
            at: 20.0,
            mass: 2.0e3,
            volume: 0.25,
            ..PointBody::default()
        },
        PointBody {
            name: "float".into(),
            at: 52.5,
            mass: 100.0,
            volume: 0.6,
            ..PointBody::default()
        },
    ];
    s.lines = vec![first];
    s.solver.start = StartKind::Offset;
    s.solver.offset = [4.0, 0.6, 0.0];
    s.solver.duration = 20.0;
    s.solver.rtol = 1e-11;
    s.solver.atol = 1e-11;
    let mut sim = Simulation::new(&s).unwrap();
    let (_, e0, _) = energy(&s, &sim);
    let mut max_strain = 0.0f64;
    let (mut max_kinetic, mut max_drift) = (0.0f64, 0.0f64);
    let mut t = 0.0;
    while t < s.solver.duration {
        t += 0.5;
        sim.advance(t);
        let (k, e, strain) = energy(&s, &sim);
        max_strain = max_strain.max(strain);
        max_kinetic = max_kinetic.max(k);
        max_drift = max_drift.max((e - e0).abs());
    }
    println!("max kinetic energy {max_kinetic:.1} J, largest energy drift {max_drift:.3e} J; largest strain {:.3}%", 100.0 * max_strain);
    assert!(max_kinetic > 1e4, "the buoy really moves");
    // The rope strains past the table's first kink.
    assert!(!tabled || max_strain > 0.002, "largest strain {max_strain}");
    assert!(
        max_drift < 1e-6 * max_kinetic,
        "drift {max_drift} J against {max_kinetic} J"
    );
}

/// The Python that has MoorDyn (and MoorPy): `MOORLAB_MOORDYN_PYTHON`, or
/// the benchmark's venv.
fn peer_python() -> Option<std::path::PathBuf> {
    if let Ok(p) = std::env::var("MOORLAB_MOORDYN_PYTHON") {
        return Some(p.into());
    }
    let venv = std::path::Path::new(env!("CARGO_MANIFEST_DIR")).join("bench/.venv/bin/python");
    venv.exists().then_some(venv)
}

/// What a peer finds: each line's fairlead tension (N) and each point's
/// position (x, y, z; z from the surface).
#[derive(serde::Deserialize)]
struct PeerStatics {
    tensions: Vec<f64>,
    points: Vec<[f64; 3]>,
}

/// A peer's static solution of `file`, its coupled point at `fairlead`;
/// the peer's own words when it finds none.
fn run_peer(
    python: &std::path::Path,
    script: &str,
    file: &std::path::Path,
    fairlead: [f64; 2],
) -> Result<PeerStatics, String> {
    let script = std::path::Path::new(env!("CARGO_MANIFEST_DIR"))
        .join("tests/data")
        .join(script);
    let out = std::process::Command::new(python)
        .arg(&script)
        .arg(file)
        .args(fairlead.iter().map(|v| v.to_string()))
        .output()
        .unwrap();
    if !out.status.success() {
        return Err(String::from_utf8_lossy(&out.stderr).trim().to_string());
    }
    Ok(serde_json::from_slice(&out.stdout).unwrap())
}

/// Moorlab's fairlead tension and joints (`joints`: indices into its
/// points) against a peer's: the tension's relative difference and the
/// farthest joint's distance (m).
fn compare(
    peer: &PeerStatics,
    ours: &moorlab::report::LineStatics,
    joints: &[usize],
    depth: f64,
) -> (f64, f64) {
    let top = peer.tensions.len() - 1;
    let e = (peer.tensions[top] - ours.top_tension) / peer.tensions[top];
    let theirs = &peer.points[1..peer.points.len() - 1];
    assert_eq!(theirs.len(), joints.len(), "one peer point per joint");
    let worst = theirs
        .iter()
        .zip(joints)
        .map(|(p, &k)| (p[0] - ours.nodes[k][0]).hypot(p[2] + depth - ours.nodes[k][1]))
        .fold(0.0f64, f64::max);
    (e, worst)
}

/// The composite line held at `(x, z)`, exported as a MoorDyn file and
/// solved by MoorDyn 2.7.2 (its initial-condition relaxation run for
/// `tmax` s and for twice that, to see that its answer stopped moving):
/// MoorDyn's fairlead tension and joint positions against Moorlab's.
fn against_moordyn(label: &str, line: Line, fine: Line, x: f64, z: f64, tolerance: f64) {
    let Some(python) = peer_python() else {
        println!("MoorDyn is not installed here (no MOORLAB_MOORDYN_PYTHON, no bench/.venv): this comparison did not run");
        return;
    };
    let s = held(line, x, z);
    let r = static_report(&s).unwrap();
    let ours = &r.lines[0];
    let depth = s.environment.depth;
    let dir =
        std::env::temp_dir().join(format!("moorlab-composite-{}-{label}", std::process::id()));
    std::fs::create_dir_all(&dir).unwrap();
    let exported = moorlab::moordyn::export(&s, [r.body.x, r.body.z, r.body.theta]);
    let fairlead = [ours.nodes[0][0], ours.nodes[0][1] - depth];
    let solve = |tmax: f64| {
        let file = dir.join(format!("{tmax}.dat"));
        // MoorDyn's dynamic relaxation, undamped by extra drag and run to
        // its end: its default stationary relaxation crawls on slack lines
        // with heavy points (a 20 t clump sank 5 m of its 40 m in 600 s).
        let options = format!("{tmax}  TmaxIC\n1  ICgenDynamic\n1  CdScaleIC\n1e-9  threshIC\n");
        let text = exported.replace("60  TmaxIC", &options);
        std::fs::write(&file, text).unwrap();
        run_peer(&python, "moordyn_points.py", &file, fairlead).unwrap()
    };
    let (short, long) = (solve(150.0), solve(300.0));
    let top = long.tensions.len() - 1;
    let settled = (long.tensions[top] - short.tensions[top]).abs() / long.tensions[top];
    println!(
        "{label}: MoorDyn's fairlead tension after 150 s and 300 s of relaxation differs by {:.4}%",
        100.0 * settled
    );
    assert!(
        settled < 1e-3,
        "{label}: MoorDyn's relaxation has not settled ({settled})"
    );
    let model = moorlab::physics::line::LineModel::new(&s.lines[0]);
    let joints = joint_nodes(&s.lines[0], &model);
    let span =
        (ours.nodes[0][0] - s.lines[0].anchor[0]).hypot(ours.nodes[0][1] - s.lines[0].anchor[1]);
    let (e, worst) = compare(&long, ours, &joints, depth);
    println!(
        "{label}: fairlead tension MoorDyn {:.1} N, Moorlab {:.1} N ({:+.3}%); the joints within {worst:.3} m of MoorDyn's ({:.3}% of the {span:.1} m span)",
        long.tensions[top], ours.top_tension, 100.0 * e, 100.0 * worst / span
    );
    assert!(
        e.abs() < tolerance,
        "{label}: fairlead tension {} vs MoorDyn's {}",
        ours.top_tension,
        long.tensions[top]
    );
    assert!(
        worst < tolerance * span,
        "{label}: a joint {worst} m from MoorDyn's"
    );
    // MoorPy's continuous catenaries, where it converges.
    let file = dir.join("moorpy.dat");
    std::fs::write(&file, &exported).unwrap();
    // MoorPy solves each piece as a continuous catenary: against Moorlab's
    // line refined (the same joints).
    let s_fine = held(fine, x, z);
    let fine_report = static_report(&s_fine).unwrap();
    let fine_joints = joint_nodes(
        &s_fine.lines[0],
        &moorlab::physics::line::LineModel::new(&s_fine.lines[0]),
    );
    match run_peer(&python, "moorpy_points.py", &file, fairlead) {
        Ok(mp) => {
            let (e, worst) = compare(&mp, &fine_report.lines[0], &fine_joints, depth);
            let t = mp.tensions[mp.tensions.len() - 1];
            println!(
                "{label}: fairlead tension MoorPy {t:.1} N ({:+.3}% from Moorlab refined); the joints within {worst:.3} m of MoorPy's",
                100.0 * e
            );
            assert!(
                e.abs() < tolerance && worst < tolerance * span,
                "{label}: MoorPy {t} N, {worst} m"
            );
        }
        Err(why) => {
            println!("{label}: MoorPy found no equilibrium ({why}); compared with MoorDyn alone")
        }
    }
    std::fs::remove_dir_all(&dir).unwrap();
}

/// The index among the static report's points (P0 at the fairlead) of
/// every joint the MoorDyn export cuts the line at, from the anchor up:
/// each section's end and each point body's mass.
fn joint_nodes(line: &Line, model: &moorlab::physics::line::LineModel) -> Vec<usize> {
    let n = model.n;
    let mut cuts: Vec<usize> = Vec::new();
    let mut at = 0;
    let sections: Vec<Section> = line.all_sections().collect();
    for s in &sections[..sections.len() - 1] {
        at += s.masses + 1;
        cuts.push(at);
    }
    cuts.extend(model.objects.iter().map(|o| n + 1 - o.node));
    cuts.sort_unstable();
    cuts.dedup();
    cuts.into_iter().map(|a| n + 1 - a).collect()
}

#[test]
fn moordyn_solves_a_chain_polyester_chain_line_with_a_clump_as_moorlab_does() {
    let (sections, points) = chain_polyester_chain(20);
    let (fine, fine_points) = chain_polyester_chain(160);
    let (coarse, fine) = (line_of(&sections, points), line_of(&fine, fine_points));
    against_moordyn(
        "chain–polyester–chain with a clump",
        coarse,
        fine,
        270.0,
        95.0,
        0.01,
    );
}

#[test]
fn moordyn_solves_a_lazy_wave_as_moorlab_does() {
    against_moordyn("lazy wave", lazy_wave(2), lazy_wave(16), 200.0, 95.0, 0.01);
}

/// A MoorDyn file written by hand (tests/data/moordyn): chain, polyester
/// and chain joined at two `Connect` points, a clump weight on the lower,
/// one line written from its upper end. Imported, it is one composite line;
/// held where the file's vessel point is, its statics agree with MoorDyn's
/// own solution of the file.
#[test]
fn a_hand_written_moordyn_composite_line_imports_as_one_line_and_solves_as_moordyn_does() {
    let path = std::path::Path::new(env!("CARGO_MANIFEST_DIR"))
        .join("tests/data/moordyn/chain_polyester_chain_clump.txt");
    let text = std::fs::read_to_string(&path).unwrap();
    let base = moorlab::moordyn::import_base("chain_polyester_chain_clump.txt");
    let (mut s, _) = moorlab::moordyn::import(&text, &base, [0.0, 50.0]).unwrap();
    assert_eq!(
        s.lines.len(),
        1,
        "three MoorDyn lines in series are one line"
    );
    let line = &s.lines[0];
    let lengths: Vec<f64> = line.all_sections().map(|s| s.length).collect();
    let masses: Vec<usize> = line.all_sections().map(|s| s.masses).collect();
    assert_eq!(
        (lengths, masses),
        (vec![150.0, 120.0, 30.0], vec![19, 19, 9])
    );
    assert_eq!(line.points.len(), 1, "the bare joint carries no body");
    let clump = &line.points[0];
    assert_eq!(
        (clump.at, clump.mass, clump.volume, clump.cda, clump.ca),
        (150.0, 20000.0, 2.6, 1.5, 1.0)
    );
    hold_at_the_vessel_point(&mut s);
    held_file_against_moordyn("hand-written file", &s, &text, &[]);
}

/// The buoy of an imported one-line scenario held still, with the fairlead
/// on the file's vessel point (0, −5), in water without current.
fn hold_at_the_vessel_point(s: &mut Scenario) {
    let g_above_fairlead = -s.lines[0].attachment[1];
    s.current.speed = 0.0;
    s.buoy.motion.kind = MotionKind::Prescribed;
    s.buoy.motion.amplitude = [0.0; 3];
    s.buoy.position = Pose {
        x: 0.0,
        z: Some(s.environment.depth - 5.0 + g_above_fairlead),
        theta: 0.0,
    };
}

/// Scenario `s` (one line, held with its fairlead at the vessel point
/// (0, −5) of the MoorDyn file `text`) solved by Moorlab and by MoorDyn
/// 2.7.2 (the file's `files` copied beside it): the fairlead tension within
/// 1% and the joints within 0.5 m of MoorDyn's.
fn held_file_against_moordyn(label: &str, s: &Scenario, text: &str, files: &[std::path::PathBuf]) {
    let r = static_report(s).unwrap();
    let ours = &r.lines[0];
    let Some(python) = peer_python() else {
        println!("MoorDyn is not installed here (no MOORLAB_MOORDYN_PYTHON, no bench/.venv): the comparison did not run");
        return;
    };
    let tag: String = label.chars().filter(char::is_ascii_alphanumeric).collect();
    let dir = std::env::temp_dir().join(format!("moorlab-file-{tag}-{}", std::process::id()));
    std::fs::create_dir_all(&dir).unwrap();
    for f in files {
        std::fs::copy(f, dir.join(f.file_name().unwrap())).unwrap();
    }
    let file = dir.join("held.dat");
    // MoorDyn's step resolves the file's stiff 3 m chain segments (its
    // default does not: NaN), its dynamic relaxation as above.
    let options =
        "0.0002  dtM\n300  TmaxIC\n1  ICgenDynamic\n1  CdScaleIC\n1e-9  threshIC\n100      WtrDpth";
    std::fs::write(
        &file,
        text.replace("Vessel ", "Coupled")
            .replace("100      WtrDpth", options),
    )
    .unwrap();
    let md = run_peer(&python, "moordyn_points.py", &file, [0.0, -5.0]).unwrap();
    let line = &s.lines[0];
    let model = moorlab::physics::line::LineModel::new(line);
    let (e, worst) = compare(&md, ours, &joint_nodes(line, &model), s.environment.depth);
    println!(
        "{label}: fairlead tension MoorDyn {:.1} N, Moorlab {:.1} N ({:+.3}%); the joints within {worst:.3} m of MoorDyn's",
        md.tensions[2], ours.top_tension, 100.0 * e
    );
    assert!(e.abs() < 0.01 && worst < 0.5, "{e} {worst}");
    std::fs::remove_dir_all(&dir).unwrap();
}

/// The `lazy-wave` preset with its floats grown from 1.8 m³ (their hump
/// rises steeply from the preset's 1.5 m³, where it is near neutral) until
/// the highest rides at the surface: it stops there, partly out of the
/// water, and the static solution moves continuously as they grow. Each
/// solution balances the line's weight with the buoyancy actually wetted —
/// the floats' over the height of a sphere of their volume, the chain's by
/// the part of each segment below the surface — written out here.
#[test]
fn a_float_that_reaches_the_surface_stops_there_with_its_wetted_volume() {
    let base = preset("lazy-wave").unwrap();
    let (rho, g, depth) = (
        base.environment.water_density,
        base.environment.gravity,
        base.environment.depth,
    );
    let below = |z: f64| depth - z;
    let mut last: Option<(f64, f64)> = None;
    let mut emerged = 0.0_f64;
    // Fine where the hump rises fast and meets the surface, then coarser.
    let fine = (0..160).map(|k| 1.8 + 0.005 * k as f64);
    let volumes: Vec<f64> = fine.chain((0..=34).map(|k| 2.6 + 0.1 * k as f64)).collect();
    for (step, &volume) in volumes.iter().enumerate() {
        let mut s = base.clone();
        for p in s.lines.iter_mut().flat_map(|l| l.points.iter_mut()) {
            p.volume = volume;
        }
        let r = static_report(&s).unwrap_or_else(|e| panic!("{volume} m³: {e}"));
        let line = &r.lines[0];
        let model = moorlab::physics::line::LineModel::new(&s.lines[0]);
        let n = &line.nodes;
        let chain: f64 = model
            .segments
            .iter()
            .zip(n.windows(2))
            .map(|(seg, ends)| {
                let (a, b) = (below(ends[0][1]), below(ends[1][1]));
                let wet = match (a >= 0.0, b >= 0.0) {
                    (true, true) => 1.0,
                    (false, false) => 0.0,
                    _ => a.max(b) / (a - b).abs(),
                };
                (seg.mass_per_length - wet * rho * seg.area) * g * seg.length
            })
            .sum();
        let mut top_float = f64::MIN;
        let floats: f64 = model
            .objects
            .iter()
            .map(|o| {
                let z = n[o.node][1];
                top_float = top_float.max(z);
                let height = (6.0 * o.volume / std::f64::consts::PI).cbrt();
                let wet = (below(z) / height + 0.5).clamp(0.0, 1.0);
                emerged = emerged.max(1.0 - wet);
                (o.mass - wet * rho * o.volume) * g
            })
            .sum();
        let seabed: f64 = n[1..n.len() - 1]
            .iter()
            .map(|p| s.environment.seabed.stiffness * (-p[1]).max(0.0))
            .sum();
        let vertical = -line.fairlead_force[1] - line.anchor_force[1] + seabed;
        let weight = chain + floats;
        assert!(
            (vertical - weight).abs() < 1e-6 * line.fairlead_tension,
            "{volume} m³: ΣV {vertical} N against {weight} N"
        );
        // The float at the surface sits at most half a sphere's height out.
        let height = (6.0 * volume / std::f64::consts::PI).cbrt();
        assert!(
            top_float <= depth + 0.5 * height,
            "{volume} m³: a float at {top_float} m"
        );
        if let Some((z0, t0)) = last {
            assert!(
                (top_float - z0).abs() < 0.5 && (line.fairlead_tension - t0).abs() < 0.01 * t0,
                "{volume} m³: a jump from ({z0}, {t0}) to ({top_float}, {})",
                line.fairlead_tension
            );
        }
        if step % 10 == 0 {
            println!(
                "floats of {volume:.2} m³: the highest at {:+.3} m from the surface, fairlead {:.1} kN",
                top_float - depth,
                line.fairlead_tension / 1e3
            );
        }
        last = Some((top_float, line.fairlead_tension));
    }
    println!(
        "the highest float ends {:.0}% out of the water",
        100.0 * emerged
    );
    assert!(
        emerged > 0.2 && emerged < 0.9,
        "the highest float {emerged} out of the water"
    );
}

/// Each composite preset in still water, its buoy driven in surge by
/// 2 m at 12 s for 60 s from rest (on the lazy wave a mass lifts off and
/// lands, and rope segments go slack and taut; the clump mooring's chain
/// stays on the seabed), against MoorDyn 2.7.2's run of the exported file with its
/// coupled points driven alike (`tests/data/moordyn_surge.py`, the same
/// lumped masses, its own initial-condition solve): every 0.1 s of the
/// run, each line's top tension within 2% RMS of MoorDyn's fairlead
/// tension, and the force on its fairlead of MoorDyn's on the coupled
/// point. Snapping lines are not compared this way: a snap lasts tens of
/// milliseconds, and the RMS of two records a few milliseconds apart is
/// that of the snap itself.
#[test]
fn dynamic_top_tension_under_prescribed_surge_follows_moordyn() {
    let Some(python) = peer_python() else {
        println!("MoorDyn is not installed here (no MOORLAB_MOORDYN_PYTHON, no bench/.venv): this comparison did not run");
        return;
    };
    // From rest at the motion's far end, so that neither run starts with a
    // jolt.
    let (amplitude, period, phase, duration) = (2.0, 12.0, -std::f64::consts::FRAC_PI_2, 60.0);
    for name in ["composite-clump", "lazy-wave"] {
        let mut s = preset(name).unwrap();
        s.waves.kind = moorlab::scenario::WaveKind::None;
        let sim = driven_in_surge(&mut s, [amplitude, period, phase, duration]);
        let r = sim.results();
        let pose = [r.body[0][0], r.body[1][0], r.body[2][0]];
        let dir = std::env::temp_dir().join(format!("moorlab-surge-{}-{name}", std::process::id()));
        std::fs::create_dir_all(&dir).unwrap();
        let file = dir.join("surge.dat");
        // MoorDyn's dynamic relaxation, long enough for the clump's line
        // to settle (as in the static comparison above).
        let options = "300  TmaxIC\n1  ICgenDynamic\n1  CdScaleIC\n1e-9  threshIC\n";
        let text = moorlab::moordyn::export(&s, pose).replace("60  TmaxIC", options);
        std::fs::write(&file, text).unwrap();
        let md = moordyn_surge(&python, &file, [amplitude, period, phase, duration]);
        assert_eq!(
            md.tensions.len(),
            s.lines.len(),
            "one MoorDyn line at each fairlead"
        );
        for (i, line) in r.lines.iter().enumerate() {
            let label = format!("{name} line {}", i + 1);
            let tension = apart(&md.at_its_times(r, &line.top_tension), &md.tensions[i]);
            println!("{label}: top tension against MoorDyn's FairTen: {tension}");
            let force = apart(&md.at_its_times(r, &line.fairlead[2]), &md.forces[i]);
            println!(
                "{label}: force on the fairlead against MoorDyn's on its coupled point: {force}"
            );
            for (what, d) in [("top tension", tension), ("fairlead force", force)] {
                assert!(d.rms < 0.02 * d.size, "{label}: {what} {d}");
            }
        }
        std::fs::remove_dir_all(&dir).unwrap();
    }
}

/// Scenario `s`'s buoy driven in surge by `[amplitude, period, phase,
/// duration]`, recorded every 0.1 s, run to its end.
fn driven_in_surge(s: &mut Scenario, [amplitude, period, phase, duration]: [f64; 4]) -> Simulation {
    s.buoy.motion.kind = MotionKind::Prescribed;
    s.buoy.motion.amplitude = [amplitude, 0.0, 0.0];
    s.buoy.motion.period = period;
    s.buoy.motion.phase = phase;
    s.solver.duration = duration;
    s.solver.output_interval = 0.1;
    let mut sim = Simulation::new(s).unwrap();
    sim.run().unwrap();
    sim
}

/// MoorDyn 2.7.2's run of a file with its coupled points driven in surge
/// (`tests/data/moordyn_surge.py`): every 0.1 s, each fairlead line's top
/// tension and the force on its coupled point (N).
struct MoorDynSurge {
    time: Vec<f64>,
    tensions: Vec<Vec<f64>>,
    forces: Vec<Vec<f64>>,
}

/// MoorDyn's run of `file`, driven by `[amplitude, period, phase, duration]`.
fn moordyn_surge(
    python: &std::path::Path,
    file: &std::path::Path,
    motion: [f64; 4],
) -> MoorDynSurge {
    let script =
        std::path::Path::new(env!("CARGO_MANIFEST_DIR")).join("tests/data/moordyn_surge.py");
    let out = std::process::Command::new(python)
        .arg(&script)
        .arg(file)
        .args(motion.map(|v| v.to_string()))
        .output()
        .unwrap();
    assert!(
        out.status.success(),
        "{}",
        String::from_utf8_lossy(&out.stderr)
    );
    let md: serde_json::Value = serde_json::from_slice(&out.stdout).unwrap();
    let series = |key: &str| -> Vec<Vec<f64>> { serde_json::from_value(md[key].clone()).unwrap() };
    MoorDynSurge {
        time: serde_json::from_value(md["t"].clone()).unwrap(),
        tensions: series("tensions"),
        forces: series("forces"),
    }
}

impl MoorDynSurge {
    /// Moorlab's record `ours` of run `r` at MoorDyn's times.
    fn at_its_times(&self, r: &moorlab::results::Results, ours: &[f64]) -> Vec<f64> {
        self.time
            .iter()
            .map(|&t| ours[r.time.iter().position(|&u| (u - t).abs() < 1e-6).unwrap()])
            .collect()
    }
}

/// How far apart two records of one quantity at the same times are.
#[derive(Clone, Copy)]
struct Apart {
    /// RMS of the difference (N).
    rms: f64,
    /// RMS of the reference (N).
    size: f64,
    /// Standard deviation of the reference (N).
    sigma: f64,
    /// Mean of the difference (N).
    mean: f64,
    /// Range of each record (N).
    ours: (f64, f64),
    theirs: (f64, f64),
}

fn apart(ours: &[f64], theirs: &[f64]) -> Apart {
    let n = theirs.len() as f64;
    let rms = |v: &mut dyn Iterator<Item = f64>| (v.map(|x| x * x).sum::<f64>() / n).sqrt();
    let mean = theirs.iter().sum::<f64>() / n;
    let range = |v: &[f64]| {
        v.iter()
            .fold((f64::INFINITY, f64::NEG_INFINITY), |(a, b), &x| {
                (a.min(x), b.max(x))
            })
    };
    Apart {
        rms: rms(&mut ours.iter().zip(theirs).map(|(a, b)| a - b)),
        size: rms(&mut theirs.iter().copied()),
        sigma: rms(&mut theirs.iter().map(|b| b - mean)),
        mean: ours.iter().zip(theirs).map(|(a, b)| a - b).sum::<f64>() / n,
        ours: range(ours),
        theirs: range(theirs),
    }
}

impl std::fmt::Display for Apart {
    fn fmt(&self, f: &mut std::fmt::Formatter) -> std::fmt::Result {
        write!(
            f,
            "{:.1}–{:.1} kN (MoorDyn {:.1}–{:.1} kN), {:.0} N RMS apart: {:.2}% of MoorDyn's RMS, {:.1}% of its standard deviation; mean difference {:+.0} N",
            self.ours.0 / 1e3,
            self.ours.1 / 1e3,
            self.theirs.0 / 1e3,
            self.theirs.1 / 1e3,
            self.rms,
            100.0 * self.rms / self.size,
            100.0 * self.rms / self.sigma,
            self.mean
        )
    }
}

/// The hand-written composite mooring above with its polyester stiffening
/// by a tension–strain table in a file beside it
/// (`tests/data/moordyn/chain_polyester_table_chain.txt`), imported and
/// held where the file's vessel point is; and the folder the file is in.
fn table_mooring() -> (Scenario, std::path::PathBuf, String) {
    let data = std::path::Path::new(env!("CARGO_MANIFEST_DIR")).join("tests/data/moordyn");
    let text = std::fs::read_to_string(data.join("chain_polyester_table_chain.txt")).unwrap();
    let base = moorlab::moordyn::import_base("chain_polyester_table_chain.txt");
    let beside = |name: &str| std::fs::read_to_string(data.join(name)).map_err(|e| e.to_string());
    let (mut s, _) = moorlab::moordyn::import_with(&text, &base, [0.0, 50.0], &beside).unwrap();
    hold_at_the_vessel_point(&mut s);
    (s, data, text)
}

/// A MoorDyn line type whose EA names a tension–strain file imports as a
/// section with that table (refused, naming the file, where no file can be
/// read beside it); held, the mooring's statics agree with MoorDyn 2.7.2's
/// own solution of the file, and differ from the linear polyester's.
#[test]
fn a_moordyn_tension_strain_table_imports_and_solves_as_moordyn_does() {
    let (s, data, text) = table_mooring();
    let polyester = &s.lines[0].sections[0];
    let table = polyester
        .tension_strain
        .as_ref()
        .expect("the polyester's table");
    assert_eq!(
        table
            .iter()
            .map(|p| (p.strain, p.tension))
            .collect::<Vec<_>>(),
        [
            (0.0, 0.0),
            (0.005, 1.0e5),
            (0.01, 2.5e5),
            (0.02, 6.5e5),
            (0.04, 1.6e6),
            (0.08, 4.0e6)
        ]
    );
    let refused = moorlab::moordyn::import(&text, &s, [0.0, 50.0])
        .unwrap_err()
        .to_string();
    assert!(
        refused.starts_with("line 7: ") && refused.contains("\"polyester_tension_strain.dat\""),
        "{refused}"
    );
    let r = static_report(&s).unwrap();
    let ours = &r.lines[0];
    // The polyester's strain at rest, on the table's curve.
    let model = moorlab::physics::line::LineModel::new(&s.lines[0]);
    let strains: Vec<f64> = model
        .segments
        .iter()
        .zip(ours.nodes.windows(2))
        .filter(|(seg, _)| seg.curve.is_some())
        .map(|(seg, p)| (p[1][0] - p[0][0]).hypot(p[1][1] - p[0][1]) / seg.length - 1.0)
        .collect();
    let (least, most) = strains
        .iter()
        .fold((f64::INFINITY, 0.0f64), |(a, b), &e| (a.min(e), b.max(e)));
    // The same mooring with the file's linear polyester (EA 3.31e7 N).
    let mut linear = s.clone();
    linear.lines[0].sections[0].tension_strain = None;
    linear.lines[0].sections[0].modulus = 3.31e7 / polyester.area();
    let linear_top = static_report(&linear).unwrap().lines[0].top_tension;
    println!(
        "tension–strain file: the polyester strained {:.3}–{:.3}% at rest; fairlead tension {:.1} N ({:.1} N with the linear EA)",
        100.0 * least,
        100.0 * most,
        ours.top_tension,
        linear_top
    );
    assert!(
        least > 0.005 && most < 0.08,
        "on the table's curve: {least} – {most}"
    );
    assert!((ours.top_tension / linear_top - 1.0).abs() > 0.01);
    let table_file = data.join("polyester_tension_strain.dat");
    held_file_against_moordyn("tension–strain file", &s, &text, &[table_file]);
}

/// The table mooring in prescribed surge, exported with its table written
/// beside the file ([`moorlab::moordyn::curve_files`]): Moorlab's top
/// tension against MoorDyn 2.7.2's run of the export, within 2% RMS.
#[test]
fn a_tension_strain_rope_in_surge_follows_moordyn() {
    let (mut s, _, _) = table_mooring();
    let (amplitude, period, phase, duration) = (3.0, 12.0, -std::f64::consts::FRAC_PI_2, 60.0);
    let sim = driven_in_surge(&mut s, [amplitude, period, phase, duration]);
    let r = sim.results();
    let Some(python) = peer_python() else {
        println!("MoorDyn is not installed here (no MOORLAB_MOORDYN_PYTHON, no bench/.venv): this comparison did not run");
        return;
    };
    let dir = std::env::temp_dir().join(format!("moorlab-table-surge-{}", std::process::id()));
    std::fs::create_dir_all(&dir).unwrap();
    let pose = [r.body[0][0], r.body[1][0], r.body[2][0]];
    let options = "0.0002  dtM\n300  TmaxIC\n1  ICgenDynamic\n1  CdScaleIC\n1e-9  threshIC\n";
    let text = moorlab::moordyn::export(&s, pose).replace("60  TmaxIC", options);
    let curves = moorlab::moordyn::curve_files(&s);
    assert_eq!(curves.len(), 1, "the polyester's table");
    for (name, table) in &curves {
        assert!(text.contains(name.as_str()), "the export names {name}");
        std::fs::write(dir.join(name), table).unwrap();
    }
    let file = dir.join("surge.dat");
    std::fs::write(&file, text).unwrap();
    let md = moordyn_surge(&python, &file, [amplitude, period, phase, duration]);
    let d = apart(
        &md.at_its_times(r, &r.lines[0].top_tension),
        &md.tensions[0],
    );
    println!(
        "tension–strain rope in {amplitude} m surge: top tension against MoorDyn's FairTen: {d}"
    );
    assert!(d.rms < 0.02 * d.size, "{d}");
    std::fs::remove_dir_all(&dir).unwrap();
}

/// A rope whose table ends below the strain it reaches: the run says which
/// segment went past it, when and how far (the curve is extrapolated
/// there); within its table, nothing.
#[test]
fn a_rope_stretched_past_its_table_is_told_so() {
    let (mut s, _, _) = table_mooring();
    s.solver.duration = 2.0;
    let mut sim = Simulation::new(&s).unwrap();
    sim.run().unwrap();
    assert_eq!(
        sim.table_warning(),
        None,
        "at rest on its table (1.25% of 8%)"
    );
    // The same rope's table cut at 1% strain: it rests at about 1.25%.
    let table = s.lines[0].sections[0].tension_strain.as_mut().unwrap();
    table.truncate(3);
    let mut sim = Simulation::new(&s).unwrap();
    sim.run().unwrap();
    let w = sim.table_warning().expect("past the table");
    println!("{w}");
    assert!(
        w.starts_with("line 1's segment ")
            && w.contains(" at 0.00 s: ")
            && w.contains("against the table's last point, 1.00% at 250 kN"),
        "{w}"
    );
    let strain: f64 = w
        .split(" s: ")
        .nth(1)
        .unwrap()
        .split('%')
        .next()
        .unwrap()
        .parse()
        .unwrap();
    assert!(strain > 1.0 && strain < 2.0, "{strain}");
    assert_eq!(sim.validity_warnings(), vec![w]);
}

/// The table mooring refined to 10–1000 masses a section: held at its
/// vessel point, every level solves and the fairlead tension converges
/// (1000 within 1e-4 of 400); with its buoy free (one line: a buoy that
/// rests where the line's pull is all vertical), 400 a section solves
/// within 1% of 200. (There the nested iteration once asked for a level
/// halfway that the sections' rounding made the fine one again, and
/// recursed until the stack ran out.)
#[test]
fn the_table_mooring_solves_refined_to_1000_masses_a_section() {
    let (held, _, text) = table_mooring();
    let refined = |s: &Scenario, n: usize| {
        let mut fine = s.clone();
        fine.lines[0].masses = n;
        fine.lines[0]
            .sections
            .iter_mut()
            .for_each(|sec| sec.masses = n);
        fine
    };
    let mut tops = Vec::new();
    for n in [10, 40, 100, 400, 1000] {
        let start = std::time::Instant::now();
        let top = static_report(&refined(&held, n)).unwrap().lines[0].top_tension;
        println!(
            "held table mooring, {n} masses a section: fairlead tension {top:.1} N in {:.3} s",
            start.elapsed().as_secs_f64()
        );
        tops.push(top);
    }
    let (t400, t1000) = (tops[3], tops[4]);
    assert!((t1000 / t400 - 1.0).abs() < 1e-4, "{t400} {t1000}");
    // Free, imported as the command line imports it: onto report-test's
    // buoy at its static pose.
    let data = std::path::Path::new(env!("CARGO_MANIFEST_DIR")).join("tests/data/moordyn");
    let base = moorlab::moordyn::import_base("chain_polyester_table_chain.txt");
    let pose = static_report(&base).unwrap().body;
    let beside = |name: &str| std::fs::read_to_string(data.join(name)).map_err(|e| e.to_string());
    let (free, _) = moorlab::moordyn::import_with(&text, &base, [pose.x, pose.z], &beside).unwrap();
    let top = |n: usize| static_report(&refined(&free, n)).unwrap().lines[0].top_tension;
    let (coarse, fine) = (top(200), top(400));
    println!("free table mooring: fairlead tension {coarse:.1} N at 200 masses a section, {fine:.1} N at 400");
    assert!((fine / coarse - 1.0).abs() < 0.01, "{coarse} {fine}");
}

/// The table mooring's one line, linear and free: at rest nothing pulls its
/// grounded rope and chain taut (statics have no friction) and no line
/// holds the buoy sideways, so its grounded masses have no one place to
/// rest. Where the solver finds none of those many balances (100 masses a
/// section), it says so, and what would make the answer one.
#[test]
fn a_free_buoy_on_one_line_slack_on_the_seabed_is_told_why_it_finds_no_balance() {
    let (_, data, text) = table_mooring();
    let base = moorlab::moordyn::import_base("chain_polyester_table_chain.txt");
    let pose = static_report(&base).unwrap().body;
    let beside = |name: &str| std::fs::read_to_string(data.join(name)).map_err(|e| e.to_string());
    let (mut free, _) =
        moorlab::moordyn::import_with(&text, &base, [pose.x, pose.z], &beside).unwrap();
    let line = &mut free.lines[0];
    line.masses = 100;
    line.tension_strain = None;
    for s in &mut line.sections {
        s.masses = 100;
        s.tension_strain = None;
    }
    let e = static_report(&free).unwrap_err().to_string();
    for words in [
        "Line 1 lies slack on the seabed",
        "its closed-form shape has no horizontal tension",
        "Nor does any line hold the buoy sideways",
        "solver.start = \"position\"",
    ] {
        assert!(e.contains(words), "{words}: {e}");
    }
}
