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
    // Dormand–Prince cannot step it: refused before the run, with the mass
    // that would do.
    let explicit = massless.replace("rosenbrock", "dopri5");
    refused(
        &moorlab(&["run", "-", "--summary"], Some(&explicit)),
        "buoy.mass = 1e-10: so light a buoy heaves with a period of",
        "dopri5",
    );
    // compare with a run that diverges has no figures to compare: refused,
    // naming the file whose run failed.
    let dir = folder("compare");
    let (good, bad) = (dir.join("good.json"), dir.join("bad.json"));
    std::fs::write(&good, massless).unwrap();
    std::fs::write(&bad, DIVERGING).unwrap();
    let (g, b) = (good.to_str().unwrap(), bad.to_str().unwrap());
    for (x, y) in [(g, b), (b, g), (b, b)] {
        let out = moorlab(&["compare", x, y], None);
        refused(&out, &format!("{b}: the simulation diverged"), "compare");
        assert!(out.stdout.is_empty(), "compare printed figures");
    }
    std::fs::remove_dir_all(dir).unwrap();
    // A line 50 times stiffer than steel pulled 30 m: its linear spring
    // would carry 1.3e12 N, a stress no material holds. Refused, naming the
    // line and the stress; the offsets it can hold are still answered.
    let stiff =
        r#"{"lines":[{"diameter":1.1284,"modulus":1e13,"mass_per_length":2000,"masses":400}]}"#;
    refused(
        &moorlab(
            &[
                "restoring",
                "-",
                "--from",
                "-30",
                "--to",
                "30",
                "--steps",
                "3",
            ],
            Some(stiff),
        ),
        "no material holds more than 1e10 Pa",
        "restoring",
    );
    let out = moorlab(
        &[
            "restoring",
            "-",
            "--from",
            "-1",
            "--to",
            "1",
            "--steps",
            "3",
        ],
        Some(stiff),
    );
    assert!(out.status.success(), "{}", text(&out.stderr));
    // 16 lines of 250 masses: statics, which record nothing, answer; a run
    // of the same file is refused for what it would record.
    let line = r#"{"length":60,"masses":250}"#;
    let many = format!(r#"{{"lines":[{}]}}"#, vec![line; 16].join(","));
    let out = moorlab(&["static", "-"], Some(&many));
    assert!(out.status.success(), "{}", text(&out.stderr));
    refused(
        &moorlab(&["run", "-"], Some(&many)),
        "solver.output_interval = 0.1: with these lines it records",
        "a run of 16 × 250",
    );
    // A whole-number field swept in fractional steps: the values rounded,
    // and said; every case runs.
    let file = scenario_file("whole", 2.0);
    let out = moorlab(
        &[
            "sweep",
            file.to_str().unwrap(),
            "--param",
            "lines[0].masses",
            "--from",
            "10",
            "--to",
            "20",
            "--steps",
            "4",
        ],
        None,
    );
    assert!(out.status.success(), "{}", text(&out.stderr));
    assert!(
        text(&out.stderr).contains("takes whole numbers: the cases are 10, 13, 17, 20"),
        "{}",
        text(&out.stderr)
    );
    let table = text(&out.stdout);
    let firsts: Vec<&str> = table
        .lines()
        .skip(1)
        .map(|l| l.split(',').next().unwrap())
        .collect();
    assert_eq!(firsts, ["10", "13", "17", "20"]);
    assert!(
        table.lines().skip(1).all(|l| l.ends_with(",0,")),
        "no case failed: {table}"
    );
    std::fs::remove_file(file).unwrap();
    // A share link, as the page copies it, wherever a FILE is taken; a
    // garbled one is refused naming the link.
    let mut shared = moorlab::scenario::preset("report-test").unwrap();
    shared.solver.duration = 1.0;
    let link = format!(
        "http://localhost:8080/#s={}",
        moorlab::scenario::share::encode(&shared)
    );
    let out = moorlab(&["check", &link], None);
    assert!(out.status.success(), "{}", text(&out.stderr));
    let out = moorlab(&["run", &link, "--summary"], None);
    assert!(out.status.success(), "{}", text(&out.stderr));
    refused(
        &moorlab(&["static", "http://localhost:8080/#s=e30*"], None),
        "the share link \"http://localhost:8080/#s=e30*\": the link contains '*'",
        "a garbled link",
    );
    // Numbers far from 1 are written in exponent form, never as hundreds
    // of digits.
    assert_eq!(moorlab::scenario::number_text(1e300), "1e300");
    assert_eq!(moorlab::scenario::number_text(-5e-324), "-5e-324");
    assert_eq!(moorlab::scenario::number_text(0.25), "0.25");
    // A buoy that cannot float, a line that cannot reach: refused by physics.
    refused(
        &moorlab(&["static", "-"], Some(r#"{"buoy":{"mass":1e6}}"#)),
        "cannot float",
        "heavy buoy",
    );
}

/// A run that diverges at 5.45 of 60 s: its buoy drags a soft line 200 m,
/// beyond twice its length.
const DIVERGING: &str = r#"{"current":{"speed":0},"lines":[{"modulus":1e8}],"buoy":{"motion":{"kind":"prescribed","amplitude":[200,0,0],"period":60}},"solver":{"duration":60}}"#;

/// A fresh folder for one test's files.
fn folder(tag: &str) -> PathBuf {
    let dir = std::env::temp_dir().join(format!("moorlab-hostile-{tag}-{}", std::process::id()));
    let _ = std::fs::remove_dir_all(&dir);
    std::fs::create_dir_all(&dir).unwrap();
    dir
}

/// Runs `moorlab` with `args` and standard input from `stdin`.
fn moorlab_reading(args: &[&str], stdin: &Path) -> Output {
    Command::new(BIN)
        .args(args)
        .stdin(std::fs::File::open(stdin).unwrap())
        .output()
        .unwrap()
}

/// `--out` never replaces what is not a regular file, nor an input: a
/// character device and a FIFO are written as streams and stay what they
/// were; a symbolic link is followed to its target (and the user told), a
/// link to nowhere and a loop of links are refused; the scenario itself —
/// by its name, through a link, a hard link or standard input — is refused
/// and left as it was.
#[test]
fn an_output_that_is_a_device_a_fifo_a_link_or_an_input_is_never_replaced() {
    use std::os::unix::fs::FileTypeExt;
    let dir = folder("targets");
    let s = dir.join("s.json");
    std::fs::copy(scenario_file("targets", 2.0), &s).unwrap();
    let scenario = std::fs::read_to_string(&s).unwrap();
    let f = s.to_str().unwrap();
    let path = |name: &str| dir.join(name).to_str().unwrap().to_string();

    // A character device, made here (mknod needs root; said when skipped).
    let device = path("null");
    let made = Command::new("mknod")
        .args([&device, "c", "1", "3"])
        .status()
        .is_ok_and(|s| s.success());
    if made {
        let out = moorlab(&["run", f, "--out", &device], None);
        assert!(out.status.success(), "device: {}", text(&out.stderr));
        let kind = std::fs::symlink_metadata(&device).unwrap().file_type();
        assert!(kind.is_char_device(), "the device is still a device");
    } else {
        eprintln!("skipped the character device: mknod needs root");
    }

    // A FIFO, read by another thread: the CSV arrives through it.
    let fifo = path("fifo");
    assert!(Command::new("mkfifo")
        .arg(&fifo)
        .status()
        .unwrap()
        .success());
    let reader = {
        let fifo = fifo.clone();
        std::thread::spawn(move || std::fs::read_to_string(fifo).unwrap())
    };
    let out = moorlab(&["run", f, "--out", &fifo], None);
    assert!(out.status.success(), "fifo: {}", text(&out.stderr));
    let streamed = reader.join().unwrap();
    assert!(streamed.starts_with("t [s],"), "{}", &streamed[..40]);
    assert!(std::fs::symlink_metadata(&fifo)
        .unwrap()
        .file_type()
        .is_fifo());

    // A link to a file yet to be written: followed, the link kept.
    let link = path("link.csv");
    std::os::unix::fs::symlink("target.csv", &link).unwrap();
    let out = moorlab(&["run", f, "--out", &link], None);
    assert!(out.status.success(), "link: {}", text(&out.stderr));
    assert!(text(&out.stderr).contains("is a symbolic link: writing to its target"));
    assert!(std::fs::symlink_metadata(&link)
        .unwrap()
        .file_type()
        .is_symlink());
    assert!(std::fs::read_to_string(path("target.csv"))
        .unwrap()
        .starts_with("t [s],"));

    // Links into a missing folder, and a loop.
    let dangling = path("dangling");
    std::os::unix::fs::symlink("/no/such/folder/x.csv", &dangling).unwrap();
    let out = moorlab(&["run", f, "--out", &dangling], None);
    refused(
        &out,
        "cannot write /no/such/folder/x.csv",
        "a dangling link",
    );
    std::os::unix::fs::symlink("loop-b", path("loop-a")).unwrap();
    std::os::unix::fs::symlink("loop-a", path("loop-b")).unwrap();
    let out = moorlab(&["run", f, "--out", &path("loop-a")], None);
    refused(&out, "symbolic links in a chain", "a loop of links");

    // The input itself, four ways, for run and for sweep.
    std::os::unix::fs::symlink("s.json", path("s-link.json")).unwrap();
    std::fs::hard_link(&s, path("s-hard.json")).unwrap();
    let sweep = |out: &str| {
        vec![
            "sweep".to_string(),
            f.to_string(),
            "--param".into(),
            "lines[0].length".into(),
            "--from".into(),
            "58".into(),
            "--to".into(),
            "62".into(),
            "--steps".into(),
            "2".into(),
            "--out".into(),
            out.to_string(),
        ]
    };
    for target in [f.to_string(), path("s-link.json"), path("s-hard.json")] {
        let run = moorlab(&["run", f, "--out", &target], None);
        refused(&run, "writing it would destroy the input", &target);
        let args = sweep(&target);
        let args: Vec<&str> = args.iter().map(String::as_str).collect();
        refused(
            &moorlab(&args, None),
            "writing it would destroy the input",
            &target,
        );
    }
    let out = moorlab_reading(&["run", "-", "--out", f], &s);
    refused(&out, "is the file standard input reads", "standard input");
    assert_eq!(
        std::fs::read_to_string(&s).unwrap(),
        scenario,
        "the scenario is intact"
    );
    std::fs::remove_dir_all(dir).unwrap();
}

/// A directory as `--out` is refused before any work: before the run of a
/// scenario that would diverge, and before a sweep whose every case would
/// fail, each of which would otherwise answer with its own failure.
#[test]
fn an_output_that_is_a_directory_is_refused_before_the_work() {
    let dir = folder("directory");
    let d = dir.to_str().unwrap();
    let diverging = DIVERGING;
    let out = moorlab(&["run", "-", "--out", d], Some(diverging));
    refused(&out, "is a directory", "run");
    assert!(
        !text(&out.stderr).contains("diverged"),
        "{}",
        text(&out.stderr)
    );
    let sweep = [
        "sweep",
        "-",
        "--param",
        "lines[0].length",
        "--from",
        "60",
        "--to",
        "61",
        "--steps",
        "2",
        "--out",
        d,
    ];
    let out = moorlab(&sweep, Some(diverging));
    refused(&out, "is a directory", "sweep");
    assert!(
        !text(&out.stderr).contains("failed"),
        "{}",
        text(&out.stderr)
    );
    std::fs::remove_dir_all(dir).unwrap();
}

/// A run that fails writes nothing to `--out`: an existing file keeps its
/// content, a new one is not created, no temporary file stays; the message
/// says so.
#[test]
fn a_failed_run_leaves_the_output_as_it_was() {
    let dir = folder("failed");
    let diverging = DIVERGING;
    let old = dir.join("old.csv");
    std::fs::write(&old, "the previous run\n").unwrap();
    let new = dir.join("new.csv");
    for target in [&old, &new] {
        let t = target.to_str().unwrap();
        let out = moorlab(&["run", "-", "--out", t], Some(diverging));
        refused(&out, &format!("Nothing was written to {t}"), t);
        assert!(
            text(&out.stderr).contains("diverged"),
            "{}",
            text(&out.stderr)
        );
    }
    assert_eq!(std::fs::read_to_string(&old).unwrap(), "the previous run\n");
    let left: Vec<_> = std::fs::read_dir(&dir)
        .unwrap()
        .map(|e| e.unwrap().file_name())
        .collect();
    assert_eq!(left, [std::ffi::OsString::from("old.csv")]);
    std::fs::remove_dir_all(dir).unwrap();
}

/// SIGINT, SIGTERM and SIGHUP during a run to `--out`: the temporary file
/// is removed, no output appears, and the command dies of the signal (a
/// shell's status 128 + its number). The signal is sent once the temporary
/// file exists, that is, once the run is under way.
#[test]
fn a_signal_removes_the_temporary_file_and_ends_with_the_signal() {
    use std::os::unix::process::ExitStatusExt;
    let dir = folder("signals");
    let s = dir.join("long.json");
    let mut long = moorlab::scenario::preset("jonswap-sea").unwrap();
    long.solver.duration = 20_000.0;
    std::fs::write(&s, long.to_json()).unwrap();
    for (name, number) in [("INT", 2), ("TERM", 15), ("HUP", 1)] {
        let target = dir.join("out.csv");
        let mut child = Command::new(BIN)
            .args([
                "run",
                s.to_str().unwrap(),
                "--out",
                target.to_str().unwrap(),
            ])
            .stderr(Stdio::null())
            .spawn()
            .unwrap();
        let temporary = dir.join(format!(".out.csv.moorlab-{}.tmp", child.id()));
        let start = std::time::Instant::now();
        while !temporary.exists() {
            assert!(start.elapsed().as_secs() < 120, "no temporary file (hung?)");
            std::thread::sleep(std::time::Duration::from_millis(20));
        }
        let sent = Command::new("kill")
            .args([&format!("-{name}"), &child.id().to_string()])
            .status()
            .unwrap();
        assert!(sent.success());
        let status = child.wait().unwrap();
        assert_eq!(status.signal(), Some(number), "SIG{name}: {status:?}");
        let left: Vec<_> = std::fs::read_dir(&dir)
            .unwrap()
            .map(|e| e.unwrap().file_name())
            .collect();
        assert_eq!(left, [std::ffi::OsString::from("long.json")], "SIG{name}");
    }
    std::fs::remove_dir_all(dir).unwrap();
}
