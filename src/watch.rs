//! `gearlab watch SPEC`: reruns the spec on every save of it or of a data file it reads, rerunning only the
//! analyses whose inputs changed ([`gearlab::run_cached`]), and serves the report on a loopback address
//! with live reload: each page served gets a small script that asks the server for the report's version
//! twice a second and reloads when it changes. The report on disk stays as `run` writes it (with its
//! datatip script, without the reload); an error (a bad edit, a deleted spec) is shown in the page and on
//! the terminal, and the next good save recovers. A module of the command line, not of the library.

use std::path::{Path, PathBuf};
use std::sync::{Arc, Mutex};
use std::time::{Duration, Instant};

/// The live state the server shows.
struct State {
    /// Bumped on every rerun (good or bad): what the pages poll.
    version: u64,
    /// The last rerun's error, shown instead of the report.
    error: Option<String>,
}

/// Options of `gearlab watch`.
pub struct WatchOpts {
    pub out: Option<PathBuf>,
    pub port: u16,
    pub bind: String,
}

const RELOAD: &str = r#"<script>/* gearlab watch: live reload */(function(){var v=null;function poll(){fetch("/__gearlab/version",{cache:"no-store"}).then(function(r){return r.text()}).then(function(t){if(v===null){v=t}else if(t!==v){location.reload()}}).catch(function(){}).finally(function(){setTimeout(poll,500)})}poll()})();</script>"#;

fn escape(s: &str) -> String {
    s.replace('&', "&amp;").replace('<', "&lt;").replace('>', "&gt;").replace('"', "&quot;")
}

fn error_page(spec: &Path, e: &str) -> String {
    format!(
        "<!DOCTYPE html><html lang=\"en\"><head><meta charset=\"utf-8\"><meta name=\"viewport\" content=\"width=device-width, initial-scale=1\">\
         <title>gearlab watch: error in {spec}</title><style>body{{font:16px/1.5 system-ui,sans-serif;max-width:60rem;margin:2rem auto;padding:0 1rem}}\
         pre{{background:#fff4f2;border-left:4px solid #b42318;padding:.8rem;white-space:pre-wrap;overflow-wrap:anywhere}}</style></head><body>\
         <h1>The spec has an error</h1><p><code>{spec}</code> could not be run; the page reloads when it is saved again.</p>\
         <pre class=\"gearlab-error\">{msg}</pre>{RELOAD}</body></html>",
        spec = escape(&spec.display().to_string()),
        msg = escape(e),
    )
}

fn content_type(path: &str) -> &'static str {
    match path.rsplit('.').next().unwrap_or("") {
        "html" => "text/html; charset=utf-8",
        "svg" => "image/svg+xml",
        "css" => "text/css; charset=utf-8",
        "json" => "application/json",
        "csv" => "text/csv; charset=utf-8",
        "png" => "image/png",
        "txt" | "yaml" | "yml" => "text/plain; charset=utf-8",
        _ => "application/octet-stream",
    }
}

/// `%XX` decoded (a path with anything else undecodable is refused by returning `None`).
fn decode(p: &str) -> Option<String> {
    let b = p.as_bytes();
    let mut out = Vec::with_capacity(b.len());
    let mut i = 0;
    while i < b.len() {
        if b[i] == b'%' {
            let h = std::str::from_utf8(b.get(i + 1..i + 3)?).ok()?;
            out.push(u8::from_str_radix(h, 16).ok()?);
            i += 3;
        } else {
            out.push(b[i]);
            i += 1;
        }
    }
    String::from_utf8(out).ok()
}

fn respond(req: tiny_http::Request, state: &Mutex<State>, spec: &Path, out: &Path, trace: bool) {
    let url = req.url().split(['?', '#']).next().unwrap_or("/").to_string();
    if trace {
        eprintln!("watch: GET {url}");
    }
    let header = |v: &str| tiny_http::Header::from_bytes("Content-Type", v).ok();
    let reply = |req: tiny_http::Request, code: u16, body: Vec<u8>, ty: &str| {
        let mut r = tiny_http::Response::from_data(body).with_status_code(code);
        if let Some(h) = header(ty) {
            r.add_header(h);
        }
        if let Ok(h) = tiny_http::Header::from_bytes("Cache-Control", "no-store") {
            r.add_header(h);
        }
        let _ = req.respond(r);
    };
    let (version, error) = match state.lock() {
        Ok(s) => (s.version, s.error.clone()),
        Err(_) => return reply(req, 500, b"internal error".to_vec(), "text/plain"),
    };
    if url == "/__gearlab/version" {
        return reply(req, 200, version.to_string().into_bytes(), "text/plain");
    }
    let rel = match url.trim_start_matches('/') {
        "" => "index.html".to_string(),
        r => match decode(r) {
            Some(r) => r,
            None => return reply(req, 404, b"not found".to_vec(), "text/plain"),
        },
    };
    if rel == "index.html" {
        if let Some(e) = error {
            return reply(req, 200, error_page(spec, &e).into_bytes(), "text/html; charset=utf-8");
        }
    }
    match gearlab::report::read_report_file(out, &rel) {
        Some(body) if rel.ends_with(".html") => {
            let page = String::from_utf8_lossy(&body);
            let page = match page.rfind("</body>") {
                Some(i) => format!("{}{RELOAD}{}", &page[..i], &page[i..]),
                None => format!("{page}{RELOAD}"),
            };
            reply(req, 200, page.into_bytes(), content_type(&rel))
        }
        Some(body) => reply(req, 200, body, content_type(&rel)),
        None => reply(req, 404, b"not found".to_vec(), "text/plain"),
    }
}

/// One rerun: the state updated and a line on the terminal.
fn rerun(spec: &Path, out: &Path, cache: &mut gearlab::Cache, state: &Mutex<State>, url: &str) -> Vec<PathBuf> {
    let t = Instant::now();
    let (error, inputs) = if !spec.exists() {
        let e =
            format!("{}: the spec was deleted or renamed; gearlab watch waits for it to appear again", spec.display());
        (Some(e), vec![spec.to_path_buf()])
    } else {
        match gearlab::run_cached(spec, out, cache) {
            Ok(r) => {
                for w in &r.summary.warnings {
                    eprintln!("warning: {w}");
                }
                let n = r.summary.report.analyses.len();
                eprintln!(
                    "{}: {} of {n} analyses rerun in {:.2} s ({} failed) → {url}",
                    spec.display(),
                    r.computed.len(),
                    t.elapsed().as_secs_f64(),
                    r.summary.failed
                );
                (None, r.inputs)
            }
            Err(e) => {
                eprintln!("error: {e}");
                (Some(e.to_string()), Vec::new())
            }
        }
    };
    if let Ok(mut s) = state.lock() {
        s.version += 1;
        s.error = error;
    }
    inputs
}

/// The folders to watch (non-recursively) for a set of files.
fn folders(files: &[PathBuf]) -> Vec<PathBuf> {
    let mut v: Vec<PathBuf> = Vec::new();
    for f in files {
        let abs = std::path::absolute(f).unwrap_or_else(|_| f.clone());
        let d = abs.parent().map(Path::to_path_buf).unwrap_or_else(|| PathBuf::from("."));
        if !v.contains(&d) {
            v.push(d);
        }
    }
    v
}

fn same(a: &Path, b: &Path) -> bool {
    let abs = |p: &Path| std::path::absolute(p).unwrap_or_else(|_| p.to_path_buf());
    abs(a) == abs(b)
}

/// Runs `gearlab watch` until interrupted; returns an exit code when it cannot start.
pub fn watch(spec: &Path, o: WatchOpts) -> u8 {
    let out = o.out.clone().unwrap_or_else(|| gearlab::default_out(spec));
    let addr = format!("{}:{}", o.bind, o.port);
    let server = match tiny_http::Server::http(&addr) {
        Ok(s) => Arc::new(s),
        Err(e) => {
            let why = if e.to_string().contains("in use") {
                format!("port {} on {} is in use (another `gearlab watch`, or another server); choose another with `--port`", o.port, o.bind)
            } else {
                format!("cannot listen on {addr}: {e}")
            };
            eprintln!("error: {why}");
            return 2;
        }
    };
    let host = if o.bind.contains(':') { format!("[{}]", o.bind) } else { o.bind.clone() };
    let url = format!("http://{host}:{}/", o.port);
    let state = Arc::new(Mutex::new(State { version: 0, error: None }));
    let trace = std::env::var_os("GEARLAB_WATCH_TRACE").is_some();
    {
        let (server, state, spec, out) = (server.clone(), state.clone(), spec.to_path_buf(), out.clone());
        std::thread::spawn(move || {
            for req in server.incoming_requests() {
                respond(req, &state, &spec, &out, trace);
            }
        });
    }
    gearlab::progress::set_quiet(true);
    let mut cache = gearlab::Cache::default();
    eprintln!("gearlab watch: serving {} on {url} (Ctrl-C stops)", out.display());
    let mut inputs = rerun(spec, &out, &mut cache, &state, &url);
    let (tx, rx) = std::sync::mpsc::channel();
    let mut debouncer = match notify_debouncer_full::new_debouncer(Duration::from_millis(150), None, tx) {
        Ok(d) => d,
        Err(e) => {
            eprintln!("error: cannot watch files: {e}");
            return 3;
        }
    };
    let mut watched: Vec<PathBuf> = Vec::new();
    loop {
        let mut want = folders(&inputs);
        want.extend(folders(&[spec.to_path_buf()]));
        for d in want.iter().filter(|d| !watched.contains(d)) {
            if let Err(e) = debouncer.watch(d, notify::RecursiveMode::NonRecursive) {
                eprintln!("warning: cannot watch {}: {e}", d.display());
            }
        }
        watched = want;
        let Ok(events) = rx.recv() else { return 0 };
        let touched = |evs: &notify_debouncer_full::DebounceEventResult| match evs {
            Ok(evs) => {
                evs.iter().flat_map(|e| e.paths.iter()).any(|p| same(p, spec) || inputs.iter().any(|i| same(p, i)))
            }
            Err(_) => false,
        };
        let mut hit = touched(&events);
        // Everything that arrives within the debounce window belongs to the same save.
        while let Ok(more) = rx.recv_timeout(Duration::from_millis(50)) {
            hit |= touched(&more);
        }
        if hit {
            let again = rerun(spec, &out, &mut cache, &state, &url);
            if !again.is_empty() {
                inputs = again;
            }
        }
    }
}
