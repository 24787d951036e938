//! Progress bars for long analyses: shown on a terminal (stderr), silent otherwise or with `--quiet`;
//! asked for explicitly (Python's `progress=True`), shown also where stderr is no terminal (a notebook) as a
//! line at every tenth of the work.
//!
//! Every step of a long loop is also where a run can be stopped: a caller that runs the core on threads of
//! its own (the Python package, for Ctrl-C) gives those threads a [`Cancel`] token ([`Cancel::enter`]);
//! once it is set, the next step of any loop on them unwinds with [`Cancelled`], which the caller catches.
//! Nothing is written by the loops themselves, so nothing is left half-written.

use std::io::IsTerminal;
use std::sync::atomic::{AtomicBool, AtomicUsize, Ordering};

static QUIET: AtomicBool = AtomicBool::new(false);
static ALWAYS: AtomicBool = AtomicBool::new(false);

/// Silences every progress bar (`--quiet`).
pub fn set_quiet(q: bool) {
    QUIET.store(q, Ordering::Relaxed);
}

/// Shows progress even where stderr is not a terminal (as lines), unless quiet.
pub fn set_always(on: bool) {
    ALWAYS.store(on, Ordering::Relaxed);
}

/// A run's stop request, shared by the threads that compute it, and (when watched) the progress of its
/// loops, read by the caller from another thread ([`Cancel::progress`]).
#[derive(Debug, Clone, Default)]
pub struct Cancel(std::sync::Arc<AtomicBool>, Option<std::sync::Arc<std::sync::Mutex<Vec<Watched>>>>);

/// One loop's progress as a watcher sees it.
#[derive(Debug)]
struct Watched {
    label: String,
    len: usize,
    done: std::sync::Arc<AtomicUsize>,
}

/// The payload a stopped run unwinds with (see [`Cancel`]).
#[derive(Debug, Clone, Copy)]
pub struct Cancelled;

thread_local! {
    static TOKEN: std::cell::RefCell<Option<Cancel>> = const { std::cell::RefCell::new(None) };
}

impl Cancel {
    /// Asks the run to stop at its next step.
    pub fn set(&self) {
        self.0.store(true, Ordering::Relaxed);
    }

    /// Whether the run was asked to stop.
    pub fn is_set(&self) -> bool {
        self.0.load(Ordering::Relaxed)
    }

    /// A token whose loops report their progress to it (instead of the terminal).
    pub fn watched() -> Cancel {
        Cancel(Default::default(), Some(Default::default()))
    }

    /// Each loop started so far: (label, steps done, steps), in the order they started.
    pub fn progress(&self) -> Vec<(String, usize, usize)> {
        let Some(bars) = &self.1 else { return Vec::new() };
        let bars = bars.lock().unwrap_or_else(std::sync::PoisonError::into_inner);
        bars.iter().map(|b| (b.label.clone(), b.done.load(Ordering::Relaxed).min(b.len), b.len)).collect()
    }

    /// Makes this the token of the current thread (a pool's start handler calls it on each worker).
    pub fn enter(&self) {
        TOKEN.with(|t| *t.borrow_mut() = Some(self.clone()));
    }
}

/// A step of a long loop where the run may stop: unwinds with [`Cancelled`] when this thread's run was
/// asked to stop (a no-op on threads without a token, such as the command line's).
pub fn check() {
    let stop = TOKEN.with(|t| t.borrow().as_ref().is_some_and(Cancel::is_set));
    if stop {
        std::panic::resume_unwind(Box::new(Cancelled));
    }
}

/// Where an analysis's progress goes: passed to it in its run context, so that its computation never
/// reaches for the terminal itself.
pub trait Reporter: Sync {
    /// A bar of `len` steps labelled `label`.
    fn bar(&self, len: usize, label: &str) -> Progress;
}

/// Progress on the terminal (a bar), as lines where `set_always` asks for them off a terminal, or nothing
/// when quiet.
pub struct Terminal;

impl Reporter for Terminal {
    fn bar(&self, len: usize, label: &str) -> Progress {
        Progress::new(len, label)
    }
}

/// A progress bar, progress lines, or nothing.
pub struct Progress(Shown);

enum Shown {
    Nothing,
    Bar(indicatif::ProgressBar),
    Lines { label: String, len: usize, done: AtomicUsize },
    Watched(std::sync::Arc<AtomicUsize>),
}

impl Progress {
    /// A bar of `len` steps labelled `label`.
    pub fn new(len: usize, label: &str) -> Progress {
        if len < 50 {
            return Progress(Shown::Nothing);
        }
        // A watched run's loops report to its token, whatever the terminal.
        let watched = TOKEN.with(|t| {
            let t = t.borrow();
            let bars = t.as_ref().and_then(|c| c.1.clone())?;
            let done = std::sync::Arc::new(AtomicUsize::new(0));
            let mut bars = bars.lock().unwrap_or_else(std::sync::PoisonError::into_inner);
            bars.push(Watched { label: label.to_string(), len, done: done.clone() });
            Some(done)
        });
        if let Some(done) = watched {
            return Progress(Shown::Watched(done));
        }
        if QUIET.load(Ordering::Relaxed) {
            return Progress(Shown::Nothing);
        }
        if !std::io::stderr().is_terminal() {
            return Progress(if ALWAYS.load(Ordering::Relaxed) {
                Shown::Lines { label: label.to_string(), len, done: AtomicUsize::new(0) }
            } else {
                Shown::Nothing
            });
        }
        let bar = indicatif::ProgressBar::new(len as u64);
        if let Ok(style) =
            indicatif::ProgressStyle::with_template("  {msg:24} [{bar:40}] {pos}/{len} {elapsed_precise} eta {eta}")
        {
            bar.set_style(style.progress_chars("=> "));
        }
        bar.set_message(label.to_string());
        Progress(Shown::Bar(bar))
    }
    /// `k` steps done at once.
    pub fn add(&self, k: usize) {
        check();
        match &self.0 {
            Shown::Bar(b) => b.inc(k as u64),
            Shown::Watched(done) => {
                done.fetch_add(k, Ordering::Relaxed);
            }
            _ => (0..k).for_each(|_| self.tick()),
        }
    }

    /// One step done (callable from several threads).
    pub fn tick(&self) {
        check();
        match &self.0 {
            Shown::Nothing => {}
            Shown::Bar(b) => b.inc(1),
            Shown::Watched(done) => {
                done.fetch_add(1, Ordering::Relaxed);
            }
            Shown::Lines { label, len, done } => {
                let k = done.fetch_add(1, Ordering::Relaxed) + 1;
                // A line as each tenth completes.
                if k * 10 / len != (k - 1) * 10 / len {
                    eprintln!("  {label}: {k}/{len}");
                }
            }
        }
    }
}

impl Drop for Progress {
    fn drop(&mut self) {
        if let Shown::Bar(b) = &self.0 {
            b.finish_and_clear();
        }
    }
}
