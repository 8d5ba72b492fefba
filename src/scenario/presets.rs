//! Named scenarios: the report's test problem (§5), its Appendix B sea state,
//! a slack chain that lifts off and lands on the seabed in steep waves, the
//! Appendix B mooring in an irregular (JONSWAP) sea, and two composite
//! moorings: chain–polyester–chain with clump weights, and a lazy wave.

use super::line_types::{Grade, Material};
use super::{
    Buoy, Current, DampingKind, Environment, Hydrodynamics, Line, PointBody, Pose, Scenario,
    Seabed, Section, Solver, StructuralDamping, WaveCurrent, WaveKind, Waves, FORMAT_VERSION,
};

/// Names of the presets, in the order a picker shows them.
pub fn preset_names() -> &'static [&'static str] {
    &[
        "report-test",
        "report-appendix-b",
        "slack-chain",
        "jonswap-sea",
        "composite-clump",
        "lazy-wave",
    ]
}

/// The preset called `name`, if there is one.
pub fn preset(name: &str) -> Option<Scenario> {
    match name {
        "report-test" => Some(report_test()),
        "report-appendix-b" => Some(report_appendix_b()),
        "slack-chain" => Some(slack_chain()),
        "jonswap-sea" => Some(jonswap_sea()),
        "composite-clump" => Some(composite_clump()),
        "lazy-wave" => Some(lazy_wave()),
        _ => None,
    }
}

/// The report's mooring line (§5): 60 m, 0.1 m, 150 kg/m, E = 10 GPa, 10
/// masses (the line defaults), anchored on the seabed at `anchor_x`.
fn report_line(anchor_x: f64) -> Line {
    Line {
        anchor: [anchor_x, 0.0],
        ..Line::default()
    }
}

pub(super) fn report_test() -> Scenario {
    Scenario {
        version: FORMAT_VERSION,
        name: "report-test".into(),
        notes: "Test problem of NRC TR-2012-04 §5: a 12 m × 6 m cylindrical buoy in 50 m of water under a 1 m/s current, \
                moored at its centre of mass by one 60 m line (10 lumped masses). The report prints M0 = 3.5e5 kg, but its \
                own vertical support (ρV0 − M0)g = 9.2018e4 N with V0 = 301.8342 m³ requires M0 = 3.0e5 kg, used here. \
                The report states no line drag coefficients; this preset assumes Cdn = 1.2, Cdt = 0.008 (those of \
                MoorDyn's comparison), Can = 1, Cat = 0, and structural damping of 0.8 × critical. The report computed the \
                buoy's hydrodynamics elsewhere and states none of them: this preset uses the report's model of the fluid \
                loads (buoy.hydrodynamics = \"report\": every fluid force at the centre of the draft, no wave moment) with \
                sway and heave drag coefficients 1.5 and 1.0, no added mass or added inertia and no sway, heave or roll damping \
                (each given as 0; left blank they would be estimated). The report finds \
                G at (28.8873, 50.3312) m."
            .into(),
        environment: Environment::default(),
        waves: Waves::default(),
        current: Current { speed: 1.0, interaction: WaveCurrent::Superposed, ..Current::default() },
        buoy: Buoy {
            position: Pose { x: 28.0, z: None, theta: 0.0 },
            hydrodynamics: Hydrodynamics::Report,
            ..Buoy::default()
        }
        .without_added_mass_or_damping(),
        lines: vec![Line { name: "line 1".into(), ..report_line(0.0) }],
        solver: Solver::default(),
    }
}

fn report_appendix_b() -> Scenario {
    let base = report_test();
    Scenario {
        name: "report-appendix-b".into(),
        notes: "Appendix B of NRC TR-2012-04: the test problem's buoy on two of its lines, in a regular Stokes wave \
                T = 7 s, H = 3 m (λ = 76 m in 50 m of water) with the 1 m/s current. The report gives the second anchor as \
                (0, 20); read here as 20 m along the seabed, (20, 0). M0 = 3.0e5 kg as in the test problem. The wave grows \
                over its first two periods (waves.ramp_time = 14 s; set it to 0 for an abrupt start, which snaps line 1 \
                to about 1.6 MN in the first seconds). As in the report, the wave and the current are superposed \
                (current.interaction = \"superposed\": the still-water wavenumber), and the buoy's fluid loads are the \
                report's model, as in the test problem."
            .into(),
        waves: Waves { kind: WaveKind::Stokes2, height: 3.0, period: Some(7.0), ramp_time: 14.0, ..Waves::default() },
        lines: vec![Line { name: "line 1".into(), ..report_line(0.0) }, Line { name: "line 2".into(), ..report_line(20.0) }],
        ..base
    }
}

fn slack_chain() -> Scenario {
    let chain = |name: &str, anchor_x: f64, attach_x: f64| Line {
        name: name.into(),
        attachment: [attach_x, -1.5],
        anchor: [anchor_x, 0.0],
        length: 70.0,
        diameter: 0.14,
        mass_per_length: 115.0,
        modulus: 3.0e10,
        masses: 16,
        damping: StructuralDamping {
            kind: DampingKind::Ratio,
            value: 0.8,
        },
        cdn: 2.4,
        cdt: 1.15,
        can: 1.0,
        cat: 0.5,
        ..Line::default()
    };
    Scenario {
        version: FORMAT_VERSION,
        name: "slack-chain".into(),
        notes: "A small buoy held between two slack chains in 25 m of water, in a steep 4 m, 8 s wave. Watch the chains \
                lift off the seabed as the buoy is pushed away and land again as it comes back, and the tension snap up \
                when a chain straightens. Chain: 115 kg/m (76 mm studless), hydrodynamic diameter 0.14 m. The wave grows \
                over its first two periods. Buoy: the wave's pressure on the hull and its diffraction, with their roll \
                moment (buoy.hydrodynamics = \"hull\"), drag coefficients 1.0 in sway and 1.5 in heave (the base's drag \
                strips also damp its roll), added masses 2e4 kg (sway) and 3e4 kg (heave) assumed, no added inertia, no \
                linear damping, no sway–roll coupling (each given). Where the model ends: the buoy rolls to about 14° in \
                this wave, past the 9.7° at which the upright hull's small-angle restoring couple is 10% short of a \
                wall-sided hull's; the run says so."
            .into(),
        environment: Environment { depth: 25.0, ..Environment::default() },
        waves: Waves { kind: WaveKind::Stokes2, height: 4.0, period: Some(8.0), ramp_time: 16.0, ..Waves::default() },
        current: Current::default(),
        buoy: Buoy {
            diameter: 6.0,
            height: 4.0,
            mass: 4.0e4,
            drag_sway: 1.0,
            drag_heave: 1.5,
            added_mass: [[Some(2.0e4), Some(0.0)], [Some(0.0), Some(3.0e4)]],
            position: Pose { x: 0.0, z: None, theta: 0.0 },
            ..Buoy::default().without_added_mass_or_damping()
        },
        lines: vec![chain("west chain", -60.0, -3.0), chain("east chain", 60.0, 3.0)],
        solver: Solver { duration: 120.0, ..Solver::default() },
    }
}

/// Appendix B's two-line mooring in a JONSWAP sea of Hs = 3 m, Tp = 9 s.
fn jonswap_sea() -> Scenario {
    let b = report_appendix_b();
    Scenario {
        name: "jonswap-sea".into(),
        notes: "The report's buoy and two lines (Appendix B) in an irregular sea: a JONSWAP spectrum with Hs = 3 m, \
                Tp = 9 s, γ = 3.3, as 64 linear components with random phases (seed 1: change it for another sea with \
                the same statistics), growing in over 20 s, with the 1 m/s current. The summary gives each line's mean \
                of the highest third of its tension peaks. The buoy's fluid loads are the wave's pressure on the hull \
                and its diffraction, component by component (buoy.hydrodynamics = \"hull\", so the waves roll it), each \
                component Doppler-shifted by the current (current.interaction = \"doppler\"), with Appendix B's \
                coefficients: drag 1.5 in sway, 1.0 in heave, no added mass, linear damping or sway–roll coupling (each \
                given as 0). It rolls to about 10°, within the 17.6° where its small-angle restoring couple holds."
            .into(),
        waves: Waves { kind: WaveKind::Jonswap, significant_height: 3.0, peak_period: 9.0, ramp_time: 20.0, ..Waves::default() },
        solver: Solver { duration: 300.0, ..b.solver.clone() },
        buoy: Buoy { hydrodynamics: Hydrodynamics::Hull, ..b.buoy.clone() },
        current: Current { interaction: WaveCurrent::Doppler, ..b.current.clone() },
        ..b
    }
}

/// A section of `material` at nominal diameter `d` (m), `length` long with
/// `masses` lumped masses inside, structural damping 0.8 of critical.
fn section_of(material: Material, d: f64, length: f64, masses: usize) -> Section {
    let mut line = Line::default();
    material.properties(d).apply(&mut line);
    Section {
        length,
        masses,
        line_type: material.id().map(Into::into),
        nominal_diameter: material.id().map(|_| d),
        ..line.first_section()
    }
}

/// A line of `sections` (from the anchor) carrying `points`, anchored at
/// `anchor_x`, attached at `attach_x` on the buoy's axis 1 m below G.
fn composite_line(
    name: &str,
    anchor_x: f64,
    attach_x: f64,
    sections: &[Section],
    points: Vec<PointBody>,
) -> Line {
    Line {
        name: name.into(),
        attachment: [attach_x, -1.0],
        anchor: [anchor_x, 0.0],
        points,
        ..Line::default()
    }
    .with_sections(sections)
}

/// The report's buoy with the hull model in 50 m of water and a 3 m, 8 s
/// wave: the base of the composite presets.
fn composite_base(name: &str, notes: String, lines: Vec<Line>) -> Scenario {
    Scenario {
        version: FORMAT_VERSION,
        name: name.into(),
        notes,
        environment: Environment {
            seabed: Seabed {
                stiffness: 1.0e6,
                ..Seabed::default()
            },
            ..Environment::default()
        },
        waves: Waves {
            kind: WaveKind::Stokes2,
            height: 3.0,
            period: Some(8.0),
            ramp_time: 16.0,
            ..Waves::default()
        },
        current: Current::default(),
        buoy: Buoy {
            position: Pose {
                x: 0.0,
                z: None,
                theta: 0.0,
            },
            hydrodynamics: Hydrodynamics::Hull,
            drag_sway: 1.0,
            drag_heave: 1.5,
            ..Buoy::default()
        },
        lines,
        solver: Solver {
            duration: 120.0,
            ..Solver::default()
        },
    }
}

/// What the composite presets' notes say of the buoy and the sea.
const COMPOSITE_BUOY: &str = "The buoy is the report's (12 m × 6 m, 3.0e5 kg) with the wave's pressure on the hull and its \
     diffraction (buoy.hydrodynamics = \"hull\"), drag coefficients 1.0 in sway and 1.5 in heave, its added mass, added \
     inertia and damping estimated from the upright hull's radiation (left blank), in 50 m of still water under a \
     3 m, 8 s Stokes wave that grows over its first two periods; no current. The seabed is 1e6 N/m per \
     lumped mass (ten times the default), so that a clump sinks into it centimetres, not most of a metre. Line \
     properties are MoorPy's published coefficients for each material and nominal diameter \
     (src/scenario/line_types.rs), structural damping 0.8 of critical; the lines are anchored on the seabed and attached on the buoy's axis 1 m below G.";

/// Two chain–polyester–chain lines with a clump weight at each lower joint.
fn composite_clump() -> Scenario {
    let chain = Material::StudlessChain(Grade::R3);
    let sections = [
        section_of(chain, 0.076, 120.0, 11),
        section_of(Material::Polyester, 0.16, 60.0, 7),
        section_of(chain, 0.076, 20.0, 3),
    ];
    let clump = || {
        vec![PointBody {
            name: "clump".into(),
            at: 120.0,
            mass: 8000.0,
            volume: 1.02,
            cda: 1.2,
            ca: 1.0,
        }]
    };
    let notes = format!(
        "Two composite lines from anchors 180 m either side: 120 m of 76 mm studless chain (grade R3) on the seabed, 60 m \
         of 160 mm polyester rope in the water column, 20 m of the same chain up to the buoy; an 8 t steel clump \
         weight (1.02 m³, CdA 1.2 m², Ca 1) at each chain–rope joint rests on the seabed: before the buoy can pull a \
         line straight it must lift that line's clump. The polyester is linear (its quasi-static stiffness, 14 × its \
         breaking load): a real fibre rope stiffens with load. Each line breaks at the chain's minimum breaking load. {COMPOSITE_BUOY}"
    );
    let line = |name: &str, anchor_x: f64| Line {
        breaking_load: Some(chain.properties(0.076).breaking_load),
        ..composite_line(name, anchor_x, 0.0, &sections, clump())
    };
    composite_base(
        "composite-clump",
        notes,
        vec![line("west line", -180.0), line("east line", 180.0)],
    )
}

/// Two lazy-wave lines: chain, a section held up by buoyancy modules, chain.
fn lazy_wave() -> Scenario {
    let chain = Material::StudlessChain(Grade::R3);
    let sections = [
        section_of(chain, 0.076, 70.0, 13),
        section_of(chain, 0.076, 40.0, 7),
        section_of(chain, 0.076, 55.0, 10),
    ];
    // A buoyancy module every 5 m along the middle section, each 1.5 m³ of
    // syntactic foam (500 kg/m³ with its clamp): 7.7 kN net lift each.
    let floats: Vec<PointBody> = (0..9)
        .map(|k| PointBody {
            name: format!("float {}", k + 1),
            at: 70.0 + 5.0 * k as f64,
            mass: 750.0,
            volume: 1.5,
            cda: 1.5,
            ca: 0.5,
        })
        .collect();
    let notes = format!(
        "Two lazy-wave lines from anchors 120 m either side, all 76 mm studless chain (grade R3): 70 m on the seabed, \
         40 m carrying nine buoyancy modules (one each 5 m; 1.5 m³ and 750 kg each, CdA 1.5 m², Ca 0.5: 69 kN of net \
         lift against the section's 39 kN weight in water), 55 m up to the buoy. The modules hold their section up in \
         a hump and the chain above sags below it: as the buoy moves, the wave shape takes up the motion rather than \
         the chain's stretch. {COMPOSITE_BUOY}"
    );
    let line =
        |name: &str, anchor_x: f64| composite_line(name, anchor_x, 0.0, &sections, floats.clone());
    composite_base(
        "lazy-wave",
        notes,
        vec![line("west line", -120.0), line("east line", 120.0)],
    )
}
