//! The supervisor side of the reader targets: worker processes, their deaths, one-input runs.

use crate::targets::Target;
use crate::{Config, findings, rng::mix, worker};
use std::path::Path;
use std::process::{Command, Stdio};
use std::time::{Duration, Instant};

#[derive(Default)]
pub struct ReaderStats {
    pub execs: u64,
    pub ok: u64,
    pub err: u64,
    pub workers: u64,
    pub kept: u64,
    pub peak: usize,
    pub seeds: (u64, u64),
    pub slowest: (u64, u64),
}

fn worker_command(cfg: &Config, t: Target, log: &Path) -> Command {
    let exe = std::env::current_exe().expect("the test binary");
    let mut c = Command::new(exe);
    c.env("APART_FUZZ_WORKER", t.name())
        .env("APART_FUZZ_RUN_SEED", cfg.seed.to_string())
        .env("APART_FUZZ_OUT_DIR", &cfg.out)
        .env("APART_FUZZ_LOG", log)
        .env("APART_FUZZ_TIMEOUT_MS", cfg.timeout.as_millis().to_string())
        .env("APART_FUZZ_MEMORY", cfg.memory.to_string())
        .env("APART_FUZZ_MAX_LEN", cfg.max_len.to_string())
        .stdin(Stdio::null());
    c
}

/// How a worker process died, as a finding class and description.
pub fn death(status: &std::process::ExitStatus, stderr: &str) -> (String, String) {
    use std::os::unix::process::ExitStatusExt;
    if let Some(l) = stderr.lines().find(|l| l.starts_with("FUZZ-HANG")) {
        return (
            "hang".into(),
            l.trim_start_matches("FUZZ-HANG ").to_string(),
        );
    }
    if stderr.contains("memory allocation of") {
        return (
            "oom".into(),
            "an allocation beyond the live-memory limit (memory allocation of N bytes failed)"
                .into(),
        );
    }
    if stderr.contains("overflowed its stack") {
        return ("stack-overflow".into(), "stack overflow".into());
    }
    let last = stderr
        .lines()
        .rev()
        .find(|l| !l.trim().is_empty())
        .unwrap_or("")
        .to_string();
    match status.signal() {
        Some(s) => ("abort".into(), format!("killed by signal {s}: {last}")),
        None => (
            "abort".into(),
            format!("exit code {:?}: {last}", status.code()),
        ),
    }
}

/// Waits for a worker with a hard deadline, and kills it when its state file shows no new
/// execution for `stall` (a hang the watchdog cannot see: in the harness, between inputs).
fn wait_until(
    child: &mut std::process::Child,
    limit: Duration,
    state: &Path,
    stall: Duration,
) -> (std::process::ExitStatus, bool) {
    let start = Instant::now();
    let mut last = (0u64, Instant::now());
    let mut checked = Instant::now();
    loop {
        if let Some(st) = child.try_wait().expect("wait") {
            return (st, false);
        }
        if checked.elapsed() > Duration::from_secs(1) {
            checked = Instant::now();
            let execs = worker::read_state(state).map(|s| s.0).unwrap_or(0);
            if execs != last.0 {
                last = (execs, Instant::now());
            }
        }
        if start.elapsed() > limit || last.1.elapsed() > stall {
            let _ = child.kill();
            return (child.wait().expect("wait after kill"), true);
        }
        std::thread::sleep(Duration::from_millis(
            if start.elapsed() < Duration::from_millis(100) {
                2
            } else {
                20
            },
        ));
    }
}

/// Runs a reader target for its budget in worker processes, replacing each that dies on
/// an input (after recording the input as a finding).
pub fn run_reader(cfg: &Config, t: Target, log: &Path) -> ReaderStats {
    let tmp = cfg.out.join("tmp");
    std::fs::create_dir_all(&tmp).expect("tmp dir");
    let state = tmp.join(format!("state-{}-{}", t.name(), std::process::id()));
    let out_path = tmp.join(format!("worker-{}-{}.out", t.name(), std::process::id()));
    let err_path = tmp.join(format!("worker-{}-{}.err", t.name(), std::process::id()));
    let budget = Duration::from_secs_f64(cfg.seconds);
    let start = Instant::now();
    let mut s = ReaderStats::default();
    let stream = mix(
        cfg.seed,
        Target::ALL.iter().position(|x| *x == t).unwrap_or(0) as u64 + 1,
    );
    loop {
        let left = budget.saturating_sub(start.elapsed());
        if s.workers > 0 && left.is_zero() {
            break;
        }
        let _ = std::fs::remove_file(&state);
        let mut c = worker_command(cfg, t, log);
        c.env("APART_FUZZ_WORKER_SEED", mix(stream, s.workers).to_string())
            .env("APART_FUZZ_WORKER_MS", left.as_millis().max(1).to_string())
            .env("APART_FUZZ_WORKER_STATE", &state)
            .env(
                "APART_FUZZ_WORKER_SEEDS",
                if s.workers == 0 { "1" } else { "0" },
            )
            .stdout(std::fs::File::create(&out_path).expect("worker stdout"))
            .stderr(std::fs::File::create(&err_path).expect("worker stderr"));
        let mut child = c.spawn().expect("spawn a worker");
        s.workers += 1;
        // the watchdog aborts an input after 4 × the limit of wall time; beyond that and a
        // margin for loading the corpus, the worker is stuck
        let stall = cfg.timeout * 4 + Duration::from_secs(30);
        let (status, killed) = wait_until(&mut child, left + stall, &state, stall);
        let out = std::fs::read_to_string(&out_path).unwrap_or_default();
        let err = std::fs::read_to_string(&err_path).unwrap_or_default();
        // lines a worker prints as it goes (so that a worker that dies still reports them)
        for l in out.lines() {
            let v: Vec<u64> = l
                .split('\t')
                .skip(1)
                .map(|x| x.parse().unwrap_or(0))
                .collect();
            if l.starts_with("SEEDS\t") && v.len() == 2 {
                s.seeds = (v[0], v[1]);
            }
            if l.starts_with("SLOWEST\t") && v.len() == 2 && v[0] > s.slowest.0 {
                s.slowest = (v[0], v[1]);
            }
        }
        if let Some(l) = out.lines().find(|l| l.starts_with("STATS\t")) {
            let v: Vec<u64> = l
                .split('\t')
                .skip(1)
                .map(|x| x.parse().unwrap_or(0))
                .collect();
            s.execs += v[0];
            s.ok += v[1];
            s.err += v[2];
            s.kept += v[4];
            s.peak = s.peak.max(v[5] as usize);
            if status.success() {
                continue;
            }
        }
        // the worker died on an input: find it in the state file
        let Some((execs, ok, errs, input, running)) = worker::read_state(&state) else {
            eprintln!(
                "fuzz: the {} worker died before running any input ({status}): {}",
                t.name(),
                err.trim()
            );
            let f = findings::Finding {
                target: t.name(),
                class: "harness",
                message: &format!("worker died at start: {}", err.lines().last().unwrap_or("")),
                input: b"",
                ext: "txt",
                seed: cfg.seed,
                args: None,
                extra: "",
            };
            let _ = findings::record(&cfg.out, log, &f);
            break;
        };
        s.execs += execs;
        s.ok += ok;
        s.err += errs;
        let (class, msg) = if killed && running {
            (
                "hang".to_string(),
                "the worker stopped answering".to_string(),
            )
        } else if killed {
            (
                "harness".to_string(),
                "the worker stopped answering between inputs".to_string(),
            )
        } else if !running {
            // not while an input ran: the harness itself (a mutation) failed
            (
                "harness".to_string(),
                format!("the worker died between inputs: {}", death(&status, &err).1),
            )
        } else {
            death(&status, &err)
        };
        let tail: Vec<&str> = err.lines().rev().take(3).collect();
        let extra = format!(
            "worker stderr: {}",
            tail.into_iter()
                .rev()
                .collect::<Vec<_>>()
                .join(" | ")
                .chars()
                .take(500)
                .collect::<String>()
        );
        let f = findings::Finding {
            target: t.name(),
            class: &class,
            message: &msg,
            input: &input,
            ext: t.ext(),
            seed: cfg.seed,
            args: None,
            extra: &extra,
        };
        if let Err(e) = findings::record(&cfg.out, log, &f) {
            eprintln!("fuzz: cannot record a finding: {e}");
        }
    }
    for p in [&state, &out_path, &err_path] {
        let _ = std::fs::remove_file(p);
    }
    s
}

/// Runs one input of a reader target in a fresh worker: the finding (class, message), if any.
pub fn run_one(cfg: &Config, t: Target, file: &Path, log: &Path) -> Option<(String, String)> {
    run_many(cfg, t, &[file.to_path_buf()], log).pop().flatten()
}

/// Runs inputs of a reader target in workers (one after the other; a worker that dies on
/// an input is replaced from the next one): the finding of each, if any.
pub fn run_many(
    cfg: &Config,
    t: Target,
    files: &[std::path::PathBuf],
    log: &Path,
) -> Vec<Option<(String, String)>> {
    let tmp = cfg.out.join("tmp");
    std::fs::create_dir_all(&tmp).expect("tmp dir");
    let tag = format!("{}-{}", t.name(), std::process::id());
    let list = tmp.join(format!("list-{tag}"));
    let state = tmp.join(format!("replay-state-{tag}"));
    let (out_path, err_path) = (
        tmp.join(format!("replay-{tag}.out")),
        tmp.join(format!("replay-{tag}.err")),
    );
    let text: Vec<String> = files
        .iter()
        .map(|f| {
            std::fs::canonicalize(f)
                .unwrap_or_else(|_| f.clone())
                .display()
                .to_string()
        })
        .collect();
    std::fs::write(&list, text.join("\n") + "\n").expect("write the list");
    let mut results: Vec<Option<(String, String)>> = vec![None; files.len()];
    let mut from = 0;
    while from < files.len() {
        let _ = std::fs::remove_file(&state);
        let mut c = worker_command(cfg, t, log);
        c.env("APART_FUZZ_WORKER_LIST", &list)
            .env("APART_FUZZ_WORKER_FROM", from.to_string())
            .env("APART_FUZZ_WORKER_STATE", &state)
            .stdout(std::fs::File::create(&out_path).expect("worker stdout"))
            .stderr(std::fs::File::create(&err_path).expect("worker stderr"));
        let mut child = c.spawn().expect("spawn a worker");
        let stall = cfg.timeout * 4 + Duration::from_secs(30);
        let (status, killed) =
            wait_until(&mut child, Duration::from_secs(u64::MAX / 4), &state, stall);
        let out = std::fs::read_to_string(&out_path).unwrap_or_default();
        let err = std::fs::read_to_string(&err_path).unwrap_or_default();
        let mut last = None;
        for l in out.lines() {
            let f: Vec<&str> = l.splitn(4, '\t').collect();
            if f.len() == 4 && f[0] == "VERDICT" {
                if let Ok(i) = f[1].parse::<usize>() {
                    last = Some(i);
                    if f[2] != "ok" && i < results.len() {
                        results[i] = Some((f[2].to_string(), f[3].to_string()));
                    }
                }
            }
        }
        if status.success() && !killed {
            break;
        }
        // the worker died on the input after the last one it answered
        let i = worker::read_state(&state).map_or(last.map_or(from, |l| l + 1), |s| {
            s.0.saturating_sub(1) as usize
        });
        if i >= results.len() {
            break;
        }
        results[i] = Some(if killed {
            ("hang".into(), "the worker stopped answering".into())
        } else {
            death(&status, &err)
        });
        from = i + 1;
    }
    for p in [&list, &state, &out_path, &err_path] {
        let _ = std::fs::remove_file(p);
    }
    results
}
