//! Hostile use of the command line, as a new user (or a script gone wrong)
//! will try it: every command's output to a full device, to a reader that
//! goes away, with standard error closed, to a disk that fills; JSON that is
//! not the format (arrays for objects, wrong types, a byte-order mark,
//! underflow, overflow); bad arguments to every command; runs that leave
//! physics. Each asserts the exit status and the message: 1 and a message
//! naming the problem (quiet for a closed pipe), or 0 and the right answer;
//! never a panic (101), never a NaN or null in an output.

mod common;

use std::io::Read;
use std::path::{Path, PathBuf};
use std::process::{Command, Output, Stdio};

use common::cli::{moorlab, text};

const BIN: &str = env!("CARGO_BIN_EXE_moorlab");

/// A scenario file of the report's test problem, shortened to `duration` s.
fn scenario_file(tag: &str, duration: f64) -> PathBuf {
    let mut s = moorlab::scenario::preset("report-test").unwrap();
    s.solver.duration = duration;
    let path =
        std::env::temp_dir().join(format!("moorlab-hostile-{tag}-{}.json", std::process::id()));
    std::fs::write(&path, s.to_json()).unwrap();
    path
}

/// Exit status 1, a message containing `want`, and no panic.
fn refused(out: &Output, want: &str, case: &str) {
    let err = text(&out.stderr);
    assert_eq!(
        out.status.code(),
        Some(1),
        "{case}: exit status; stderr: {err}"
    );
    assert!(err.contains(want), "{case}: wanted {want:?} in: {err}");
    assert!(!err.contains("panicked"), "{case}: {err}");
}

/// Every command that prints, with the arguments that make it print.
fn printing_commands(file: &Path, moordyn: &Path) -> Vec<Vec<String>> {
    let f = file.to_str().unwrap().to_string();
    let m = moordyn.to_str().unwrap().to_string();
    let words = |w: &[&str]| w.iter().map(|s| s.to_string()).collect::<Vec<_>>();
    vec![
        words(&["presets"]),
        words(&["preset", "slack-chain"]),
        words(&["help"]),
        words(&["check", &f]),
        words(&["static", &f]),
        words(&["export", &f]),
        words(&["run", &f]),
        words(&["run", &f, "--summary"]),
        words(&[
            "sweep",
            &f,
            "--param",
            "lines[0].length",
            "--from",
            "58",
            "--to",
            "62",
            "--steps",
            "2",
        ]),
        words(&["compare", &f, &f]),
        words(&["import", &m]),
        words(&["restoring", &f, "--from", "-2", "--to", "2", "--steps", "3"]),
        words(&["excursion", &f, "--steps", "3"]),
    ]
}

fn moordyn_file() -> PathBuf {
    Path::new(env!("CARGO_MANIFEST_DIR")).join("tests/data/moordyn/WD0050_Chain.txt")
}

#[test]
fn every_command_on_a_full_device_a_closed_pipe_or_a_closed_stderr_exits_1() {
    let file = scenario_file("io", 5.0);
    for args in printing_commands(&file, &moordyn_file()) {
        let case = args.join(" ");
        // Standard output on /dev/full: a message, exit 1.
        let out = Command::new(BIN)
            .args(&args)
            .stdout(std::fs::File::create("/dev/full").unwrap())
            .stderr(Stdio::piped())
            .output()
            .unwrap();
        refused(
            &out,
            "cannot write to standard output: No space left on device",
            &case,
        );
        // A reader that takes one byte and goes away: quiet, exit 1 (or 0
        // if everything fitted the pipe before it closed).
        let mut child = Command::new(BIN)
            .args(&args)
            .stdout(Stdio::piped())
            .stderr(Stdio::piped())
            .spawn()
            .unwrap();
        let mut one = [0u8; 1];
        child.stdout.as_mut().unwrap().read_exact(&mut one).unwrap();
        drop(child.stdout.take());
        let out = child.wait_with_output().unwrap();
        assert!(
            matches!(out.status.code(), Some(0 | 1)),
            "{case}: {:?}",
            out.status
        );
        let err = text(&out.stderr);
        assert!(
            !err.contains("panicked") && !err.contains("Broken pipe"),
            "{case}: {err}"
        );
        // Standard error closed too, on the full device: still exit 1.
        let out = Command::new("sh")
            .arg("-c")
            .arg(r#"exec "$0" "$@" >/dev/full 2>&-"#)
            .arg(BIN)
            .args(&args)
            .output()
            .unwrap();
        assert_eq!(out.status.code(), Some(1), "{case} with stderr closed");
    }
    // An error path with standard error closed: exit 1, not a panic.
    let out = Command::new("sh")
        .arg("-c")
        .arg(r#"exec "$0" check /no/such/file 2>&-"#)
        .arg(BIN)
        .output()
        .unwrap();
    assert_eq!(out.status.code(), Some(1));
    std::fs::remove_file(file).unwrap();
}

/// A disk that fills during the write (a file-size limit of 16 KiB, with
/// SIGXFSZ ignored so that the write fails as on a full disk): a message,
/// exit 1, and neither the target nor a temporary file left behind.
#[test]
fn a_disk_that_fills_leaves_no_partial_file() {
    let file = scenario_file("disk", 20.0);
    let dir = std::env::temp_dir().join(format!("moorlab-hostile-disk-{}", std::process::id()));
    std::fs::create_dir_all(&dir).unwrap();
    let target = dir.join("out.csv");
    let f = file.to_str().unwrap();
    let t = target.to_str().unwrap();
    for args in [
        vec!["run", f, "--out", t],
        vec![
            "sweep",
            f,
            "--param",
            "lines[0].length",
            "--from",
            "50",
            "--to",
            "70",
            "--steps",
            "200",
            "--out",
            t,
        ],
    ] {
        let out = Command::new("sh")
            .arg("-c")
            .arg(r#"trap '' XFSZ; ulimit -f 32; exec "$0" "$@""#)
            .arg(BIN)
            .args(&args)
            .output()
            .unwrap();
        refused(
            &out,
            &format!("cannot write {t}: File too large"),
            &args.join(" "),
        );
        let left: Vec<_> = std::fs::read_dir(&dir)
            .unwrap()
            .map(|e| e.unwrap().file_name())
            .collect();
        assert!(left.is_empty(), "{}: left {left:?}", args.join(" "));
    }
    std::fs::remove_dir_all(dir).unwrap();
    std::fs::remove_file(file).unwrap();
}

#[test]
fn json_that_is_not_the_format_is_refused_by_field() {
    let cases = [
        ("[]", "the scenario: expected an object"),
        (r#"{"buoy":[0.5,0.5,100]}"#, "buoy: expected an object"),
        (
            r#"{"lines":[["L",[0,0],[0,0],{},61]]}"#,
            "lines[0]: expected an object",
        ),
        (
            r#"{"lines":[{"damping":[1,2]}]}"#,
            "lines[0].damping: expected an object",
        ),
        (
            r#"{"lines":[{"length":"x"}]}"#,
            "lines[0].length: invalid type: string \"x\", expected a number",
        ),
        (
            r#"{"buoy":{"mass":null}}"#,
            "buoy.mass: invalid type: null, expected a number",
        ),
        (
            r#"{"solver":{"duration":1e400}}"#,
            "solver.duration: number out of range",
        ),
        (
            r#"{"lines":[{"masses":-3}]}"#,
            "lines[0].masses: invalid value: integer `-3`",
        ),
        (
            r#"{"buoy":{"mass":5e-324}}"#,
            "buoy.mass = 5e-324: must be >= 1e-100 kg",
        ),
        (
            r#"{"buoy":{"inertia":5e-324}}"#,
            "buoy.inertia = 5e-324: must be >= 1e-100 kg·m²",
        ),
        (
            r#"{"lines":[{"length":1e-300}]}"#,
            "lines[0].length = 1e-300: must be >= 0.001 m",
        ),
        (
            r#"{"environment":{"depth":1e308}}"#,
            "environment.depth = 1e308",
        ),
        (
            r#"{"buoy":{"added_mass":[[0,0],[-1e10,0]]}}"#,
            "buoy.added_mass[1][0] = -10000000000: must equal buoy.added_mass[0][1] = 0 kg: the added-mass matrix is symmetric",
        ),
        (
            r#"{"buoy":{"added_mass":[[-1e10,0],[0,0]]}}"#,
            "must be positive definite",
        ),
        (
            r#"{"waves":{"kind":"tsunami"}}"#,
            "waves.kind: unknown variant `tsunami`",
        ),
        (
            r#"{"lines":[{"colour":"red"}]}"#,
            "lines[0].colour: unknown field `colour`, expected one of `name`",
        ),
        ("", "the file is empty"),
        ("{", "EOF while parsing"),
        ("\u{feff}[]", "the scenario: expected an object"),
        (
            r#"{"buoy":{"mass":1e-200}}"#,
            "buoy.mass = 1e-200: must be >= 1e-100 kg",
        ),
    ];
    for (json, want) in cases {
        refused(&moorlab(&["check", "-"], Some(json)), want, json);
    }
    // A tiny mass is not blamed on added mass; a byte-order mark is skipped.
    let out = moorlab(&["check", "-"], Some(r#"{"buoy":{"mass":1e-200}}"#));
    assert!(
        !text(&out.stderr).contains("added_mass"),
        "{}",
        text(&out.stderr)
    );
    let out = moorlab(&["check", "-"], Some("\u{feff}{}"));
    assert!(out.status.success(), "{}", text(&out.stderr));
}

#[test]
fn bad_arguments_to_every_command_are_named() {
    let file = scenario_file("args", 5.0);
    let f = file.to_str().unwrap();
    let m = moordyn_file();
    let m = m.to_str().unwrap();
    let sweep = [
        "sweep",
        f,
        "--param",
        "lines[0].length",
        "--from",
        "55",
        "--to",
        "60",
        "--steps",
        "2",
    ];
    let with = |base: &[&str], extra: &[&str]| {
        base.iter()
            .chain(extra)
            .map(|s| s.to_string())
            .collect::<Vec<String>>()
    };
    let owned = |w: &[&str]| w.iter().map(|s| s.to_string()).collect::<Vec<String>>();
    let cases: Vec<(Vec<String>, &str)> = vec![
        (owned(&["frobnicate"]), "unknown command \"frobnicate\""),
        (
            owned(&["presets", "--all"]),
            "unknown option \"--all\": presets takes no options",
        ),
        (owned(&["preset"]), "preset needs a NAME"),
        (owned(&["preset", "nope"]), "no preset named \"nope\""),
        (owned(&["check"]), "check needs a scenario FILE"),
        (owned(&["check", f, f]), "unexpected argument"),
        (
            owned(&["static", f, "--quiet"]),
            "unknown option \"--quiet\": static takes no options",
        ),
        (
            owned(&["export", "/no/such/file"]),
            "cannot read /no/such/file",
        ),
        (owned(&["run", f, "--out"]), "--out needs a value"),
        (
            owned(&["run", f, "--summary", "--summary"]),
            "--summary is given twice",
        ),
        (
            owned(&["run", f, "--output", "x.csv"]),
            "unknown option \"--output\"",
        ),
        (
            with(&sweep[..], &["--thread", "4"]),
            "unknown option \"--thread\"",
        ),
        (
            with(&sweep[..], &["--steps", "3"]),
            "--steps is given twice",
        ),
        (owned(&["run", f, "extra"]), "unexpected argument \"extra\""),
        (
            with(&sweep[..], &["--threads", "0"]),
            "--threads \"0\": a whole number from 1 to",
        ),
        (
            with(&sweep[..], &["--threads", "200"]),
            "--threads \"200\": a whole number from 1 to",
        ),
        (
            with(&sweep[..], &["--after", "nan"]),
            "--after \"nan\" is not a finite number",
        ),
        (
            with(&sweep[..], &["--after", "10"]),
            "after = 10: must be from 0 to less than the duration, 5 s",
        ),
        (
            owned(&[
                "sweep",
                f,
                "--param",
                "lines[0].length",
                "--from",
                "55",
                "--to",
                "60",
                "--steps",
                "0",
            ]),
            "steps",
        ),
        (
            owned(&[
                "sweep",
                f,
                "--param",
                "lines[0].length",
                "--from",
                "-1e308",
                "--to",
                "1e308",
                "--steps",
                "3",
            ]),
            "a finite distance apart",
        ),
        (
            owned(&[
                "sweep",
                f,
                "--param",
                "buoy.colour",
                "--from",
                "1",
                "--to",
                "2",
                "--steps",
                "2",
            ]),
            "buoy.colour",
        ),
        (
            owned(&[
                "sweep",
                f,
                "--param",
                "lines[0].length",
                "--from",
                "-5",
                "--to",
                "-1",
                "--steps",
                "2",
            ]),
            "every one of the 2 cases failed",
        ),
        (owned(&["compare", f]), "compare needs two scenario FILEs"),
        (
            owned(&["compare", f, f, "--after", "1e6"]),
            "--after 1000000: must be from 0 to less than",
        ),
        (
            owned(&["compare", f, f, "--after", "-1"]),
            "--after -1: must be from 0",
        ),
        (owned(&["import", m, "--onto"]), "--onto needs a value"),
        (owned(&["import", f]), ""),
        (
            owned(&[
                "restoring",
                f,
                "--from",
                "-1e4",
                "--to",
                "1e4",
                "--steps",
                "3",
            ]),
            "at offset -10000.000 m",
        ),
        (
            owned(&["restoring", f, "--from", "inf", "--to", "1", "--steps", "3"]),
            "--from \"inf\" is not a finite number",
        ),
        (
            owned(&["restoring", f, "--from", "-1", "--to", "1", "--steps", "1"]),
            "steps = 1",
        ),
        (
            owned(&["excursion", f, "--line", "0"]),
            "--line counts from 1",
        ),
        (
            owned(&["excursion", f, "--line", "7"]),
            "line 7 does not exist",
        ),
        (
            owned(&["excursion", f, "--steps", "x"]),
            "--steps \"x\" is not a whole number",
        ),
    ];
    for (args, want) in cases {
        let out = Command::new(BIN).args(&args).output().unwrap();
        refused(&out, want, &args.join(" "));
    }
    std::fs::remove_file(file).unwrap();
}

/// Runs that cannot give a physical answer stop with the physical reason;
/// those that can give the right one. No output ever holds NaN, inf or null.
#[test]
fn runs_at_the_edge_of_physics_answer_right_or_stop_with_the_reason() {
    let massless = r#"{"buoy":{"mass":1e-10},"solver":{"integrator":"rosenbrock","rtol":1e-4,"atol":1e-4,"duration":20}}"#;
    let out = moorlab(&["run", "-", "--summary"], Some(massless));
    assert!(out.status.success(), "{}", text(&out.stderr));
    let summary: serde_json::Value = serde_json::from_slice(&out.stdout).unwrap();
    let top = &summary["line1_top_tension [N]"];
    let (lo, hi) = (top["min"].as_f64().unwrap(), top["max"].as_f64().unwrap());
    assert!(
        hi - lo < 1e-3 * hi,
        "a buoy at rest pulls steadily: {lo}..{hi} N"
    );
    for (name, stats) in summary.as_object().unwrap() {
        if let Some(stats) = stats.as_object().filter(|o| o.contains_key("max")) {
            assert!(
                stats
                    .values()
                    .all(|v| v.as_f64().is_some_and(f64::is_finite)),
                "{name}: {stats:?}"
            );
        }
    }
    let max = summary["lines"][0]["max_tension"].as_f64();
    assert!(
        max.is_some_and(|m| (m - hi).abs() < 1.0),
        "max_tension {max:?}"
    );
    let out = moorlab(&["run", "-"], Some(massless));
    let csv = text(&out.stdout);
    assert!(
        !csv.contains("NaN") && !csv.contains("inf") && csv.lines().count() > 100,
        "a finite CSV"
    );
    // With Dormand–Prince the same input stops, and says why.
    let explicit = massless.replace("rosenbrock", "dopri5");
    refused(
        &moorlab(&["run", "-", "--summary"], Some(&explicit)),
        "the simulation diverged",
        "dopri5",
    );
    // A buoy that cannot float, a line that cannot reach: refused by physics.
    refused(
        &moorlab(&["static", "-"], Some(r#"{"buoy":{"mass":1e6}}"#)),
        "cannot float",
        "heavy buoy",
    );
}
