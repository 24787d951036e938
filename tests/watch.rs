//! `gearlab watch`: the page is served on loopback with live reload, a save reruns only the analyses whose
//! entry changed and rewrites the page within 2 s, a headless Chromium page connected to it reloads, an
//! error is shown located in the page and the next good save recovers, a deleted spec is said, and a port
//! in use is a clear error.

use std::io::{Read, Write};
use std::path::{Path, PathBuf};
use std::process::{Child, Command, Stdio};
use std::time::{Duration, Instant};

mod common;

struct Watch {
    child: Child,
    log: PathBuf,
    port: u16,
}

impl Drop for Watch {
    fn drop(&mut self) {
        let _ = self.child.kill();
        let _ = self.child.wait();
    }
}

fn free_port() -> u16 {
    std::net::TcpListener::bind("127.0.0.1:0").unwrap().local_addr().unwrap().port()
}

fn get(port: u16, path: &str) -> Option<String> {
    let mut s = std::net::TcpStream::connect(("127.0.0.1", port)).ok()?;
    s.set_read_timeout(Some(Duration::from_secs(5))).ok()?;
    write!(s, "GET {path} HTTP/1.1\r\nHost: 127.0.0.1\r\nConnection: close\r\n\r\n").ok()?;
    let mut r = String::new();
    s.read_to_string(&mut r).ok()?;
    r.split_once("\r\n\r\n").map(|(_, b)| b.to_string())
}

fn version(port: u16) -> u64 {
    get(port, "/__gearlab/version").and_then(|v| v.trim().parse().ok()).unwrap_or(0)
}

fn until(what: &str, secs: f64, mut ok: impl FnMut() -> bool) -> f64 {
    let t = Instant::now();
    while t.elapsed().as_secs_f64() < secs {
        if ok() {
            return t.elapsed().as_secs_f64();
        }
        std::thread::sleep(Duration::from_millis(40));
    }
    panic!("{what}: not within {secs} s");
}

fn start(dir: &Path, spec: &str) -> Watch {
    let port = free_port();
    let log = dir.join("watch.log");
    let child = Command::new(env!("CARGO_BIN_EXE_gearlab"))
        .current_dir(dir)
        .env("GEARLAB_WATCH_TRACE", "1")
        .args(["watch", spec, "--out", "report", "--port", &port.to_string()])
        .stdout(Stdio::null())
        .stderr(std::fs::File::create(&log).unwrap())
        .spawn()
        .unwrap();
    let w = Watch { child, log, port };
    until("the first run", 20.0, || version(w.port) >= 1);
    w
}

impl Watch {
    fn log(&self) -> String {
        std::fs::read_to_string(&self.log).unwrap_or_default()
    }
}

fn edit(path: &Path, from: &str, to: &str) {
    let text = std::fs::read_to_string(path).unwrap();
    assert!(text.contains(from), "{from}");
    std::fs::write(path, text.replacen(from, to, 1)).unwrap();
}

#[test]
fn a_save_reruns_the_changed_analysis_and_the_page_follows_errors_included() {
    let t = tempfile::tempdir().unwrap();
    let d = t.path();
    std::fs::copy("specs/test-rig-speed.yaml", d.join("spec.yaml")).unwrap();
    let w = start(d, "spec.yaml");
    // The page served carries the reload script; the report on disk does not.
    let page = get(w.port, "/").unwrap();
    assert!(page.contains("gearlab watch: live reload") && page.contains("<svg"), "{}", &page[..page.len().min(400)]);
    let disk = std::fs::read_to_string(d.join("report/index.html")).unwrap();
    assert!(!disk.contains("live reload") && disk.matches("<script").count() == 1, "on disk only the datatip script");
    assert!(get(w.port, "/results.json").unwrap().contains("\"gearlab_version\""));
    assert!(
        get(w.port, "/../spec.yaml").is_none_or(|b| b.contains("not found")),
        "nothing outside the report is served"
    );
    assert!(w.log().contains("5 of 5 analyses rerun"), "{}", w.log());
    // An edit of one analysis reruns that one only, and the page is rewritten within 2 s of the save.
    let v = version(w.port);
    edit(&d.join("spec.yaml"), "speeds_rpm: [500, 1000, 2000]", "speeds_rpm: [500, 1000, 1800]");
    let took = until("the rerun after a save", 2.0, || version(w.port) > v);
    assert!(took < 2.0);
    until("the new page on disk", 2.0, || std::fs::read_to_string(d.join("report/index.html")).unwrap() != disk);
    assert!(w.log().contains("1 of 5 analyses rerun"), "{}", w.log());
    // A bad edit: the page shows the located error; the next good save recovers.
    let v = version(w.port);
    edit(&d.join("spec.yaml"), "kind: damping_vs_speed", "kind: damping_vs_sped");
    until("the error", 2.0, || version(w.port) > v);
    let page = get(w.port, "/").unwrap();
    assert!(
        page.contains("gearlab-error") && page.contains("spec.yaml:") && page.contains("damping_vs_sped"),
        "{page}"
    );
    assert!(page.contains("gearlab watch: live reload"));
    let v = version(w.port);
    edit(&d.join("spec.yaml"), "kind: damping_vs_sped", "kind: damping_vs_speed");
    until("the recovery", 2.0, || version(w.port) > v);
    assert!(!get(w.port, "/").unwrap().contains("gearlab-error"));
    assert!(w.log().contains("0 of 5 analyses rerun"), "nothing changed since the last good run: {}", w.log());
    // A deleted spec is said, and watching goes on.
    let v = version(w.port);
    std::fs::remove_file(d.join("spec.yaml")).unwrap();
    until("the deletion", 2.0, || version(w.port) > v);
    assert!(get(w.port, "/").unwrap().contains("was deleted or renamed"));
    let v = version(w.port);
    std::fs::copy("specs/test-rig-speed.yaml", d.join("spec.yaml")).unwrap();
    until("the spec back", 5.0, || version(w.port) > v);
    assert!(!get(w.port, "/").unwrap().contains("gearlab-error"));
}

#[test]
fn a_port_in_use_is_a_clear_error() {
    let busy = std::net::TcpListener::bind("127.0.0.1:0").unwrap();
    let port = busy.local_addr().unwrap().port();
    let o = Command::new(env!("CARGO_BIN_EXE_gearlab"))
        .args(["watch", "specs/test-rig.yaml", "--port", &port.to_string()])
        .output()
        .unwrap();
    let err = String::from_utf8_lossy(&o.stderr);
    assert_eq!(o.status.code(), Some(2), "{err}");
    assert!(err.contains(&format!("port {port}")) && err.contains("--port"), "{err}");
}

#[test]
fn a_headless_chromium_page_reloads_after_a_save() {
    let Some(bin) = common::browser_or_skip() else { return };
    let t = tempfile::tempdir().unwrap();
    let d = t.path();
    std::fs::copy("specs/test-rig.yaml", d.join("spec.yaml")).unwrap();
    let w = start(d, "spec.yaml");
    let loads = |w: &Watch| w.log().lines().filter(|l| *l == "watch: GET /").count();
    let mut browser = Command::new(bin)
        .args(["--headless", "--no-sandbox", "--disable-gpu", "--no-first-run", "--disable-quic"])
        .args(["--disable-background-networking", "--disable-component-update", "--disable-sync"])
        .arg(format!("--user-data-dir={}", d.join("profile").display()))
        .arg("--remote-debugging-port=0")
        .arg(format!("http://127.0.0.1:{}/", w.port))
        .stdout(Stdio::null())
        .stderr(Stdio::null())
        .spawn()
        .unwrap();
    let result = std::panic::catch_unwind(std::panic::AssertUnwindSafe(|| {
        until("the page loaded and polling", 30.0, || {
            loads(&w) >= 1 && w.log().matches("watch: GET /__gearlab/version").count() >= 3
        });
        let before = loads(&w);
        let text = std::fs::read_to_string(d.join("spec.yaml")).unwrap();
        std::fs::write(d.join("spec.yaml"), text.replacen("title:", "title: Edited —", 1)).unwrap();
        until("the browser reloading the page", 10.0, || loads(&w) > before);
    }));
    let _ = browser.kill();
    let _ = browser.wait();
    if let Err(e) = result {
        std::panic::resume_unwind(e);
    }
}
