//! The structure-aware planner driver: mutated fixtures through the real `apart` binary, as
//! subprocesses with a wall-clock timeout and an address-space limit, each run classified.
//!
//! Classes: `ok` (exit 0 or 1; with `--json` the output must be JSON, else `bad-json`),
//! a clean error (exit 2, exactly one stderr line, naming the input file), and the
//! findings `multi-line-error`, `error-not-naming-file`, `long-error`, `panic` (101),
//! `oom` (abort after "memory allocation of N bytes failed"), `stack-overflow`, `abort`
//! (other SIGABRT, exit 134), `signal` (killed by another signal, e.g. SIGSEGV or SIGXFSZ for
//! runaway output), `hang` (no answer within the timeout), `bad-exit` (any other code).

use crate::commands::{FORMATS, command, cone_args};
use crate::findings::{self, Finding, head, normalize, short, template};
use crate::rng::Rng;
use crate::targets::{self, Corpus, MAX_ERROR_LEN, RelModel, Target};
use crate::worker::{dictionary, mutant};
use std::collections::HashSet;
use std::os::unix::process::ExitStatusExt;
use std::path::{Path, PathBuf};
use std::process::{Command, Stdio};
use std::time::{Duration, Instant};

/// Limits of one subprocess.
#[derive(Clone, Debug)]
pub struct Limits {
    /// Wall-clock timeout.
    pub timeout: Duration,
    /// Address-space limit (KiB, `ulimit -v`).
    pub memory_kib: u64,
    /// Largest output file (bytes, `ulimit -f`).
    pub output_bytes: u64,
}

/// What one run of `apart` gave.
#[derive(Debug)]
pub struct RunResult {
    /// `None` when the run is acceptable, else (class, description).
    pub finding: Option<(String, String)>,
    /// Exit code (or 128 + signal, or -1 for a timeout).
    pub code: i32,
    /// The first stderr line, normalised (the novelty signature).
    pub sig: String,
    /// Wall-clock time.
    pub elapsed: Duration,
    /// CPU time (sampled every 10 ms after the first 200 ms; the wall-clock time below that).
    pub cpu: Duration,
}

/// The code of a run that could not be started (not counted as a run of `apart`).
pub const SKIPPED: i32 = -2;

fn apart_bin() -> &'static str {
    env!("CARGO_BIN_EXE_apart")
}

/// Runs `apart args` (with `{}` replaced by `input`) under the limits and classifies it;
/// `named` are the paths an error may name.
pub fn run_apart(
    args: &[String],
    input: &Path,
    named: &[&Path],
    tmp: &Path,
    limits: &Limits,
) -> RunResult {
    let shown = input.display().to_string();
    let real: Vec<String> = args.iter().map(|a| a.replace("{}", &shown)).collect();
    let out_path = tmp.join("stdout");
    let err_path = tmp.join("stderr");
    let stdout = std::fs::File::create(&out_path).expect("stdout file");
    let stderr = std::fs::File::create(&err_path).expect("stderr file");
    let script = format!(
        "ulimit -v {} 2>/dev/null; ulimit -f {} 2>/dev/null; exec \"$0\" \"$@\"",
        limits.memory_kib,
        limits.output_bytes / 512
    );
    let start = Instant::now();
    let spawned = Command::new("sh")
        .arg("-c")
        .arg(script)
        .arg(apart_bin())
        .args(&real)
        .current_dir(tmp)
        .stdin(Stdio::null())
        .stdout(stdout)
        .stderr(stderr)
        .spawn();
    let mut child = match spawned {
        Ok(c) => c,
        // e.g. an argument list beyond the system's limit: not a run of apart
        Err(e) => {
            return RunResult {
                finding: None,
                code: SKIPPED,
                sig: format!("not run: {e}"),
                elapsed: start.elapsed(),
                cpu: Duration::ZERO,
            };
        }
    };
    // the timeout is on CPU time (a loaded machine does not make hangs), with a wall-clock
    // backstop of three times as much
    let pid = child.id().to_string();
    let mut timed_out = false;
    let mut cpu = 0u64;
    let status = loop {
        if let Some(st) = child.try_wait().expect("wait") {
            break st;
        }
        let e = start.elapsed();
        if e > Duration::from_millis(200) {
            cpu = crate::worker::cpu_ms(&pid).unwrap_or(cpu);
        }
        if cpu as u128 > limits.timeout.as_millis() || e > limits.timeout * 3 {
            let _ = child.kill();
            timed_out = true;
            break child.wait().expect("wait after kill");
        }
        std::thread::sleep(if e < Duration::from_millis(50) {
            Duration::from_millis(1)
        } else {
            Duration::from_millis(10)
        });
    };
    let elapsed = start.elapsed();
    let err = read_capped(&err_path, 1 << 20);
    let err = String::from_utf8_lossy(&err).to_string();
    let paths: Vec<String> = named
        .iter()
        .map(|p| p.display().to_string())
        .chain(std::iter::once(tmp.display().to_string()))
        .collect();
    let path_refs: Vec<&str> = paths.iter().map(String::as_str).collect();
    let sig = normalize(&err, &path_refs);
    let shape = command_shape(args);
    let code = if timed_out {
        -1
    } else {
        status
            .code()
            .unwrap_or_else(|| 128 + status.signal().unwrap_or(0))
    };
    let finding = if timed_out {
        Some((
            "hang".to_string(),
            format!(
                "{shape}: no answer within {} s of CPU time (CPU {:.1} s, wall {:.1} s)",
                limits.timeout.as_secs_f64(),
                cpu as f64 / 1000.0,
                elapsed.as_secs_f64()
            ),
        ))
    } else {
        let input_bytes = std::fs::read(input).unwrap_or_default();
        classify(
            args,
            &status,
            &err,
            &out_path,
            named,
            &shape,
            &path_refs,
            &input_bytes,
        )
    };
    let cpu = if cpu == 0 {
        elapsed
    } else {
        Duration::from_millis(cpu)
    };
    RunResult {
        finding,
        code,
        sig,
        elapsed,
        cpu,
    }
}

fn read_capped(p: &Path, cap: usize) -> Vec<u8> {
    use std::io::Read;
    let mut v = Vec::new();
    if let Ok(f) = std::fs::File::open(p) {
        let _ = f.take(cap as u64).read_to_end(&mut v);
    }
    v
}

/// The command with files abstracted: `partition --all FILE`.
pub fn command_shape(args: &[String]) -> String {
    if args.first().is_some_and(|a| a == "cone") {
        // the normals are the input
        let flags: Vec<&str> = args[1..]
            .iter()
            .filter(|a| a.starts_with("--"))
            .map(String::as_str)
            .collect();
        return format!(
            "cone {}NORMALS",
            flags.iter().map(|f| format!("{f} ")).collect::<String>()
        );
    }
    args.iter()
        .map(|a| {
            if a == "{}" || a.starts_with('/') {
                "FILE".to_string()
            } else {
                a.clone()
            }
        })
        .collect::<Vec<_>>()
        .join(" ")
}

fn classify(
    args: &[String],
    status: &std::process::ExitStatus,
    err: &str,
    out_path: &Path,
    named: &[&Path],
    shape: &str,
    paths: &[&str],
    input: &[u8],
) -> Option<(String, String)> {
    // the template of the error: the paths and the input's own text abstracted
    let tpl = |body: &str| {
        let mut b = body.to_string();
        for p in paths {
            if !p.is_empty() {
                b = b.replace(p, "FILE");
            }
        }
        short(&template(&b, input))
    };
    if let Some(sig) = status.signal() {
        if sig == 6 {
            return Some(abort_class(err, shape, paths));
        }
        let name = match sig {
            9 => "SIGKILL",
            11 => "SIGSEGV",
            25 => "SIGXFSZ (output beyond the file-size limit)",
            7 => "SIGBUS",
            _ => "a signal",
        };
        return Some((
            "signal".into(),
            format!("{shape}: killed by {name} ({sig})"),
        ));
    }
    match status.code() {
        Some(0) | Some(1) => {
            let json = args.iter().any(|a| a == "--json") && !args.iter().any(|a| a == "--dot");
            if json {
                let out = read_capped(out_path, 256 << 20);
                if serde_json::from_slice::<serde_json::Value>(&out).is_err() {
                    return Some((
                        "bad-json".into(),
                        format!(
                            "{shape}: exit {} but the output is not JSON",
                            status.code().unwrap_or(0)
                        ),
                    ));
                }
            }
            None
        }
        Some(2) => {
            let body = err.strip_suffix('\n').unwrap_or(err);
            if body.trim().is_empty() {
                return Some((
                    "empty-error".into(),
                    format!("{shape}: exit 2 with nothing on stderr"),
                ));
            }
            if body.contains(['\n', '\r']) {
                return Some((
                    "multi-line-error".into(),
                    format!(
                        "{shape}: {} stderr lines: {} | {}",
                        body.lines().count().max(2),
                        tpl(body),
                        head(body, 120)
                    ),
                ));
            }
            if body.len() > MAX_ERROR_LEN {
                return Some((
                    "long-error".into(),
                    format!(
                        "{shape}: a {}-byte error line: {} | {}",
                        body.len(),
                        tpl(body),
                        head(body, 120)
                    ),
                ));
            }
            if !named.is_empty()
                && !named
                    .iter()
                    .any(|p| body.contains(&p.display().to_string()))
            {
                return Some((
                    "error-not-naming-file".into(),
                    format!("{shape}: {}", tpl(body)),
                ));
            }
            None
        }
        Some(101) => {
            // "thread 'main' panicked at src/x.rs:L:C:" and the message on the next line
            let lines: Vec<&str> = err.lines().collect();
            let at = lines.iter().position(|l| l.contains("panicked at "));
            let what = match at {
                Some(i) => {
                    let loc = &lines[i][lines[i].find("panicked at ").unwrap_or(0)..];
                    let msg = lines
                        .get(i + 1)
                        .map(|m| normalize(m, paths))
                        .unwrap_or_default();
                    format!("{loc} {msg}")
                }
                None => normalize(err, paths),
            };
            Some(("panic".into(), format!("{shape}: {what}")))
        }
        Some(134) => Some(abort_class(err, shape, paths)),
        Some(c) => Some((
            "bad-exit".into(),
            format!("{shape}: exit code {c}: {}", normalize(err, paths)),
        )),
        None => Some(("bad-exit".into(), format!("{shape}: no exit code"))),
    }
}

fn abort_class(err: &str, shape: &str, paths: &[&str]) -> (String, String) {
    if let Some(l) = err.lines().find(|l| l.contains("memory allocation of")) {
        return ("oom".into(), format!("{shape}: {}", normalize(l, paths)));
    }
    if err.contains("overflowed its stack") {
        return ("stack-overflow".into(), format!("{shape}: stack overflow"));
    }
    (
        "abort".into(),
        format!("{shape}: aborted: {}", normalize(err, paths)),
    )
}

/// Statistics of a driver run.
#[derive(Default, Debug)]
pub struct CliStats {
    /// Runs.
    pub execs: u64,
    /// Exit 0 or 1.
    pub answered: u64,
    /// Clean errors (exit 2, one line naming the file).
    pub refused: u64,
    /// Findings (every occurrence).
    pub findings: u64,
    /// Slowest acceptable run.
    pub slowest: Duration,
    /// Runs past the timeout that calibration accepted (as slow as their parent, or an
    /// enumeration whose work follows its bound), see [`calibrate`].
    pub slow: u64,
}

/// How much longer than the timeout a parent may run when it is calibrated.
const LONG_FACTOR: u32 = 12;
/// A mutant may take this many times its parent's CPU time (AFL's calibration factor).
const PARENT_FACTOR: u32 = 5;

/// What calibration made of a run past the timeout.
enum Verdict {
    /// Not a hang: why.
    Slow(String),
    /// A hang: the finding's message.
    Hang(String),
}

/// Calibrates a run that passed the timeout, as AFL calibrates its timeout on the seeds: a
/// mutant is a hang when it runs longer than [`PARENT_FACTOR`] times its parent's CPU time
/// on the same command (and longer than the timeout). The parent is run once per command,
/// with [`LONG_FACTOR`] times the timeout; a parent beyond that is too slow to calibrate
/// against and its mutants are not judged (counted as slow). Runs of `partition --all`
/// (whose work follows `--cap` and `--budget`, the bounds of the enumeration) are then
/// rerun with `--cap 10 --budget 50000`: an answer within the timeout shows that the work
/// before the enumeration is prompt and the rest follows the bound (many answers, each
/// costing its own free set), not a hang.
#[allow(clippy::too_many_arguments)]
fn calibrate(
    cfg: &CliConfig,
    cache: &mut std::collections::HashMap<(u64, String), Option<Duration>>,
    t: Target,
    parent: &[u8],
    args: &[String],
    input: &Path,
    named: &[&Path],
    tmp: &Path,
    first: &str,
) -> Verdict {
    let timeout = cfg.limits.timeout;
    let long = Limits {
        timeout: timeout * LONG_FACTOR,
        ..cfg.limits.clone()
    };
    let key = (findings::fnv(parent), command_shape(args));
    let base = *cache.entry(key).or_insert_with(|| {
        let p = tmp.join(format!("parent.{}", t.ext()));
        std::fs::write(&p, parent).expect("write the parent");
        let r = run_apart(args, &p, &[&p], tmp, &long);
        (r.code != -1).then_some(r.cpu)
    });
    let Some(base) = base else {
        return Verdict::Slow(format!(
            "its parent takes over {} s too",
            long.timeout.as_secs()
        ));
    };
    let limit = (base * PARENT_FACTOR).clamp(timeout, long.timeout);
    let mut hang = format!("{first}; its parent answers in {:.2} s", base.as_secs_f64());
    if limit > timeout {
        let again = Limits {
            timeout: limit,
            ..cfg.limits.clone()
        };
        let r = run_apart(args, input, named, tmp, &again);
        if r.code != -1 {
            return Verdict::Slow(format!(
                "{:.1} s, within {PARENT_FACTOR}× its parent's {:.2} s",
                r.cpu.as_secs_f64(),
                base.as_secs_f64()
            ));
        }
        hang = format!(
            "{}: no answer within {:.0} s of CPU time ({PARENT_FACTOR}× its parent's {:.2} s)",
            command_shape(args),
            limit.as_secs_f64(),
            base.as_secs_f64()
        );
    }
    let enumeration = args.iter().any(|a| a == "partition")
        && args.iter().any(|a| a == "--all")
        && !args.iter().any(|a| a == "--cap" || a == "--budget");
    if enumeration {
        let mut fewer = args.to_vec();
        let at = fewer.len() - 1;
        fewer.splice(
            at..at,
            ["--cap", "10", "--budget", "50000"].map(String::from),
        );
        let r = run_apart(&fewer, input, named, tmp, &cfg.limits);
        if r.finding.is_none() && matches!(r.code, 0 | 1) {
            return Verdict::Slow(format!(
                "an enumeration bounded by --cap and --budget: with --cap 10 --budget 50000 it answers in {:.1} s",
                r.cpu.as_secs_f64()
            ));
        }
    }
    Verdict::Hang(hang)
}

/// Per-format corpora (seeds and kept mutants).
pub struct Corpora {
    per: Vec<(Target, Corpus, Vec<Vec<u8>>)>,
    models: Vec<RelModel>,
    pool: Vec<Vec<u8>>,
}

impl Corpora {
    /// Loads every reader's corpus.
    pub fn load() -> Corpora {
        let mut per = Vec::new();
        let mut models = Vec::new();
        let mut pool = Vec::new();
        for (t, _) in FORMATS {
            let c = targets::corpus(t);
            let entries = c.seeds.iter().map(|s| s.bytes.clone()).collect();
            if models.is_empty() {
                models = targets::relational_models(&targets::fixture_files());
                pool = c.pool.clone();
            }
            per.push((t, c, entries));
        }
        Corpora { per, models, pool }
    }
}

/// The driver's configuration.
pub struct CliConfig<'a> {
    /// The run's seed.
    pub seed: u64,
    pub budget: Duration,
    pub limits: Limits,
    pub out: &'a Path,
    pub log: &'a Path,
    pub smoke: bool,
    pub max_len: usize,
    /// Print every run (`APART_FUZZ_VERBOSE=1`).
    pub verbose: bool,
}

/// Runs the planner driver for its budget.
pub fn fuzz(cfg: &CliConfig) -> CliStats {
    let mut rng = Rng::new(crate::rng::mix(cfg.seed, 0xc11));
    let mut corpora = Corpora::load();
    let tmp = cfg
        .out
        .join("tmp")
        .join(format!("cli-{}", std::process::id()));
    std::fs::create_dir_all(&tmp).expect("tmp dir");
    let pool: Vec<Vec<u8>> = corpora.pool.clone();
    let pool_refs: Vec<&[u8]> = pool.iter().map(|b| b.as_slice()).collect();
    let mut stats = CliStats::default();
    let mut seen: HashSet<String> = HashSet::new();
    let mut reported: HashSet<String> = HashSet::new();
    let mut baselines = std::collections::HashMap::new();
    let dicts: Vec<Vec<String>> = corpora.per.iter().map(|(t, _, _)| dictionary(*t)).collect();
    let start = Instant::now();
    let small_limit = 4096;
    while start.elapsed() < cfg.budget {
        // apart cone: numbers on the command line
        if rng.chance(1, 16) {
            let args = cone_args(&mut rng);
            let input = tmp.join("cone-args.txt");
            std::fs::write(&input, args[1..].join("\n")).expect("write");
            let r = run_apart(&args, &input, &[], &tmp, &cfg.limits);
            tally(&mut stats, &r);
            if let Some((class, msg)) = &r.finding {
                report(
                    cfg,
                    &mut reported,
                    "txt",
                    class,
                    msg,
                    args[1..].join("\n").as_bytes(),
                    &args,
                    "",
                );
            }
            continue;
        }
        let total: usize = FORMATS.iter().map(|(_, w)| w).sum();
        let mut x = rng.below(total);
        let fi = FORMATS
            .iter()
            .position(|(_, w)| {
                if x < *w {
                    true
                } else {
                    x -= w;
                    false
                }
            })
            .expect("a format");
        let (t, c, entries) = &corpora.per[fi];
        let t = *t;
        // parents: the seeds two times in three (kept mutants are mostly refused ones, and
        // the point of this driver is to reach the planners); small ones in the smoke run,
        // large ones less often in campaigns
        let n_seeds = c.seeds.len();
        let from_seeds = rng.chance(2, 3) && n_seeds > 0;
        let candidates: Vec<usize> = (0..if from_seeds { n_seeds } else { entries.len() })
            .filter(|&i| !cfg.smoke || entries[i].len() <= small_limit)
            .collect();
        if candidates.is_empty() {
            continue;
        }
        let mut pi = *rng.pick(&candidates);
        if entries[pi].len() > small_limit && rng.chance(2, 3) {
            pi = *rng.pick(&candidates);
        }
        let parent = &entries[pi];
        let input_bytes = if rng.chance(1, 12) {
            parent.clone()
        } else {
            mutant(
                t,
                &mut rng,
                parent,
                entries,
                &pool_refs,
                &dicts[fi],
                cfg.max_len,
                true,
            )
        };
        let input = tmp.join(format!("input.{}", t.ext()));
        std::fs::write(&input, &input_bytes).expect("write the input");
        let model = if t == Target::Oracle {
            let text = String::from_utf8_lossy(&input_bytes);
            targets::oracle_model(&corpora.models, &text).map(|m| m.path.clone())
        } else {
            None
        };
        if t == Target::Oracle && model.is_none() {
            continue;
        }
        let small = input_bytes.len() <= 3000;
        let mut args = command(&mut rng, t, model.as_deref(), small);
        // now and then a wall-clock bound (the global flag, before the subcommand: clap
        // refuses it between `gadget` and `verify`): the run must then stop with one line
        // naming the file, whatever it was computing
        if rng.chance(1, 16) {
            let secs = *rng.pick(&["0.2", "1", "3"]);
            args.splice(0..0, ["--time-limit".to_string(), secs.to_string()]);
        }
        let mut named: Vec<&Path> = vec![&input];
        if let Some(m) = &model {
            named.push(m);
        }
        let out_files: Vec<PathBuf> = ["out.svg", "out.json"]
            .iter()
            .map(|f| tmp.join(f))
            .collect();
        for o in &out_files {
            named.push(o);
        }
        let mut r = run_apart(&args, &input, &named, &tmp, &cfg.limits);
        // a run past the timeout is calibrated against its parent (campaigns only: the
        // smoke run inside `cargo test` reports it without failing)
        if !cfg.smoke
            && let Some((class, msg)) = r.finding.clone()
            && class == "hang"
        {
            let parent = entries[pi].clone();
            match calibrate(
                cfg,
                &mut baselines,
                t,
                &parent,
                &args,
                &input,
                &named,
                &tmp,
                &msg,
            ) {
                Verdict::Slow(why) => {
                    stats.slow += 1;
                    println!(
                        "fuzz: cli slow, not a hang: [{}] {}: {why}",
                        t.name(),
                        command_shape(&args)
                    );
                    r.finding = None;
                    r.code = -1;
                }
                Verdict::Hang(m) => r.finding = Some(("hang".into(), m)),
            }
        }
        tally(&mut stats, &r);
        if cfg.verbose {
            println!(
                "fuzz: cli [{}] {} -> {} in {:.2} s: {}",
                t.name(),
                command_shape(&args),
                r.code,
                r.elapsed.as_secs_f64(),
                r.sig
            );
        }
        let sig = format!(
            "{}\t{}\t{}\t{}",
            t.name(),
            command_shape(&args),
            r.code,
            r.sig
        );
        let new = seen.insert(sig);
        match &r.finding {
            Some((class, msg)) => {
                let extra = model
                    .as_ref()
                    .map(|m| format!("the model {}", m.display()))
                    .unwrap_or_default();
                let msg = format!("[{}] {msg}", t.name());
                report(
                    cfg,
                    &mut reported,
                    t.ext(),
                    class,
                    &msg,
                    &input_bytes,
                    &args,
                    &extra,
                );
            }
            // new behaviour worth a parent: an answer, or (one time in four) a new refusal
            None if new
                && r.elapsed < cfg.limits.timeout / 4
                && input_bytes.len() <= 64 << 10
                && (matches!(r.code, 0 | 1) || rng.chance(1, 4)) =>
            {
                let e = &mut corpora.per[fi].2;
                if e.len() < 2048 {
                    e.push(input_bytes);
                }
            }
            None => {}
        }
    }
    let _ = std::fs::remove_dir_all(&tmp);
    stats
}

fn tally(stats: &mut CliStats, r: &RunResult) {
    if r.code == SKIPPED {
        return;
    }
    stats.execs += 1;
    match (&r.finding, r.code) {
        (Some(_), _) => stats.findings += 1,
        (None, 0 | 1) => stats.answered += 1,
        // stopped at the timeout and accepted by calibration (counted in `slow`)
        (None, -1) => return,
        (None, _) => stats.refused += 1,
    }
    if r.finding.is_none() {
        stats.slowest = stats.slowest.max(r.elapsed);
    }
}

#[allow(clippy::too_many_arguments)]
fn report(
    cfg: &CliConfig,
    reported: &mut HashSet<String>,
    ext: &str,
    class: &str,
    msg: &str,
    input: &[u8],
    args: &[String],
    extra: &str,
) {
    if !reported.insert(findings::key("cli", class, msg)) {
        return;
    }
    let f = Finding {
        target: "cli",
        class,
        message: msg,
        input,
        ext,
        seed: cfg.seed,
        args: Some(args),
        extra,
    };
    if let Err(e) = findings::record(cfg.out, cfg.log, &f) {
        eprintln!("fuzz: cannot record a finding: {e}");
    }
}
