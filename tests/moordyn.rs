//! MoorDyn v2 interoperability: export then import gives the scenario
//! back; what is out of scope is refused with the file's line number; and,
//! where MoorDyn itself is installed (`pip install moordyn`; the test
//! command makes a venv with it), MoorDyn reads the exported file and finds
//! the same static fairlead tension within 1%.

use moorlab::moordyn::{export, import};
use moorlab::report::static_report;
use moorlab::scenario::preset;

fn still(name: &str) -> moorlab::Scenario {
    let mut s = preset(name).unwrap();
    s.current.speed = 0.0;
    s.waves = Default::default();
    s
}

#[test]
fn export_then_import_gives_the_mooring_back() {
    for name in ["report-test", "report-appendix-b", "slack-chain"] {
        let s = still(name);
        let pose = [s.buoy.position.x + 1.5, 40.0];
        let text = export(&s, [pose[0], pose[1], 0.0]);
        let (back, warnings) = import(&text, &s, pose).unwrap();
        assert!(warnings.iter().all(|w| w.contains("dtm") || w.contains("tmaxic")), "{warnings:?}");
        assert_eq!(back.lines.len(), s.lines.len());
        let close = |a: f64, b: f64| (a - b).abs() <= 1e-9 * (1.0 + a.abs().max(b.abs()));
        for (a, b) in s.lines.iter().zip(&back.lines) {
            assert!(close(a.length, b.length) && close(a.diameter, b.diameter) && close(a.mass_per_length, b.mass_per_length) && close(a.modulus, b.modulus), "{name}");
            assert!(a.masses == b.masses && a.damping.kind == b.damping.kind && close(a.damping.value, b.damping.value), "{name}");
            assert!(close(a.cdn, b.cdn) && close(a.cdt, b.cdt) && close(a.can, b.can) && close(a.cat, b.cat), "{name}");
            for k in 0..2 {
                assert!(close(a.anchor[k], b.anchor[k]) && close(a.attachment[k], b.attachment[k]), "{name}: {:?} {:?}", (a.anchor, a.attachment), (b.anchor, b.attachment));
            }
        }
        let e = &s.environment;
        assert!(close(back.environment.depth, e.depth) && close(back.environment.seabed.stiffness, e.seabed.stiffness), "{name}");
    }
}

#[test]
fn what_moorlab_cannot_model_is_refused_with_its_line_number() {
    let s = still("report-test");
    let text = export(&s, [10.0, 50.0, 0.0]);
    let replace = |from: &str, to: &str| text.replacen(from, to, 1);
    let row = |needle: &str| text.lines().position(|l| l.contains(needle)).unwrap() + 1;
    let cases = [
        (replace("2  Coupled  ", "2  Free  "), format!("line {}: point 2 is \"free\"", row("2  Coupled"))),
        (replace("1  Fixed  0  0.0", "1  Fixed  0  5.0"), format!("line {}: point 1 has Y = 5 m: Moorlab is two-dimensional", row("1  Fixed"))),
        (replace("1  type1  1  2", "1  chain  1  2"), format!("line {}: line 1 has type \"chain\"", row("1  type1  1  2"))),
        (replace("1  type1  1  2  60  11", "1  type1  1  1  60  11"), format!("line {}: a line must join one fixed point", row("1  type1  1  2"))),
        (replace("---------------------- POINTS", "---------------------- BODIES ----\n---------------------- POINTS"), "section \"BODIES\" is out of Moorlab's scope".to_string()),
        (replace("150  78539816", "heavy  78539816"), "Mass/m \"heavy\" is not a number".to_string()),
    ];
    for (bad, want) in cases {
        let e = import(&bad, &s, [10.0, 50.0]).unwrap_err().to_string();
        assert!(e.contains(&want), "{e}\n  wanted: {want}");
    }
    assert!(import("just text", &s, [0.0, 0.0]).unwrap_err().to_string().contains("no LINES section"));
}

/// The Python that has MoorDyn: `MOORLAB_MOORDYN_PYTHON`, or the benchmark's venv.
fn moordyn_python() -> Option<std::path::PathBuf> {
    if let Ok(p) = std::env::var("MOORLAB_MOORDYN_PYTHON") {
        return Some(p.into());
    }
    let venv = std::path::Path::new(env!("CARGO_MANIFEST_DIR")).join("bench/.venv/bin/python");
    venv.exists().then_some(venv)
}

#[test]
fn moordyn_reads_the_exported_file_and_finds_the_same_static_tension() {
    let Some(python) = moordyn_python() else {
        println!("MoorDyn is not installed here (no MOORLAB_MOORDYN_PYTHON, no bench/.venv): this comparison did not run");
        return;
    };
    let script = std::path::Path::new(env!("CARGO_MANIFEST_DIR")).join("tests/data/moordyn_static.py");
    let dir = std::env::temp_dir().join(format!("moorlab-moordyn-{}", std::process::id()));
    std::fs::create_dir_all(&dir).unwrap();
    for name in ["report-test", "report-appendix-b"] {
        let mut s = still(name);
        if name == "report-appendix-b" {
            // In still water the 60 m lines are longer than the L-shaped
            // path (span + height) to their anchor 20 m away, where
            // MoorDyn 2.7's catenary start fails and its relaxation stalls
            // at a slack line; at 58 m both touch down normally.
            s.lines.iter_mut().for_each(|l| l.length = 58.0);
        }
        // In still water nothing holds these buoys off their anchors: free,
        // they drift until the lines hang slack (H = 0), where MoorDyn's
        // catenary start gives no answer. Hold each where the current
        // holds it, so that both programs solve the same taut geometry.
        let pose = static_report(&preset(name).unwrap()).unwrap().body;
        s.buoy.motion.kind = moorlab::scenario::MotionKind::Prescribed;
        s.buoy.motion.amplitude = [0.0; 3];
        s.buoy.position = moorlab::scenario::Pose { x: pose.x, z: Some(pose.z), theta: pose.theta };
        let r = static_report(&s).unwrap();
        let file = dir.join(format!("{name}.dat"));
        std::fs::write(&file, export(&s, [r.body.x, r.body.z, r.body.theta])).unwrap();
        // Each line's coupled point where its fairlead is, in MoorDyn's z.
        let coords = r.lines.iter().flat_map(|l| [l.nodes[0][0].to_string(), (l.nodes[0][1] - s.environment.depth).to_string()]);
        let out = std::process::Command::new(&python).arg(&script).arg(&file).args(coords).output().unwrap();
        assert!(out.status.success(), "{name}: MoorDyn failed: {}", String::from_utf8_lossy(&out.stderr));
        let tensions: Vec<f64> = String::from_utf8_lossy(&out.stdout).split_whitespace().map(|v| v.parse().unwrap()).collect();
        for (i, (md, line)) in tensions.iter().zip(&r.lines).enumerate() {
            let e = (md - line.top_tension) / line.top_tension;
            println!("{name} line {}: MoorDyn fairlead tension {md:.1} N, Moorlab top tension {:.1} N ({:+.3}%)", i + 1, line.top_tension, 100.0 * e);
            assert!(e.abs() < 0.01, "{name} line {}: {md} vs {}", i + 1, line.top_tension);
        }
    }
    std::fs::remove_dir_all(dir).unwrap();
}
