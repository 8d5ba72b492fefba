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

/// A file names a line's and a section's type and size; the fields it
/// leaves out are the type's, the ones it gives override them one by one,
/// and EA stays the type's when only the diameter is overridden.
#[test]
fn a_file_names_line_types_and_overrides_them_field_by_field() {
    let text = r#"{"lines": [{"line_type": "studless_chain_r3", "nominal_diameter": 0.076, "length": 40,
        "sections": [{"line_type": "polyester", "nominal_diameter": 0.16, "length": 60, "masses": 7, "cdn": 1.6, "diameter": 0.15}]}]}"#;
    let s = moorlab::check::from_json(text).unwrap();
    let chain = Material::StudlessChain(Grade::R3).properties(0.076);
    let rope = Material::Polyester.properties(0.16);
    let line = &s.lines[0];
    assert_eq!(
        (
            line.diameter,
            line.mass_per_length,
            line.cdn,
            line.breaking_load
        ),
        (chain.diameter, chain.mass_per_length, chain.cdn, None),
        "a composite line's one breaking load is left to the file"
    );
    assert!((line.axial_stiffness() / chain.axial_stiffness - 1.0).abs() < 1e-12);
    let section = &line.sections[0];
    assert_eq!(
        (
            section.diameter,
            section.cdn,
            section.mass_per_length,
            section.cdt
        ),
        (0.15, 1.6, rope.mass_per_length, rope.cdt)
    );
    assert!(
        (section.axial_stiffness() / rope.axial_stiffness - 1.0).abs() < 1e-12,
        "EA is the rope's over the diameter given"
    );

    // Written back, the fields that are the type's are left out, the
    // overrides kept; read again, it is the same scenario.
    let written = s.to_json();
    let v: serde_json::Value = serde_json::from_str(&written).unwrap();
    let keys = |o: &serde_json::Value| o.as_object().unwrap().keys().cloned().collect::<Vec<_>>();
    let written_section = keys(&v["lines"][0]["sections"][0]);
    for gone in ["mass_per_length", "modulus", "cdt", "can", "cat"] {
        assert!(
            !written_section.contains(&gone.to_string()),
            "{gone}: {written}"
        );
    }
    for kept in ["diameter", "cdn", "length", "masses", "line_type"] {
        assert!(
            written_section.contains(&kept.to_string()),
            "{kept}: {written}"
        );
    }
    assert!(!keys(&v["lines"][0]).contains(&"mass_per_length".to_string()));
    assert_eq!(moorlab::check::from_json(&written).unwrap(), s);

    // A larger chain, changed in the written file, is read as that chain.
    let bigger = written.replacen("0.076", "0.1", 1);
    let s = moorlab::check::from_json(&bigger).unwrap();
    let p = Material::StudlessChain(Grade::R3).properties(0.1);
    assert_eq!(s.lines[0].mass_per_length, p.mass_per_length);
}

/// A one-section line takes its type's breaking load unless the file gives
/// one (null: unbreakable); every preset made of line types is written
/// without their fields and read back whole.
#[test]
fn a_one_section_line_breaks_at_its_type_s_load_and_presets_round_trip() {
    let typed = r#"{"lines": [{"line_type": "nylon", "nominal_diameter": 0.12}]}"#;
    let s = moorlab::check::from_json(typed).unwrap();
    let nylon = Material::Nylon.properties(0.12);
    assert_eq!(s.lines[0].breaking_load, Some(nylon.breaking_load));
    let unbreakable =
        r#"{"lines": [{"line_type": "nylon", "nominal_diameter": 0.12, "breaking_load": null}]}"#;
    assert_eq!(
        moorlab::check::from_json(unbreakable).unwrap().lines[0].breaking_load,
        None
    );
    let mut typed_presets = 0;
    for name in moorlab::scenario::preset_names() {
        let s = moorlab::scenario::preset(name).unwrap();
        let written = s.to_json();
        assert_eq!(moorlab::check::from_json(&written).unwrap(), s, "{name}");
        if written.contains("\"line_type\": \"") {
            typed_presets += 1;
            assert_eq!(
                written.matches("\"mass_per_length\"").count(),
                0,
                "{name}: {written}"
            );
        }
    }
    assert!(typed_presets >= 2, "{typed_presets} presets of line types");
}

/// A line type that is not one, a size outside the fitted range, a type
/// without its size and a size without a type are each refused by path.
#[test]
fn a_wrong_line_type_is_refused_naming_the_field() {
    for (text, expected) in [
        (
            r#"{"lines": [{}, {"sections": [{}, {"line_type": "hemp", "nominal_diameter": 0.1}]}]}"#,
            "lines[1].sections[1].line_type: \"hemp\" is not a line type (one of studless_chain_r3,",
        ),
        (
            r#"{"lines": [{"line_type": "polyester", "nominal_diameter": 0.5}]}"#,
            "lines[0].nominal_diameter: nominal diameter 0.5 m: the line types hold from 0.016 m to 0.25 m",
        ),
        (
            r#"{"lines": [{"line_type": "polyester"}]}"#,
            "lines[0].nominal_diameter: line_type \"polyester\" needs the nominal diameter it is ordered by (m)",
        ),
        (
            r#"{"lines": [{"nominal_diameter": 0.1}]}"#,
            "lines[0].nominal_diameter: given without a line_type",
        ),
        (
            r#"{"lines": [{"line_type": 3, "nominal_diameter": 0.1}]}"#,
            "lines[0].line_type: invalid type: the number",
        ),
    ] {
        let e = moorlab::check::from_json(text).unwrap_err().to_string();
        assert!(e.contains(expected), "{text}: {e}");
    }
}
