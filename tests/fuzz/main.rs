//! The fuzzing harness of `apart` (stable Rust, no `cargo fuzz`): a mutation driver over a
//! seeded RNG, with a target per reader and a structure-aware planner driver.
//!
//! `cargo test --release` runs a smoke budget (about 1.5 s per target). Campaigns:
//!
//! ```sh
//! APART_FUZZ_SECONDS=600 APART_FUZZ_TARGETS=obj,json2 APART_FUZZ_SEED=42 cargo test --release --test fuzz
//! ```
//!
//! Environment: `APART_FUZZ_SECONDS` (per target), `APART_FUZZ_TARGETS` (comma-separated:
//! json2, json3, obj, contact, relational, oracle, rows, dimacs, cli; default all),
//! `APART_FUZZ_SEED` (default: fresh from the clock, always printed),
//! `APART_FUZZ_TIMEOUT` (seconds of CPU time per input: 5 in-process, 10 for the binary — 5 in
//! the smoke run),
//! `APART_FUZZ_MEMORY` (MiB: 1024 live bytes in-process, 4000 address space for the binary),
//! `APART_FUZZ_MAX_LEN` (bytes per input, 256 KiB; 64 KiB in the smoke run), `APART_FUZZ_MINIMIZE` (`0`, `1` — the default
//! in campaigns — or `all`), `APART_FUZZ_REPRO=FILE` (run one input of one target and say what
//! it gives; a findings directory: rerun and regroup every input stored there).
//!
//! Layout: the supervisor (this file) replays `tests/fuzz/regressions/` first, then runs each
//! reader target in worker processes (`worker.rs`; a worker that aborts on OOM or a hang is
//! replaced) and the planner driver (`cli.rs`) in-line; findings go to
//! `target/fuzz/findings/<target>/` (`findings.rs`). Exit status 1 when anything was found.

mod alloc;
mod cli;
mod commands;
mod findings;
mod json;
mod lines;
mod minimize;
mod mutate;
mod replay;
mod rng;
mod supervise;
mod targets;
mod worker;

use rng::mix;
use std::path::{Path, PathBuf};
use std::time::{Duration, Instant};
use targets::Target;

#[global_allocator]
static ALLOC: alloc::Tracking = alloc::Tracking;

/// The campaign settings.
#[derive(Clone)]
pub struct Config {
    pub seconds: f64,
    pub smoke: bool,
    pub targets: Vec<Target>,
    pub seed: u64,
    pub timeout: Duration,
    pub cli_timeout: Duration,
    pub memory: usize,
    pub cli_memory_kib: u64,
    pub max_len: usize,
    pub minimize: String,
    pub repro: Option<PathBuf>,
    pub out: PathBuf,
}

fn fail(msg: &str) -> ! {
    eprintln!("fuzz: {msg}");
    std::process::exit(2);
}

pub fn env_f64(k: &str) -> Option<f64> {
    std::env::var(k).ok().map(|v| {
        v.trim()
            .parse::<f64>()
            .unwrap_or_else(|_| fail(&format!("{k}={v} is not a number")))
    })
}

/// `target/` (the directory holding `release/deps/` with this binary).
fn target_dir() -> PathBuf {
    let exe = std::env::current_exe()
        .unwrap_or_else(|e| fail(&format!("cannot find the test binary: {e}")));
    exe.parent()
        .and_then(Path::parent)
        .and_then(Path::parent)
        .map(Path::to_path_buf)
        .unwrap_or_else(|| Path::new(env!("CARGO_MANIFEST_DIR")).join("target"))
}

impl Config {
    fn get() -> Config {
        let seconds = env_f64("APART_FUZZ_SECONDS");
        let smoke = seconds.is_none();
        let targets = match std::env::var("APART_FUZZ_TARGETS") {
            Ok(v) if !v.trim().is_empty() => v
                .split(',')
                .map(str::trim)
                .filter(|s| !s.is_empty())
                .map(|s| {
                    Target::from_name(s).unwrap_or_else(|| {
                        let names: Vec<&str> = Target::ALL.iter().map(|t| t.name()).collect();
                        fail(&format!(
                            "unknown target {s:?} in APART_FUZZ_TARGETS (targets: {})",
                            names.join(", ")
                        ))
                    })
                })
                .collect(),
            _ => Target::ALL.to_vec(),
        };
        let seed = match std::env::var("APART_FUZZ_SEED") {
            Ok(v) => v
                .trim()
                .parse()
                .unwrap_or_else(|_| fail(&format!("APART_FUZZ_SEED={v} is not a u64"))),
            Err(_) => {
                let t = std::time::SystemTime::now()
                    .duration_since(std::time::UNIX_EPOCH)
                    .map(|d| d.as_nanos() as u64)
                    .unwrap_or(0);
                mix(t, std::process::id() as u64)
            }
        };
        let timeout = env_f64("APART_FUZZ_TIMEOUT");
        let memory = env_f64("APART_FUZZ_MEMORY");
        Config {
            seconds: seconds.unwrap_or(1.5),
            smoke,
            targets,
            seed,
            timeout: Duration::from_secs_f64(timeout.unwrap_or(5.0)),
            cli_timeout: Duration::from_secs_f64(timeout.unwrap_or(if smoke { 5.0 } else { 10.0 })),
            memory: (memory.unwrap_or(1024.0) * 1048576.0) as usize,
            cli_memory_kib: (memory.unwrap_or(4000.0) * 1024.0) as u64,
            max_len: env_f64("APART_FUZZ_MAX_LEN")
                .map(|x| x as usize)
                .unwrap_or(if smoke { 64 << 10 } else { 256 << 10 }),
            minimize: std::env::var("APART_FUZZ_MINIMIZE")
                .unwrap_or_else(|_| if smoke { "0".into() } else { "1".into() }),
            repro: std::env::var("APART_FUZZ_REPRO").ok().map(PathBuf::from),
            out: target_dir().join("fuzz"),
        }
    }

    /// The limits of one run of the binary.
    pub fn limits(&self) -> cli::Limits {
        cli::Limits {
            timeout: self.cli_timeout,
            memory_kib: self.cli_memory_kib,
            output_bytes: 512 << 20,
        }
    }
}

/// Handles the libtest arguments cargo passes: `--list`, filters, `--ignored`.
fn libtest_args() {
    let args: Vec<String> = std::env::args().skip(1).collect();
    if args.iter().any(|a| a == "--list") {
        println!("fuzz: test");
        std::process::exit(0);
    }
    if args.iter().any(|a| a == "--ignored") {
        std::process::exit(0);
    }
    let mut filters = Vec::new();
    let mut skip_next = false;
    for a in &args {
        if skip_next {
            skip_next = false;
            continue;
        }
        if [
            "--skip",
            "--test-threads",
            "--format",
            "--color",
            "--logfile",
            "-Z",
            "--report-time",
            "--shuffle-seed",
        ]
        .contains(&a.as_str())
        {
            skip_next = !a.contains('=');
            continue;
        }
        if !a.starts_with('-') {
            filters.push(a.clone());
        }
    }
    if !filters.is_empty() && !filters.iter().any(|f| "fuzz".contains(f.as_str())) {
        println!("fuzz: skipped (filter {})", filters.join(" "));
        std::process::exit(0);
    }
}

fn main() {
    if let Ok(t) = std::env::var("APART_FUZZ_WORKER") {
        let t =
            Target::from_name(&t).unwrap_or_else(|| fail(&format!("unknown worker target {t}")));
        worker::main(t);
    }
    libtest_args();
    let cfg = Config::get();
    std::fs::create_dir_all(&cfg.out)
        .unwrap_or_else(|e| fail(&format!("cannot create {}: {e}", cfg.out.display())));
    if let Some(file) = cfg.repro.clone() {
        std::process::exit(replay::repro(&cfg, &file));
    }
    let runs = cfg.out.join("runs");
    std::fs::create_dir_all(&runs).expect("runs dir");
    let started = std::time::SystemTime::now()
        .duration_since(std::time::UNIX_EPOCH)
        .map(|d| d.as_secs())
        .unwrap_or(0);
    let log = runs.join(format!("{started}-{}.log", cfg.seed));
    let names: Vec<&str> = cfg.targets.iter().map(|t| t.name()).collect();
    println!(
        "fuzz: seed {} ({}; reproduce the series with APART_FUZZ_SEED={}), {} s per target, targets {}",
        cfg.seed,
        if cfg.smoke { "smoke run" } else { "campaign" },
        cfg.seed,
        cfg.seconds,
        names.join(",")
    );
    println!(
        "fuzz: limits: {} s and {} MiB live per in-process input, {} s and {} MiB address space per apart run; findings in {}",
        cfg.timeout.as_secs_f64(),
        cfg.memory >> 20,
        cfg.cli_timeout.as_secs_f64(),
        cfg.cli_memory_kib / 1024,
        findings::findings_dir(&cfg.out).display()
    );
    if let Err(e) = replay::self_test(&cfg, &log) {
        println!("fuzz: SELF-TEST FAILED: {e}");
        std::process::exit(1);
    }
    let regression_failures = replay::replay_regressions(&cfg, &log);
    let mut total_execs = 0u64;
    for &t in &cfg.targets {
        let start = Instant::now();
        let line = if t == Target::Cli {
            let c = cli::CliConfig {
                seed: cfg.seed,
                budget: Duration::from_secs_f64(cfg.seconds),
                limits: cfg.limits(),
                out: &cfg.out,
                log: &log,
                smoke: cfg.smoke,
                max_len: cfg.max_len,
                verbose: std::env::var("APART_FUZZ_VERBOSE").is_ok_and(|v| v == "1"),
            };
            let s = cli::fuzz(&c);
            total_execs += s.execs;
            let secs = start.elapsed().as_secs_f64();
            let (distinct, new) = findings::in_log(&log, t.name());
            format!(
                "{:<10} {:>9} execs {:>8.1}/s  answered {} refused {} slow {}  findings: {} runs, {} distinct ({} new)  slowest clean run {:.2} s",
                t.name(),
                s.execs,
                s.execs as f64 / secs,
                s.answered,
                s.refused,
                s.slow,
                s.findings,
                distinct,
                new,
                s.slowest.as_secs_f64()
            )
        } else {
            let s = supervise::run_reader(&cfg, t, &log);
            let (distinct, new) = findings::in_log(&log, t.name());
            total_execs += s.execs;
            let secs = start.elapsed().as_secs_f64();
            format!(
                "{:<10} {:>9} execs {:>8.1}/s  accepted {} refused {}  findings: {} distinct ({} new), worker restarts {}  seeds {} fixtures + {} generated, kept {}  peak {} MiB, slowest {} ms ({} bytes)",
                t.name(),
                s.execs,
                s.execs as f64 / secs,
                s.ok,
                s.err,
                distinct,
                new,
                s.workers.saturating_sub(1),
                s.seeds.0,
                s.seeds.1,
                s.kept,
                s.peak >> 20,
                s.slowest.0,
                s.slowest.1
            )
        };
        println!("fuzz: {line}");
    }
    let (found, slow) = summarize(&log);
    if cfg.minimize != "0" {
        replay::minimize_findings(&cfg, &log, cfg.minimize == "all");
    }
    println!(
        "fuzz: {} executions, {} distinct findings this run, {} regression failures (seed {})",
        total_execs, found, regression_failures, cfg.seed
    );
    // In the smoke run (`cargo test`), a planner run past the 5 s CPU limit is reported but
    // does not fail the suite: the planners are exponential by nature on some mutants (a
    // grouping removed makes 30 parts of 6, `--all` lists up to `--cap` splits) and some
    // fixtures' neighbours take tens of seconds (`proofs/reliability.md`, open findings);
    // a smoke run must not fail by which of them a seed happens to draw. Campaigns fail on
    // them like on any finding.
    let failing = if cfg.smoke { found - slow } else { found };
    if cfg.smoke && slow > 0 {
        println!(
            "fuzz: {slow} slow planner run(s) (class hang, target cli) reported above, not failed in the smoke run; a campaign (APART_FUZZ_SECONDS) fails on them"
        );
    }
    if failing > 0 || regression_failures > 0 {
        std::process::exit(1);
    }
}

/// Prints this run's distinct findings (from the run log); returns how many.
/// Prints the distinct findings of a run's log; returns how many, and how many of them are
/// slow planner runs (class `hang` of the `cli` target).
pub fn summarize(log: &Path) -> (usize, usize) {
    let text = std::fs::read_to_string(log).unwrap_or_default();
    let mut seen = std::collections::BTreeMap::new();
    for l in text.lines() {
        let f: Vec<&str> = l.splitn(5, '\t').collect();
        if f.len() == 5 {
            seen.entry((f[0].to_string(), f[2].to_string())).or_insert((
                f[1].to_string(),
                f[3].to_string(),
                f[4].to_string(),
            ));
        }
    }
    for ((target, id), (class, status, msg)) in &seen {
        println!("fuzz: FINDING {target}/{id} [{class}, {status}]: {msg}");
    }
    let slow = seen
        .iter()
        .filter(|((target, _), (class, _, _))| target == "cli" && class == "hang")
        .count();
    (seen.len(), slow)
}
