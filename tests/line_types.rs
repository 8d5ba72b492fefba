//! Line types by material and size (src/scenario/line_types.rs) against a
//! peer's own: MoorPy 1.3's `helpers.getLineProps`, run here on the same
//! materials and nominal diameters (bench/.venv, scripts/moordyn-venv.sh).

use std::process::Command;

use moorlab::scenario::line_types::{Grade, Material};

/// The Python that has MoorPy: `MOORLAB_MOORDYN_PYTHON` or the
/// benchmark's venv.
fn moorpy_python() -> Option<std::path::PathBuf> {
    let python = std::env::var("MOORLAB_MOORDYN_PYTHON")
        .map(std::path::PathBuf::from)
        .unwrap_or_else(|_| {
            std::path::Path::new(env!("CARGO_MANIFEST_DIR")).join("bench/.venv/bin/python")
        });
    let found = Command::new(&python).args(["-c", "import moorpy"]).output();
    found.is_ok_and(|o| o.status.success()).then_some(python)
}

const SCRIPT: &str = r#"
import json, sys
from moorpy.helpers import getLineProps
out = []
for material, dmm in json.loads(sys.argv[1]):
    p = getLineProps(dmm, material, source="default")
    out.append({k: float(p[k]) for k in ["d_vol", "m", "EA", "MBL", "Cd", "CdAx", "Ca", "CaAx"]})
print(json.dumps(out))
"#;

#[test]
fn every_material_matches_moorpy_s_line_properties() {
    let Some(python) = moorpy_python() else {
        println!("MoorPy is not installed here (no MOORLAB_MOORDYN_PYTHON, no bench/.venv): this comparison did not run");
        return;
    };
    let materials = [
        ("chain", Material::StudlessChain(Grade::R4)),
        ("chain_studlink", Material::StudlinkChain(Grade::R4)),
        ("wire", Material::WireRope),
        ("polyester", Material::Polyester),
        ("nylon", Material::Nylon),
        ("hmpe", Material::Hmpe),
    ];
    let sizes = [16.0, 44.0, 76.0, 120.0, 180.0];
    let cases: Vec<(&str, f64)> = materials
        .iter()
        .flat_map(|(name, _)| sizes.iter().map(move |&d| (*name, d)))
        .collect();
    let out = Command::new(python)
        .args(["-c", SCRIPT, &serde_json::to_string(&cases).unwrap()])
        .output()
        .expect("python runs");
    assert!(
        out.status.success(),
        "{}",
        String::from_utf8_lossy(&out.stderr)
    );
    let theirs: Vec<serde_json::Value> = serde_json::from_slice(&out.stdout).unwrap();
    let ours = materials
        .iter()
        .flat_map(|(_, m)| sizes.iter().map(move |&d| m.properties(d * 1e-3)));
    let mut worst = 0.0f64;
    let mut chain_mbl = 0.0f64;
    for ((case, t), p) in cases.iter().zip(&theirs).zip(ours) {
        for (key, mine) in [
            ("d_vol", p.diameter),
            ("m", p.mass_per_length),
            ("EA", p.axial_stiffness),
            ("MBL", p.breaking_load),
            ("Cd", p.cdn),
            ("CdAx", p.cdt),
            ("Ca", p.can),
            ("CaAx", p.cat),
        ] {
            let peer = t[key].as_f64().unwrap();
            let err = (mine - peer).abs() / peer.abs().max(1e-12);
            // A chain's breaking load is DNV-OS-E302's formula, which
            // MoorPy's cubic rounds.
            // Wire's normal added mass is unpublished (MoorPy: 0); Moorlab
            // takes a cylinder's, 1.
            if key == "Ca" && case.0 == "wire" {
                assert_eq!((mine, peer), (1.0, 0.0));
                continue;
            }
            if key == "MBL" && case.0.starts_with("chain") {
                assert!(err < 1e-2, "{case:?} MBL: Moorlab {mine}, MoorPy {peer}");
                chain_mbl = chain_mbl.max(err);
                continue;
            }
            worst = worst.max(if peer == 0.0 { mine.abs() } else { err });
            assert!(
                if peer == 0.0 { mine == 0.0 } else { err < 1e-9 },
                "{case:?} {key}: Moorlab {mine}, MoorPy {peer}"
            );
        }
    }
    println!(
        "{} line types: worst relative difference from MoorPy {worst:.1e}; chains' breaking load (DNV's formula) {:.2}%",
        cases.len(),
        chain_mbl * 100.0
    );
}
