//! Where `--out` writes, decided before any work: a regular file (new or
//! existing) is written under a temporary name beside it and renamed onto
//! it only once complete, so a failed run, a full disk or a signal never
//! leaves a partial file; a character device or a FIFO is written as a
//! stream, never replaced; a symbolic link is followed to its target (and
//! the user told); a directory, a block device, a socket, a dangling link
//! and any of the command's own inputs are refused at once.

use std::fs::{File, Metadata};
use std::io::{BufWriter, Write};
use std::path::{Path, PathBuf};
use std::sync::Mutex;

use crate::{note, write_failure, Failure};

/// The temporary files that exist now, removed by [`remove_temporaries`]
/// when a signal ends the command: a process-wide list because a signal
/// reaches the process, not a value.
static TEMPORARIES: Mutex<Vec<PathBuf>> = Mutex::new(Vec::new());

/// Removes every temporary output file (a signal is ending the command).
pub fn remove_temporaries() {
    let list = TEMPORARIES.lock().unwrap_or_else(|e| e.into_inner());
    for path in list.iter() {
        let _ = std::fs::remove_file(path);
    }
}

fn register(path: &Path) {
    let mut list = TEMPORARIES.lock().unwrap_or_else(|e| e.into_inner());
    list.push(path.to_path_buf());
}

fn unregister(path: &Path) {
    let mut list = TEMPORARIES.lock().unwrap_or_else(|e| e.into_inner());
    list.retain(|p| p != path);
}

/// An output named by `--out`.
pub struct Output {
    /// The path written in the end (a link's target).
    target: PathBuf,
    /// The temporary file renamed onto `target`, or `None` for a stream.
    temporary: Option<PathBuf>,
    file: Option<BufWriter<File>>,
}

impl Output {
    /// Opens `path` for output, or says why not; `inputs` are the files the
    /// command reads (`-` for standard input), which it must not overwrite.
    pub fn create(path: &str, inputs: &[&str]) -> Result<Output, Failure> {
        let given = PathBuf::from(path);
        if given.file_name().is_none() || path.ends_with('/') {
            return Err(format!("--out {path}: not a file name").into());
        }
        let target = follow_link(&given)?;
        let existing = match std::fs::metadata(&target) {
            Ok(m) => Some(m),
            Err(e) if e.kind() == std::io::ErrorKind::NotFound => None,
            Err(e) => return Err(format!("--out {path}: {e}").into()),
        };
        if let Some(meta) = &existing {
            refuse_kind(path, meta)?;
            refuse_input(path, meta, inputs)?;
        }
        if existing.as_ref().is_some_and(is_stream) {
            let file = std::fs::OpenOptions::new()
                .write(true)
                .open(&target)
                .map_err(|e| format!("cannot write {path}: {e}"))?;
            return Ok(Output {
                target,
                temporary: None,
                file: Some(BufWriter::new(file)),
            });
        }
        let name = target.file_name().expect("checked above").to_string_lossy();
        let temporary =
            target.with_file_name(format!(".{name}.moorlab-{}.tmp", std::process::id()));
        register(&temporary);
        let file = File::create(&temporary).map_err(|e| {
            unregister(&temporary);
            format!("cannot write {}: {e}", target.display())
        })?;
        Ok(Output {
            target,
            temporary: Some(temporary),
            file: Some(BufWriter::new(file)),
        })
    }

    /// The path written, for messages.
    pub fn shown(&self) -> String {
        self.target.display().to_string()
    }

    pub fn writer(&mut self) -> &mut BufWriter<File> {
        self.file.as_mut().expect("written only before commit")
    }

    /// Flushes, and renames the temporary file onto the target.
    pub fn commit(mut self) -> Result<(), Failure> {
        let what = self.shown();
        let file = self.file.take().expect("committed once");
        let file = file
            .into_inner()
            .map_err(|e| write_failure(&what, e.into_error()))?;
        let Some(temporary) = &self.temporary else {
            return Ok(());
        };
        file.sync_all().map_err(|e| write_failure(&what, e))?;
        std::fs::rename(temporary, &self.target).map_err(|e| write_failure(&what, e))?;
        unregister(temporary);
        Ok(())
    }
}

impl Drop for Output {
    /// An output never committed leaves no file behind.
    fn drop(&mut self) {
        self.file = None;
        if let Some(temporary) = &self.temporary {
            if temporary.exists() {
                let _ = std::fs::remove_file(temporary);
            }
            unregister(temporary);
        }
    }
}

/// Links followed before a path is taken for a loop.
const MAX_LINKS: usize = 40;

/// `path`, or the file that a symbolic link at `path` names, followed link
/// by link (said on standard error; the file itself may not exist yet).
fn follow_link(path: &Path) -> Result<PathBuf, Failure> {
    let mut real = path.to_path_buf();
    for _ in 0..MAX_LINKS {
        let is_link = std::fs::symlink_metadata(&real).is_ok_and(|m| m.file_type().is_symlink());
        if !is_link {
            if real != path {
                note(format!(
                    "--out {} is a symbolic link: writing to its target, {}",
                    path.display(),
                    real.display()
                ));
            }
            return Ok(real);
        }
        let to = std::fs::read_link(&real).map_err(|e| format!("--out {}: {e}", path.display()))?;
        real = real.parent().map_or(to.clone(), |dir| dir.join(&to));
    }
    Err(format!(
        "--out {}: more than {MAX_LINKS} symbolic links in a chain (a loop?)",
        path.display()
    )
    .into())
}

/// A character device or a FIFO: written as a stream, in place.
fn is_stream(meta: &Metadata) -> bool {
    #[cfg(unix)]
    {
        use std::os::unix::fs::FileTypeExt;
        let t = meta.file_type();
        t.is_char_device() || t.is_fifo()
    }
    #[cfg(not(unix))]
    {
        let _ = meta;
        false
    }
}

/// Refuses what no output may replace or be written to.
fn refuse_kind(path: &str, meta: &Metadata) -> Result<(), Failure> {
    let what = if meta.is_dir() {
        Some("a directory: give a file name inside it")
    } else {
        special_kind(meta)
    };
    match what {
        Some(what) => Err(format!("--out {path} is {what}").into()),
        None => Ok(()),
    }
}

#[cfg(unix)]
fn special_kind(meta: &Metadata) -> Option<&'static str> {
    use std::os::unix::fs::FileTypeExt;
    let t = meta.file_type();
    if t.is_block_device() {
        Some("a block device: Moorlab writes only to files, character devices and FIFOs")
    } else if t.is_socket() {
        Some("a socket: Moorlab writes only to files, character devices and FIFOs")
    } else {
        None
    }
}

#[cfg(not(unix))]
fn special_kind(_: &Metadata) -> Option<&'static str> {
    None
}

/// Refuses an output that is one of the command's inputs (the same file,
/// through any name or link, or what standard input reads).
fn refuse_input(path: &str, meta: &Metadata, inputs: &[&str]) -> Result<(), Failure> {
    if is_stream(meta) {
        return Ok(());
    }
    for input in inputs {
        let same = if *input == "-" {
            stdin_metadata().is_some_and(|m| same_file(&m, meta))
        } else {
            std::fs::metadata(input).is_ok_and(|m| same_file(&m, meta))
        };
        if same {
            let name = if *input == "-" {
                "the file standard input reads".to_string()
            } else {
                format!("the input file {input}")
            };
            return Err(format!(
                "--out {path} is {name}: writing it would destroy the input. Give another file"
            )
            .into());
        }
    }
    Ok(())
}

#[cfg(unix)]
fn same_file(a: &Metadata, b: &Metadata) -> bool {
    use std::os::unix::fs::MetadataExt;
    a.dev() == b.dev() && a.ino() == b.ino()
}

#[cfg(not(unix))]
fn same_file(_: &Metadata, _: &Metadata) -> bool {
    false
}

/// What standard input reads, when it is a file.
#[cfg(unix)]
fn stdin_metadata() -> Option<Metadata> {
    use std::os::fd::AsFd;
    let fd = std::io::stdin().as_fd().try_clone_to_owned().ok()?;
    File::from(fd).metadata().ok()
}

#[cfg(not(unix))]
fn stdin_metadata() -> Option<Metadata> {
    None
}

/// Ends the command on SIGINT, SIGTERM or SIGHUP: its temporary files
/// removed, then the signal's own default action, so that the caller sees
/// the conventional status (a shell's 128 + the signal's number).
#[cfg(unix)]
pub fn clean_up_on_signals() {
    use signal_hook::consts::{SIGHUP, SIGINT, SIGTERM};
    let Ok(mut signals) = signal_hook::iterator::Signals::new([SIGINT, SIGTERM, SIGHUP]) else {
        return;
    };
    std::thread::spawn(move || {
        if let Some(signal) = signals.forever().next() {
            remove_temporaries();
            let _ = std::io::stderr().flush();
            let _ = signal_hook::low_level::emulate_default_handler(signal);
            std::process::exit(128 + signal);
        }
    });
}

#[cfg(not(unix))]
pub fn clean_up_on_signals() {}
