//! The `gearlab` command line: parses arguments, calls the library, prints errors, chooses the exit code.

use clap::{Parser, Subcommand};
use gearlab::error::Error;
use std::path::PathBuf;
use std::process::ExitCode;

/// Planetary-gear vibration experiments: YAML spec in, HTML report out.
#[derive(Parser)]
#[command(name = "gearlab", version, about)]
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
        /// Compute only shard K of N (0 ≤ K < N) of every `study` and write a partial result
        /// (part-K-of-N.json, into --out or <report folder>-parts); combine them with `gearlab merge`.
        #[arg(long, value_name = "K/N")]
        shard: Option<String>,
    },
    /// Combine the partial results of `run --shard K/N` into the report a single run gives.
    Merge {
        /// Output folder of the report.
        out: PathBuf,
        /// The partial results, every shard exactly once.
        #[arg(required = true)]
        parts: Vec<PathBuf>,
        /// Print nothing but errors.
        #[arg(long, short)]
        quiet: bool,
    },
    /// Parse and check a spec without computing anything.
    Validate {
        /// The spec file.
        spec: PathBuf,
    },
    /// Regenerate the report of every spec in a folder (default specs/) into reports/.
    Publish {
        /// The specs folder.
        #[arg(default_value = "specs")]
        specs: PathBuf,
        /// Print nothing but errors.
        #[arg(long, short)]
        quiet: bool,
    },
}

/// Exit codes: 0 success, 1 an analysis failed (report written), 2 invalid spec, 3 I/O or internal error.
fn code(e: &Error) -> u8 {
    match e {
        Error::Spec(_) | Error::Usage(_) => 2,
        Error::AnalysesFailed(_) => 1,
        _ => 3,
    }
}

fn run_one(spec: &std::path::Path, out: Option<&std::path::Path>, quiet: bool) -> Result<(), Error> {
    gearlab::progress::set_quiet(quiet);
    let t = std::time::Instant::now();
    let s = gearlab::run(spec, out)?;
    if !quiet {
        for a in &s.report.analyses {
            match &a.result {
                Ok(_) => eprintln!("  ok      {} ({})", a.id, a.kind),
                Err(e) => eprintln!("  FAILED  {} ({}): {e}", a.id, a.kind),
            }
        }
        eprintln!("{}: {} analyses in {:.2} s", spec.display(), s.report.analyses.len(), t.elapsed().as_secs_f64());
        println!("{}", s.out.join("index.html").display());
    }
    if s.failed > 0 {
        return Err(Error::AnalysesFailed(s.failed));
    }
    Ok(())
}

fn main() -> ExitCode {
    let cli = Cli::parse();
    let result = match cli.cmd {
        Cmd::Run { spec, out, quiet, shard: Some(shard) } => {
            gearlab::progress::set_quiet(quiet);
            gearlab::parse_shard(&shard).and_then(|(k, n)| gearlab::run_shard(&spec, k, n, out.as_deref())).map(|f| {
                if !quiet {
                    println!("{}", f.display());
                }
            })
        }
        Cmd::Run { spec, out, quiet, shard: None } => run_one(&spec, out.as_deref(), quiet),
        Cmd::Merge { out, parts, quiet } => {
            gearlab::progress::set_quiet(quiet);
            gearlab::merge(&out, &parts).and_then(|s| {
                if !quiet {
                    println!("{}", s.out.join("index.html").display());
                }
                if s.failed > 0 {
                    return Err(Error::AnalysesFailed(s.failed));
                }
                Ok(())
            })
        }
        Cmd::Validate { spec } => gearlab::plan(&spec).map(|p| {
            println!("{}: valid ({} analyses)", spec.display(), p.analyses.len());
        }),
        Cmd::Publish { specs, quiet } => gearlab::specs_in(&specs).and_then(|list| {
            let mut first_err = None;
            for s in list {
                if let Err(e) = run_one(&s, None, quiet) {
                    eprintln!("error: {e}");
                    first_err.get_or_insert(e);
                }
            }
            first_err.map_or(Ok(()), Err)
        }),
    };
    match result {
        Ok(()) => ExitCode::SUCCESS,
        Err(e) => {
            if !matches!(e, Error::AnalysesFailed(_)) {
                eprintln!("error: {e}");
            }
            ExitCode::from(code(&e))
        }
    }
}
