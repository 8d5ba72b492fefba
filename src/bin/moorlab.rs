//! The `moorlab` command line: presets, validation, statics and batch runs.
//! Every error is a message on stderr and a non-zero exit, never a panic.
//! Every write goes through [`out`] (standard output), [`note`] (standard
//! error) or an [`AtomicFile`]: a failed write is exit status 1, quietly for
//! a closed pipe (as `moorlab presets | head -1` needs), with a message
//! otherwise; an output file appears whole or not at all.

use std::fmt::Display;
use std::io::{Read, Write};
use std::path::{Path, PathBuf};
use std::process::ExitCode;
use std::time::Instant;

use moorlab::report::static_report;
use moorlab::scenario::{preset, preset_names, ScenarioError};
use moorlab::{Scenario, Simulation};

const USAGE: &str = "\
moorlab — coupled buoy and mooring-line dynamics (NRC TR-2012-04)

usage:
  moorlab presets                          list the preset names
  moorlab preset NAME                      print a preset's scenario JSON
  moorlab check FILE                       validate a scenario (exit 1 with every problem)
  moorlab static FILE                      static equilibrium as JSON
  moorlab run FILE [--out CSV] [--summary] simulate; CSV to stdout or CSV,
                                           --summary: JSON statistics to stdout
  moorlab sweep FILE --param PATH --from A --to B --steps N [--after T] [--out CSV] [--threads K]
                                           run N cases with PATH (e.g. lines[0].length,
                                           lines[*].length, waves.height) from A to B,
                                           on all cores; figures over t >= T (default 0);
                                           a CSV table to stdout or CSV
  moorlab compare A B [--after T]          run both; their figures and B − A as JSON
  moorlab export FILE                      the mooring as a MoorDyn v2 input file, the
                                           coupled points at the static equilibrium
  moorlab import MOORDYN [--onto FILE]     a MoorDyn v2 file (lines in the plane y = 0)
                                           read onto FILE (default report-test) as JSON
  moorlab restoring FILE --from A --to B --steps N
                                           mooring force on the buoy against its offset
                                           from equilibrium (static), as CSV
  moorlab excursion FILE [--line I] [--steps N]
                                           line I's (1-based) load-excursion curve:
                                           Appendix A's closed form and the lumped
                                           line's statics, as CSV
FILE may be - for standard input.";

/// Why a command failed.
enum Failure {
    /// A message for standard error.
    Message(String),
    /// Standard output was closed by its reader: stop, quietly.
    ClosedPipe,
}

impl From<String> for Failure {
    fn from(message: String) -> Self {
        Failure::Message(message)
    }
}

impl From<&str> for Failure {
    fn from(message: &str) -> Self {
        Failure::Message(message.to_string())
    }
}

/// A failed write to `what`.
fn write_failure(what: &str, e: std::io::Error) -> Failure {
    if e.kind() == std::io::ErrorKind::BrokenPipe {
        Failure::ClosedPipe
    } else {
        Failure::Message(format!("cannot write {what}: {e}"))
    }
}

/// A failed CSV write to `what`.
fn csv_failure(what: &str, e: csv::Error) -> Failure {
    match e.into_kind() {
        csv::ErrorKind::Io(e) => write_failure(what, e),
        other => Failure::Message(format!("cannot write {what}: {other:?}")),
    }
}

/// Writes `text` and a newline to standard output.
fn out(text: impl Display) -> Result<(), Failure> {
    let mut stdout = std::io::stdout().lock();
    writeln!(stdout, "{text}")
        .and_then(|()| stdout.flush())
        .map_err(|e| write_failure("to standard output", e))
}

/// Writes a line to standard error; if even that fails there is no one to
/// tell, and the exit status says the rest.
fn note(text: impl Display) {
    let _ = writeln!(std::io::stderr(), "{text}");
}

/// An output file written under a temporary name beside its target and
/// renamed onto it once complete: a full disk or a failed run never leaves
/// a partial file. Created before the work starts, so that a bad path is
/// found at once.
struct AtomicFile {
    target: PathBuf,
    temporary: PathBuf,
    file: Option<std::io::BufWriter<std::fs::File>>,
}

impl AtomicFile {
    fn create(target: &str) -> Result<AtomicFile, Failure> {
        let target = PathBuf::from(target);
        let name = target
            .file_name()
            .ok_or_else(|| format!("cannot write {}: not a file name", target.display()))?;
        let temporary = target.with_file_name(format!(
            ".{}.moorlab-{}.tmp",
            name.to_string_lossy(),
            std::process::id()
        ));
        let file = std::fs::File::create(&temporary)
            .map_err(|e| format!("cannot write {}: {e}", target.display()))?;
        Ok(AtomicFile {
            target,
            temporary,
            file: Some(std::io::BufWriter::new(file)),
        })
    }

    fn writer(&mut self) -> &mut std::io::BufWriter<std::fs::File> {
        self.file.as_mut().expect("written only before commit")
    }

    /// Flushes and renames onto the target.
    fn commit(mut self) -> Result<(), Failure> {
        let what = self.target.display().to_string();
        let file = self.file.take().expect("committed once");
        let file = file
            .into_inner()
            .map_err(|e| write_failure(&what, e.into_error()))?;
        file.sync_all().map_err(|e| write_failure(&what, e))?;
        std::fs::rename(&self.temporary, &self.target).map_err(|e| write_failure(&what, e))
    }
}

impl Drop for AtomicFile {
    fn drop(&mut self) {
        if self.file.is_some() || self.temporary.exists() {
            self.file = None;
            let _ = std::fs::remove_file(&self.temporary);
        }
    }
}

/// The file name for messages.
fn shown(path: &Path) -> String {
    path.display().to_string()
}

/// Largest scenario file read (bytes).
const MAX_INPUT_BYTES: u64 = 1 << 20;

fn read_input(path: &str) -> Result<String, String> {
    let mut text = String::new();
    let result = if path == "-" {
        std::io::stdin()
            .take(MAX_INPUT_BYTES + 1)
            .read_to_string(&mut text)
    } else {
        std::fs::File::open(path)
            .and_then(|f| f.take(MAX_INPUT_BYTES + 1).read_to_string(&mut text))
    };
    result.map_err(|e| format!("cannot read {path}: {e}"))?;
    if text.len() as u64 > MAX_INPUT_BYTES {
        return Err(format!(
            "{path} is larger than the limit of {MAX_INPUT_BYTES} bytes"
        ));
    }
    Ok(text)
}

fn load(path: &str) -> Result<Scenario, String> {
    let text = read_input(path)?;
    Scenario::from_json(&text).map_err(|e| match e {
        ScenarioError::Parse(_) => format!("{path}: {e}"),
        ScenarioError::Invalid(p) => format!("{path}: the scenario has problems:\n{p}"),
    })
}

fn warnings(s: &Scenario) {
    let sea = moorlab::physics::system::sea_of(s);
    if let Some(w) = &sea.wave {
        for warning in w.validity_warnings(sea.gravity) {
            note(format!("warning: {warning}"));
        }
    }
}

fn to_json<T: serde::Serialize>(value: &T) -> String {
    serde_json::to_string_pretty(value).expect("plain data always serialises")
}

fn run(args: &[String]) -> Result<(), Failure> {
    let mut file = None;
    let mut out_path = None;
    let mut summary = false;
    let mut it = args.iter();
    while let Some(a) = it.next() {
        match a.as_str() {
            "--out" => out_path = Some(it.next().ok_or("--out needs a file name")?.clone()),
            "--summary" => summary = true,
            f if file.is_none() && (f == "-" || !f.starts_with('-')) => file = Some(f.to_string()),
            other => return Err(format!("unexpected argument {other:?}\n\n{USAGE}").into()),
        }
    }
    let file = file.ok_or_else(|| format!("run needs a scenario FILE\n\n{USAGE}"))?;
    let scenario = load(&file)?;
    warnings(&scenario);
    // The output file exists (under a temporary name) before the run starts.
    let mut target = out_path.as_deref().map(AtomicFile::create).transpose()?;
    let start = Instant::now();
    let mut sim = Simulation::new(&scenario).map_err(|e| e.to_string())?;
    let outcome = sim.run();
    let wall = start.elapsed().as_secs_f64();
    let results = sim.results();
    if let Some(mut f) = target.take() {
        let what = shown(&f.target);
        results
            .write_csv(f.writer())
            .map_err(|e| csv_failure(&what, e))?;
        f.commit()?;
    } else if !summary {
        let stdout = std::io::stdout();
        results
            .write_csv(stdout.lock())
            .map_err(|e| csv_failure("the CSV", e))?;
    }
    if summary {
        let (steps, rhs) = sim.work();
        let mut map = serde_json::Map::new();
        for (name, stats) in results.statistics() {
            map.insert(
                name,
                serde_json::to_value(stats).expect("numbers serialise"),
            );
        }
        map.insert(
            "lines".into(),
            results.line_summaries(&sim.scenario.lines).into(),
        );
        map.insert("wall_seconds".into(), wall.into());
        map.insert("steps".into(), steps.into());
        map.insert("rhs_evaluations".into(), rhs.into());
        map.insert("simulated_seconds".into(), sim.time().into());
        out(to_json(&map))?;
    }
    // A diverged run keeps what it recorded (written above) and fails.
    outcome.map_err(|e| Failure::Message(e.to_string()))
}

/// What a command takes: how many positional arguments, its options that
/// take a value, and its flags.
struct Grammar {
    positional: usize,
    options: &'static [&'static str],
    flags: &'static [&'static str],
}

fn grammar(command: &str) -> Option<Grammar> {
    let g = |positional, options, flags| {
        Some(Grammar {
            positional,
            options,
            flags,
        })
    };
    match command {
        "presets" | "help" | "--help" | "-h" => g(0, &[], &[]),
        "preset" | "check" | "static" | "export" => g(1, &[], &[]),
        "run" => g(1, &["--out"], &["--summary"]),
        "sweep" => g(
            1,
            &[
                "--param",
                "--from",
                "--to",
                "--steps",
                "--after",
                "--out",
                "--threads",
            ],
            &[],
        ),
        "compare" => g(2, &["--after"], &[]),
        "import" => g(1, &["--onto"], &[]),
        "restoring" => g(1, &["--from", "--to", "--steps"], &[]),
        "excursion" => g(1, &["--line", "--steps"], &[]),
        _ => None,
    }
}

/// Refuses what `command` does not take: an unknown option, an option
/// given twice, an option without its value, a positional argument too many.
fn check_arguments(command: &str, args: &[String]) -> Result<(), String> {
    let Some(g) = grammar(command) else {
        return Ok(());
    };
    let known = || {
        let all: Vec<&str> = g.options.iter().chain(g.flags).copied().collect();
        if all.is_empty() {
            format!("{command} takes no options")
        } else {
            format!("{command} takes {}", all.join(", "))
        }
    };
    let mut seen: Vec<&str> = Vec::new();
    let mut positional = 0;
    let mut it = args.iter();
    while let Some(a) = it.next() {
        let a = a.as_str();
        if a.starts_with("--") || (a.starts_with('-') && a != "-" && a.parse::<f64>().is_err()) {
            if !g.options.contains(&a) && !g.flags.contains(&a) {
                return Err(format!("unknown option {a:?}: {}", known()));
            }
            if seen.contains(&a) {
                return Err(format!("{a} is given twice"));
            }
            seen.push(a);
            if g.options.contains(&a) && it.next().is_none() {
                return Err(format!("{a} needs a value"));
            }
        } else {
            positional += 1;
            if positional > g.positional {
                return Err(format!(
                    "unexpected argument {a:?}: {command} takes {} file or name argument{}",
                    g.positional,
                    if g.positional == 1 { "" } else { "s" }
                ));
            }
        }
    }
    Ok(())
}

/// The value after `--name`, if given.
fn option<'a>(args: &'a [String], name: &str) -> Result<Option<&'a str>, String> {
    match args.iter().position(|a| a == name) {
        None => Ok(None),
        Some(i) => args
            .get(i + 1)
            .map(|v| Some(v.as_str()))
            .ok_or_else(|| format!("{name} needs a value")),
    }
}

fn number(args: &[String], name: &str) -> Result<f64, String> {
    let text = option(args, name)?.ok_or_else(|| format!("{name} is required (a number)"))?;
    text.parse::<f64>()
        .ok()
        .filter(|v| v.is_finite())
        .ok_or_else(|| format!("{name} {text:?} is not a finite number"))
}

fn sweep(args: &[String]) -> Result<(), Failure> {
    let file = args
        .first()
        .ok_or_else(|| format!("sweep needs a scenario FILE\n\n{USAGE}"))?;
    let base = load(file)?;
    let path = option(args, "--param")?
        .ok_or("sweep needs --param PATH, e.g. lines[0].length")?
        .to_string();
    let steps_text = option(args, "--steps")?.ok_or("sweep needs --steps N")?;
    let steps = steps_text
        .parse()
        .map_err(|_| format!("--steps {steps_text:?} is not a whole number"))?;
    let after = if option(args, "--after")?.is_some() {
        number(args, "--after")?
    } else {
        0.0
    };
    let spec = moorlab::sweep::Sweep {
        path,
        from: number(args, "--from")?,
        to: number(args, "--to")?,
        steps,
        after,
    };
    spec.validate(&base).map_err(|e| e.to_string())?;
    let cores = std::thread::available_parallelism().map_or(1, |n| n.get());
    let threads = match option(args, "--threads")? {
        Some(t) => t
            .parse::<usize>()
            .ok()
            .filter(|&n| (1..=cores).contains(&n))
            .ok_or_else(|| {
                format!("--threads {t:?}: a whole number from 1 to {cores}, the cores here")
            })?,
        None => cores,
    };
    // The output file exists (under a temporary name) before any case runs.
    let target = option(args, "--out")?.map(AtomicFile::create).transpose()?;
    let values = spec.values();
    let next = std::sync::atomic::AtomicUsize::new(0);
    let cases: Vec<std::sync::Mutex<Option<moorlab::sweep::CaseResult>>> =
        values.iter().map(|_| std::sync::Mutex::new(None)).collect();
    let start = Instant::now();
    std::thread::scope(|scope| {
        for _ in 0..threads.min(values.len()) {
            scope.spawn(|| loop {
                let i = next.fetch_add(1, std::sync::atomic::Ordering::Relaxed);
                let Some(&v) = values.get(i) else { break };
                let result = moorlab::sweep::run_case(&spec, &base, v);
                note(format!(
                    "case {}/{}: {} = {v} {}",
                    i + 1,
                    values.len(),
                    spec.path,
                    if result.error.is_empty() {
                        "done".to_string()
                    } else {
                        result.error.clone()
                    }
                ));
                *cases[i].lock().expect("no case panics") = Some(result);
            });
        }
    });
    let cases: Vec<_> = cases
        .into_iter()
        .map(|c| {
            c.into_inner()
                .expect("no case panics")
                .expect("every case ran")
        })
        .collect();
    note(format!(
        "{} cases in {:.2} s on {threads} threads",
        cases.len(),
        start.elapsed().as_secs_f64()
    ));
    let names: Vec<String> = base.lines.iter().map(|l| l.name.clone()).collect();
    let csv = moorlab::sweep::to_csv(&spec, &names, &cases);
    match target {
        Some(mut f) => {
            let what = shown(&f.target);
            f.writer()
                .write_all(csv.as_bytes())
                .map_err(|e| write_failure(&what, e))?;
            f.commit()?;
        }
        None => {
            let mut stdout = std::io::stdout().lock();
            stdout
                .write_all(csv.as_bytes())
                .and_then(|()| stdout.flush())
                .map_err(|e| write_failure("to standard output", e))?;
        }
    }
    // The table is written either way; a sweep with no answer is a failure.
    if cases.iter().all(|c| !c.error.is_empty()) {
        return Err(format!(
            "every one of the {} cases failed; the first: {}",
            cases.len(),
            cases[0].error
        )
        .into());
    }
    Ok(())
}

fn whole(args: &[String], name: &str, default: usize) -> Result<usize, String> {
    match option(args, name)? {
        None => Ok(default),
        Some(t) => t
            .parse()
            .map_err(|_| format!("{name} {t:?} is not a whole number")),
    }
}

fn print_csv(header: &[String], rows: impl Iterator<Item = Vec<f64>>) -> Result<(), Failure> {
    let what = "to standard output";
    let mut w = csv::Writer::from_writer(std::io::stdout().lock());
    w.write_record(header).map_err(|e| csv_failure(what, e))?;
    for row in rows {
        w.write_record(row.iter().map(|v| v.to_string()))
            .map_err(|e| csv_failure(what, e))?;
    }
    w.flush().map_err(|e| write_failure(what, e))
}

fn compare(args: &[String]) -> Result<(), Failure> {
    let (Some(a), Some(b)) = (args.first(), args.get(1)) else {
        return Err(format!("compare needs two scenario FILEs\n\n{USAGE}").into());
    };
    let after = if option(args, "--after")?.is_some() {
        number(args, "--after")?
    } else {
        0.0
    };
    // Each file read once (either may be standard input), checked, then run.
    let (sa, sb) = (load(a)?, load(b)?);
    for (path, s) in [(a, &sa), (b, &sb)] {
        let duration = s.solver.duration;
        if !(after >= 0.0 && after < duration) {
            return Err(format!(
                "--after {after}: must be from 0 to less than {path}'s duration, {duration} s"
            )
            .into());
        }
    }
    let figures = |path: &str, s: &Scenario| -> Result<moorlab::sweep::CaseResult, String> {
        let mut sim = Simulation::new(s).map_err(|e| format!("{path}: {e}"))?;
        let error = sim.run().err().map(|e| e.to_string()).unwrap_or_default();
        Ok(moorlab::sweep::CaseResult::of(
            0.0,
            sim.results(),
            error,
            after,
        ))
    };
    let (ra, rb) = (figures(a, &sa)?, figures(b, &sb)?);
    if ra.max_tension.len() != rb.max_tension.len() {
        return Err(format!(
            "{a} has {} lines and {b} {}: compare needs the same lines",
            ra.max_tension.len(),
            rb.max_tension.len()
        )
        .into());
    }
    out(to_json(&moorlab::sweep::compare(&ra, &rb)))
}

fn restoring(args: &[String]) -> Result<(), Failure> {
    let file = args
        .first()
        .ok_or_else(|| format!("restoring needs a scenario FILE\n\n{USAGE}"))?;
    let s = load(file)?;
    let curve = moorlab::quasistatic::restoring_curve(
        &s,
        number(args, "--from")?,
        number(args, "--to")?,
        whole(args, "--steps", 21)?,
    )?;
    let mut header: Vec<String> = ["offset [m]", "fx [N]", "fz [N]"]
        .map(String::from)
        .to_vec();
    header.extend((1..=s.lines.len()).map(|i| format!("line{i}_fx [N]")));
    print_csv(
        &header,
        curve.into_iter().map(|p| {
            [p.offset, p.fx, p.fz]
                .into_iter()
                .chain(p.line_fx)
                .collect()
        }),
    )
}

fn excursion(args: &[String]) -> Result<(), Failure> {
    let file = args
        .first()
        .ok_or_else(|| format!("excursion needs a scenario FILE\n\n{USAGE}"))?;
    let s = load(file)?;
    let line = whole(args, "--line", 1)?;
    if line == 0 {
        return Err("--line counts from 1".into());
    }
    let curve = moorlab::quasistatic::load_excursion(&s, line - 1, whole(args, "--steps", 21)?)?;
    let header = ["scope [m]", "H closed form [N]", "H lumped [N]"].map(String::from);
    print_csv(
        &header,
        curve
            .into_iter()
            .map(|p| vec![p.scope, p.closed_form, p.lumped]),
    )
}

fn main_inner(args: &[String]) -> Result<(), Failure> {
    if let Some(command) = args.first() {
        check_arguments(command, &args[1..])?;
    }
    match args.first().map(String::as_str) {
        Some("presets") => out(preset_names().join("\n")),
        Some("preset") => {
            let name = args.get(1).ok_or_else(|| {
                format!("preset needs a NAME, one of: {}", preset_names().join(", "))
            })?;
            let s = preset(name).ok_or_else(|| {
                format!(
                    "no preset named {name:?}; the presets are: {}",
                    preset_names().join(", ")
                )
            })?;
            out(s.to_json())
        }
        Some("check") => {
            let file = args
                .get(1)
                .ok_or_else(|| format!("check needs a scenario FILE\n\n{USAGE}"))?;
            let s = load(file)?;
            warnings(&s);
            let plural = |n: usize, one: &str, many: &str| {
                format!("{n} {}", if n == 1 { one } else { many })
            };
            out(format!(
                "{file}: valid ({}, {})",
                plural(s.lines.len(), "line", "lines"),
                plural(s.total_masses(), "lumped mass", "lumped masses")
            ))
        }
        Some("static") => {
            let file = args
                .get(1)
                .ok_or_else(|| format!("static needs a scenario FILE\n\n{USAGE}"))?;
            let s = load(file)?;
            let report = static_report(&s).map_err(|e| e.to_string())?;
            out(to_json(&report))
        }
        Some("run") => run(&args[1..]),
        Some("sweep") => sweep(&args[1..]),
        Some("restoring") => restoring(&args[1..]),
        Some("compare") => compare(&args[1..]),
        Some("export") => {
            let file = args
                .get(1)
                .ok_or_else(|| format!("export needs a scenario FILE\n\n{USAGE}"))?;
            let s = load(file)?;
            let r = static_report(&s).map_err(|e| e.to_string())?;
            let text = moorlab::moordyn::export(&s, [r.body.x, r.body.z, r.body.theta]);
            out(text.trim_end_matches('\n'))
        }
        Some("import") => {
            let file = args
                .get(1)
                .ok_or_else(|| format!("import needs a MoorDyn input file\n\n{USAGE}"))?;
            let text = read_input(file)?;
            let base = match option(&args[1..], "--onto")? {
                Some(onto) => load(onto)?,
                None => preset("report-test").expect("preset exists"),
            };
            let pose = static_report(&base)
                .map(|r| [r.body.x, r.body.z])
                .unwrap_or([
                    base.buoy.position.x,
                    base.buoy.position.z.unwrap_or(base.environment.depth),
                ]);
            let (s, warnings) =
                moorlab::moordyn::import(&text, &base, pose).map_err(|e| format!("{file}: {e}"))?;
            for w in warnings {
                note(format!("warning: {file}: {w}"));
            }
            out(s.to_json())
        }
        Some("excursion") => excursion(&args[1..]),
        Some("help" | "--help" | "-h") => out(USAGE),
        Some(other) => Err(format!("unknown command {other:?}\n\n{USAGE}").into()),
        None => Err(USAGE.into()),
    }
}

fn main() -> ExitCode {
    let args: Vec<String> = std::env::args().skip(1).collect();
    match main_inner(&args) {
        Ok(()) => ExitCode::SUCCESS,
        Err(Failure::ClosedPipe) => ExitCode::FAILURE,
        Err(Failure::Message(message)) => {
            note(format!("moorlab: {message}"));
            ExitCode::FAILURE
        }
    }
}
