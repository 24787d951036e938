//! The `gearlab` command line: parses arguments, calls the library, prints errors, chooses the exit code.

#![deny(clippy::too_many_lines)]

mod watch;

use clap::{Parser, Subcommand};
use gearlab::error::Error;
use std::path::PathBuf;
use std::process::ExitCode;

/// `eprintln!` that never panics on a closed stderr.
macro_rules! tell_fmt {
    ($($t:tt)*) => { tell(&format!($($t)*)) };
}

/// `gearlab --version`: the version and the commit it was built from.
const VERSION: &str = concat!(env!("CARGO_PKG_VERSION"), " (commit ", env!("GEARLAB_COMMIT"), ")");

/// Planetary-gear vibration experiments: YAML spec in, HTML report out.
#[derive(Parser)]
#[command(name = "gearlab", version = VERSION, about)]
struct Cli {
    #[command(subcommand)]
    cmd: Cmd,
}

#[derive(Subcommand)]
enum Cmd {
    /// Run every analysis of a spec and write its report (index.html, results.json, CSV, SVG).
    Run {
        /// The spec file.
        spec: PathBuf,
        /// Output folder (default: reports/<spec name> beside the specs/ folder).
        #[arg(long)]
        out: Option<PathBuf>,
        /// Print nothing but errors.
        #[arg(long, short)]
        quiet: bool,
        /// Exit 0 even when an expectation of an `expect:` block fails (the report still shows it).
        #[arg(long)]
        no_fail: bool,
        /// Print results.json to stdout instead of the report path.
        #[arg(long)]
        json: bool,
        /// Put the generation date into the report (default: none, so reruns are byte-identical;
        /// `SOURCE_DATE_EPOCH` also sets it).
        #[arg(long)]
        stamp: bool,
        /// Memory budget of one analysis, MiB (overrides `limits.memory_mib`; default 1024).
        #[arg(long, value_name = "MIB")]
        max_memory: Option<f64>,
        /// Compute only shard K of N (0 ≤ K < N) of every `study` and write a partial result
        /// (part-K-of-N.json, into --out or <report folder>-parts); combine them with `gearlab merge`.
        #[arg(long, value_name = "K/N")]
        shard: Option<String>,
    },
    /// Combine the partial results of `run --shard K/N` into the report a single run gives.
    Merge {
        /// Output folder of the report.
        out: PathBuf,
        /// The spec the shards ran (its SHA-256 must match every part's).
        #[arg(long)]
        spec: PathBuf,
        /// The partial results, every shard exactly once.
        #[arg(required = true)]
        parts: Vec<PathBuf>,
        /// Print nothing but errors.
        #[arg(long, short)]
        quiet: bool,
    },
    /// Write a commented starter spec NAME.yaml, and gearlab.schema.json beside it where none is (never overwrites a file).
    New {
        /// The name (or path) of the new spec.
        name: PathBuf,
    },
    /// Print the JSON Schema (draft-07) of the spec, for editors with yaml-language-server; with
    /// `--results`, the schema of a report's results.json.
    Schema {
        /// The schema of results.json instead of the spec's.
        #[arg(long)]
        results: bool,
    },
    /// What an instrument file holds (UFF, MAT, TDMS, CWA, WAV, CSV): its datasets, channels or variables
    /// with their types, lengths, rates, units and reference/response ids, from its headers alone (no
    /// samples are read, whatever the file's size).
    Inspect {
        /// The file.
        file: PathBuf,
        /// Print JSON for scripts.
        #[arg(long)]
        json: bool,
    },
    /// Parse and check a spec without computing anything.
    Validate {
        /// The spec file.
        spec: PathBuf,
    },
    /// Rerun specs and compare their results number by number with their golden reports (exit 0: all
    /// hold, 1: a value moved or a golden report is missing, 2: an error).
    Test {
        /// Specs, or folders of specs (default: specs/).
        paths: Vec<PathBuf>,
        /// The folder of golden reports, one folder per spec named after it (default: the report folder
        /// `publish` and `run` write, reports/<name> beside specs/).
        #[arg(long, value_name = "DIR")]
        golden: Option<PathBuf>,
        /// Write the new report over the golden one of every spec that differs (or has none), and print
        /// what was replaced.
        #[arg(long)]
        accept: bool,
        /// Write a difference report into DIR: an index, and a page per spec that moved with the changed
        /// numbers and figures drawn over their golden curves.
        #[arg(long, value_name = "DIR")]
        report: Option<PathBuf>,
        /// Write JUnit XML into FILE (one test suite per spec, one test case per analysis).
        #[arg(long, value_name = "FILE")]
        junit: Option<PathBuf>,
        /// Print a machine-readable summary (JSON) to stdout.
        #[arg(long)]
        json: bool,
        /// Print nothing but errors and moved values.
        #[arg(long, short)]
        quiet: bool,
    },
    /// Rerun a spec on every save of it or of a data file it reads (only the analyses whose inputs changed)
    /// and serve its report with live reload on http://127.0.0.1:PORT.
    Watch {
        /// The spec file.
        spec: PathBuf,
        /// Output folder (default: as `run`).
        #[arg(long)]
        out: Option<PathBuf>,
        /// The port to serve on.
        #[arg(long, default_value_t = 8765)]
        port: u16,
        /// The address to serve on (default loopback only; `0.0.0.0` shows the report to the network).
        #[arg(long, default_value = "127.0.0.1")]
        bind: String,
    },
    /// Print a shell completion script (e.g. `gearlab completions bash > ~/.local/share/bash-completion/completions/gearlab`).
    Completions {
        /// The shell.
        shell: clap_complete::Shell,
    },
    /// Print the manual page (roff; e.g. `gearlab man > ~/.local/share/man/man1/gearlab.1`).
    Man,
    /// Regenerate the report of every spec in a folder (default specs/) into reports/, and the gallery
    /// reports/index.html.
    Publish {
        /// The specs folder.
        #[arg(default_value = "specs")]
        specs: PathBuf,
        /// Print nothing but errors.
        #[arg(long, short)]
        quiet: bool,
        /// Exit 0 even when an expectation fails.
        #[arg(long)]
        no_fail: bool,
        /// Put the generation date into the reports and the gallery.
        #[arg(long)]
        stamp: bool,
    },
}

/// Exit codes: 0 success, 1 an analysis failed (report written), 2 invalid spec or arguments, 3 I/O or
/// internal error, 4 an expectation failed (report written).
fn code(e: &Error) -> u8 {
    match e {
        Error::Spec(_) | Error::Usage(_) => 2,
        Error::Many(v) => v.first().map_or(2, code),
        Error::AnalysesFailed(_) => 1,
        Error::ExpectationsFailed(_) => 4,
        _ => 3,
    }
}

/// Output options of `run`.
#[derive(Clone, Copy)]
struct Opts {
    quiet: bool,
    json: bool,
    max_memory: Option<f64>,
}

/// Prints one line per analysis (status, time, expectations) to stderr.
fn print_summary(spec: &std::path::Path, s: &gearlab::RunSummary, seconds: f64) {
    for w in &s.warnings {
        tell(&format!("warning: {w}"));
    }
    for a in &s.report.analyses {
        let passed = a.expectations.iter().filter(|c| c.pass).count();
        let exp = if a.expectations.is_empty() {
            String::new()
        } else {
            format!("  expectations {passed}/{}", a.expectations.len())
        };
        match &a.result {
            Ok(out) => {
                tell_fmt!("  ok      {:<28} {:<20} {:>8.3} s{exp}", a.id, a.kind, a.seconds);
                // A result's own `warning` (e.g. an identification that selected no mode) is said here too.
                if let Some(w) = out.data.get("warning").and_then(|w| w.as_str()) {
                    tell_fmt!("  warning {}: {w}", a.id);
                }
            }
            Err(e) => tell_fmt!("  FAILED  {:<28} {:<20} {:>8.3} s{exp}: {e}", a.id, a.kind, a.seconds),
        }
    }
    for (id, c) in s.failed_expectations() {
        tell_fmt!("  error: {}", gearlab::expect::failure(id, c));
    }
    tell_fmt!("{}: {} analyses in {:.2} s", spec.display(), s.report.analyses.len(), seconds);
}

fn run_one(spec: &std::path::Path, out: Option<&std::path::Path>, o: Opts) -> Result<gearlab::RunSummary, Error> {
    gearlab::progress::set_quiet(o.quiet);
    let t = std::time::Instant::now();
    let s = gearlab::run_with(
        spec,
        out,
        gearlab::spec::CheckOptions { max_memory_mib: o.max_memory, ..Default::default() },
    )?;
    if !o.quiet {
        print_summary(spec, &s, t.elapsed().as_secs_f64());
    }
    if o.json {
        say(&s.report.results_json_text());
    } else if !o.quiet {
        say(&s.out.join("index.html").display().to_string());
    }
    Ok(s)
}

/// Prints a line to stdout. A closed pipe (`| head`) ends the program quietly with exit 0, as Unix tools
/// do; any other write error (a full disk) ends it with a message and exit 3. Never a panic.
fn say(line: &str) {
    use std::io::Write;
    let mut out = std::io::stdout().lock();
    if let Err(e) = writeln!(out, "{line}").and_then(|()| out.flush()) {
        if e.kind() == std::io::ErrorKind::BrokenPipe {
            std::process::exit(0);
        }
        tell(&format!("error: cannot write to standard output: {e}"));
        std::process::exit(3);
    }
}

/// Prints a line to stderr; a stderr that cannot be written to is ignored (there is no one to tell).
fn tell(line: &str) {
    use std::io::Write;
    let _ = writeln!(std::io::stderr().lock(), "{line}");
}

/// The error for a summary: failed analyses first, then failed expectations (unless `--no-fail`).
fn verdict(s: &gearlab::RunSummary, no_fail: bool) -> Result<(), Error> {
    if s.failed > 0 {
        return Err(Error::AnalysesFailed(s.failed));
    }
    let n = s.failed_expectations().len();
    if n > 0 && !no_fail {
        return Err(Error::ExpectationsFailed(n));
    }
    Ok(())
}

/// Options of `gearlab test`.
struct TestOpts {
    golden: Option<PathBuf>,
    accept: bool,
    report: Option<PathBuf>,
    junit: Option<PathBuf>,
    json: bool,
    quiet: bool,
}

/// Reruns and compares the specs in parallel, with one bar over them on a terminal.
fn run_tests(specs: &[PathBuf], o: &TestOpts) -> Vec<gearlab::report::regress::SpecTest> {
    use rayon::prelude::*;
    use std::io::IsTerminal;
    // The analyses' own bars stay quiet: one bar over the specs, on a terminal only.
    gearlab::progress::set_quiet(true);
    let bar = (!o.quiet && std::io::stderr().is_terminal()).then(|| {
        let b = indicatif::ProgressBar::new(specs.len() as u64);
        if let Ok(st) =
            indicatif::ProgressStyle::with_template("  testing {bar:40} {pos}/{len} specs {elapsed_precise}")
        {
            b.set_style(st.progress_chars("=> "));
        }
        b
    });
    let tests: Vec<_> = specs
        .par_iter()
        .map(|s| {
            let t = gearlab::test_spec(s, o.golden.as_deref(), o.accept);
            if let Some(b) = &bar {
                b.inc(1);
            }
            t
        })
        .collect();
    if let Some(b) = bar {
        b.finish_and_clear();
    }
    tests
}

/// `gearlab test --accept`: writes the goldens of the specs that differ; 2 where one could not be written.
fn accept_all(tests: &[gearlab::report::regress::SpecTest], quiet: bool) -> u8 {
    use gearlab::report::regress::Status;
    let (mut accepted, mut code) = (0, 0u8);
    for t in tests {
        match gearlab::accept(t) {
            Ok(Some(dir)) => {
                accepted += 1;
                let was = if t.status() == Status::NoGolden { "wrote" } else { "replaced" };
                tell_fmt!("accepted {}: {was} {}", t.spec.display(), dir.display());
                t.lines().iter().skip(1).for_each(|l| tell(l));
            }
            Ok(None) => {}
            Err(e) => {
                tell_fmt!("error: {e}");
                code = 2;
            }
        }
    }
    if !quiet {
        tell_fmt!("{accepted} of {} golden reports accepted; the others hold", tests.len());
    }
    code
}

/// `gearlab test`: the exit code (0 all hold, 1 a regression, 2 an error).
fn test_cmd(paths: Vec<PathBuf>, o: TestOpts) -> u8 {
    use gearlab::report::regress::Status;
    let paths = if paths.is_empty() { vec![PathBuf::from("specs")] } else { paths };
    let specs = match gearlab::specs_of(&paths) {
        Ok(s) if s.is_empty() => {
            tell_fmt!(
                "error: no specs (.yaml, .yml) in {}",
                paths.iter().map(|p| p.display().to_string()).collect::<Vec<_>>().join(", ")
            );
            return 2;
        }
        Ok(s) => s,
        Err(e) => {
            tell_fmt!("error: {e}");
            return 2;
        }
    };
    let tests = run_tests(&specs, &o);
    let mut code = 0u8;
    for t in &tests {
        let st = t.status();
        if !(o.quiet && st == Status::Holds || o.accept && st != Status::Error) {
            t.lines().iter().for_each(|l| tell(l));
        }
        code = code.max(match st {
            Status::Holds => 0,
            Status::Moved | Status::NoGolden => 1,
            Status::Error => 2,
        });
    }
    let mut write_err = |r: Result<(), Error>| {
        if let Err(e) = r {
            tell_fmt!("error: {e}");
            code = 2;
        }
    };
    if let Some(dir) = &o.report {
        write_err(
            gearlab::write_difference_report(&tests, dir).map(|p| tell_fmt!("difference report: {}", p.display())),
        );
    }
    if let Some(f) = &o.junit {
        write_err(gearlab::write_junit(&tests, f));
    }
    if o.accept {
        let accepted = accept_all(&tests, o.quiet);
        code = if code == 2 { 2 } else { accepted };
    } else if !o.quiet {
        let n = |st: Status| tests.iter().filter(|t| t.status() == st).count();
        tell_fmt!(
            "{} specs: {} hold, {} moved, {} without a golden report, {} errors",
            tests.len(),
            n(Status::Holds),
            n(Status::Moved),
            n(Status::NoGolden),
            n(Status::Error)
        );
    }
    if o.json {
        say(&serde_json::to_string_pretty(&gearlab::report::regress::json_summary(&tests)).unwrap_or_default());
    }
    code
}

/// `gearlab completions SHELL` (`Some`) and `gearlab man` (`None`): generated from the same definitions.
fn generated(shell: Option<clap_complete::Shell>) -> Result<(), Error> {
    let mut out = Vec::new();
    let cmd = <Cli as clap::CommandFactory>::command();
    match shell {
        Some(sh) => clap_complete::generate(sh, &mut cmd.clone(), "gearlab", &mut out),
        None => clap_mangen::Man::new(cmd)
            .render(&mut out)
            .map_err(|e| Error::Usage(format!("cannot render the manual page: {e}")))?,
    }
    say(String::from_utf8_lossy(&out).trim_end());
    Ok(())
}

/// `gearlab publish`: every spec of a folder into reports/, then the gallery.
fn publish(specs: &std::path::Path, quiet: bool, no_fail: bool, stamp: bool) -> Result<(), Error> {
    let list = gearlab::specs_in(specs)?;
    gearlab::report::set_stamp(stamp);
    let mut first_err = None;
    let mut done = Vec::new();
    for s in &list {
        match run_one(s, None, Opts { quiet, json: false, max_memory: None }) {
            Ok(summary) => {
                if let Err(e) = verdict(&summary, no_fail) {
                    tell(&format!("error: {}: {e}", s.display()));
                    first_err.get_or_insert(e);
                }
                done.push((s.clone(), summary));
            }
            Err(e) => {
                tell(&format!("error: {e}"));
                first_err.get_or_insert(e);
            }
        }
    }
    let gallery = gearlab::write_gallery(&done)?;
    if !quiet {
        say(&gallery.display().to_string());
    }
    first_err.map_or(Ok(()), Err)
}

fn main() -> ExitCode {
    let cli = Cli::parse();
    let result = match cli.cmd {
        Cmd::Watch { spec, out, port, bind } => {
            return ExitCode::from(watch::watch(&spec, watch::WatchOpts { out, port, bind }));
        }
        Cmd::Completions { shell } => generated(Some(shell)),
        Cmd::Man => generated(None),
        Cmd::Test { paths, golden, accept, report, junit, json, quiet } => {
            return ExitCode::from(test_cmd(paths, TestOpts { golden, accept, report, junit, json, quiet }));
        }
        Cmd::Run { spec, out, quiet, shard: Some(shard), .. } => {
            gearlab::progress::set_quiet(quiet);
            gearlab::parse_shard(&shard).and_then(|(k, n)| gearlab::run_shard(&spec, k, n, out.as_deref())).map(|f| {
                if !quiet {
                    say(&f.display().to_string());
                }
            })
        }
        Cmd::Run { spec, out, quiet, no_fail, json, max_memory, stamp, shard: None } => {
            gearlab::report::set_stamp(stamp);
            run_one(&spec, out.as_deref(), Opts { quiet, json, max_memory }).and_then(|s| verdict(&s, no_fail))
        }
        Cmd::Merge { out, spec, parts, quiet } => {
            gearlab::progress::set_quiet(quiet);
            gearlab::merge(&out, &spec, &parts).and_then(|s| {
                if !quiet {
                    say(&s.out.join("index.html").display().to_string());
                }
                verdict(&s, false)
            })
        }
        Cmd::New { name } => gearlab::new_spec(&name).map(|(p, schema)| {
            say(&p.display().to_string());
            if let Some(s) = schema {
                tell(&format!("wrote {} (the schema its first line names, for editor completion)", s.display()));
            }
            tell(&format!("wrote {}; run it with `gearlab run {}`", p.display(), p.display()));
        }),
        Cmd::Schema { results } => {
            say(&if results { gearlab::results_schema() } else { gearlab::schema() });
            Ok(())
        }
        Cmd::Inspect { file, json } => gearlab::recording::inspect::inspect(&file).map(|i| {
            if json {
                say(&serde_json::to_string_pretty(&i).unwrap_or_default());
            } else {
                say(gearlab::recording::inspect::text(&i).trim_end());
            }
        }),
        Cmd::Validate { spec } => gearlab::plan(&spec).map(|p| {
            for w in &p.warnings {
                tell(&format!("warning: {w}"));
            }
            say(&format!("{}: valid ({} analyses)", spec.display(), p.analyses.len()));
        }),
        Cmd::Publish { specs, quiet, no_fail, stamp } => publish(&specs, quiet, no_fail, stamp),
    };
    match result {
        Ok(()) => ExitCode::SUCCESS,
        Err(e) => {
            if !matches!(e, Error::AnalysesFailed(_) | Error::ExpectationsFailed(_)) {
                tell(&format!("error: {e}"));
            }
            ExitCode::from(code(&e))
        }
    }
}
