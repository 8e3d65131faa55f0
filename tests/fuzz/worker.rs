//! The in-process fuzz loop of one reader target, run in a worker process.
//!
//! Each input runs under `catch_unwind` with the allocator armed (a live-bytes limit) and a
//! watchdog thread timing it. Panics, multi-line errors and round-trip failures are recorded
//! here; an input that exhausts the limit or overruns the time aborts the worker (see
//! `alloc.rs` for why that is the safe way out), and the supervisor, which reads the input
//! from the state file this loop writes before every execution, records it and starts a new
//! worker.

use crate::findings::{self, Finding};
use crate::rng::Rng;
use crate::targets::{self, Target, Verdict};
use crate::{alloc, json, lines, mutate};
use std::cell::RefCell;
use std::collections::HashSet;
use std::fs::File;
use std::os::unix::fs::FileExt;
use std::path::PathBuf;
use std::sync::atomic::{AtomicU64, Ordering::Relaxed};
use std::time::{Duration, Instant};

/// State file header: magic, executions, accepted, refused, input length, whether the input
/// is running (u64 LE each).
pub const HEADER: usize = 48;
const MAGIC: u64 = 0x6170_6172_7466_7a31;

/// Most inputs kept in a worker's corpus beyond the seeds, the largest kept and their
/// total size: parents stay small and the harness's own memory bounded.
const MAX_ENTRIES: usize = 4096;
const MAX_KEPT_LEN: usize = 64 << 10;
const MAX_KEPT_TOTAL: usize = 48 << 20;

static EXEC_START_MS: AtomicU64 = AtomicU64::new(0);

thread_local! {
    static LAST_PANIC: RefCell<Option<String>> = const { RefCell::new(None) };
}

/// What a worker was started with (environment variables set by the supervisor).
struct Env {
    seed: u64,
    run_seed: u64,
    budget: Duration,
    state: PathBuf,
    out: PathBuf,
    log: PathBuf,
    timeout_ms: u64,
    memory: usize,
    max_len: usize,
    run_seeds: bool,
    repro: Option<PathBuf>,
}

fn var(k: &str) -> Option<String> {
    std::env::var(k).ok()
}

fn num(k: &str, default: u64) -> u64 {
    var(k).and_then(|v| v.parse().ok()).unwrap_or(default)
}

impl Env {
    fn get() -> Env {
        Env {
            seed: num("APART_FUZZ_WORKER_SEED", 1),
            run_seed: num("APART_FUZZ_RUN_SEED", 1),
            budget: Duration::from_millis(num("APART_FUZZ_WORKER_MS", 1000)),
            state: var("APART_FUZZ_WORKER_STATE")
                .map(PathBuf::from)
                .unwrap_or_else(|| std::env::temp_dir().join("apart-fuzz-state")),
            out: var("APART_FUZZ_OUT_DIR")
                .map(PathBuf::from)
                .unwrap_or_else(|| PathBuf::from("target/fuzz")),
            log: var("APART_FUZZ_LOG")
                .map(PathBuf::from)
                .unwrap_or_else(|| PathBuf::from("target/fuzz/run.log")),
            timeout_ms: num("APART_FUZZ_TIMEOUT_MS", 5000),
            memory: num("APART_FUZZ_MEMORY", 1 << 30) as usize,
            max_len: num("APART_FUZZ_MAX_LEN", 256 << 10) as usize,
            run_seeds: var("APART_FUZZ_WORKER_SEEDS").is_some_and(|v| v == "1"),
            repro: var("APART_FUZZ_WORKER_LIST").map(PathBuf::from),
        }
    }
}

fn now_ms(epoch: Instant) -> u64 {
    epoch.elapsed().as_millis() as u64 + 1
}

fn install_panic_hook() {
    let default = std::panic::take_hook();
    std::panic::set_hook(Box::new(move |info| {
        if EXEC_START_MS.load(Relaxed) == 0 {
            // a panic of the harness itself: loud
            default(info);
            return;
        }
        let msg = if let Some(s) = info.payload().downcast_ref::<&str>() {
            s.to_string()
        } else if let Some(s) = info.payload().downcast_ref::<String>() {
            s.clone()
        } else {
            "(a non-string payload)".to_string()
        };
        let at = info
            .location()
            .map(|l| format!("{}:{}:{}", l.file(), l.line(), l.column()))
            .unwrap_or_default();
        let first = msg.lines().next().unwrap_or("").to_string();
        LAST_PANIC.with(|p| *p.borrow_mut() = Some(format!("panicked at {at}: {first}")));
    }));
}

/// CPU time (user + system) of process `pid` (`self` for this one) in milliseconds, from
/// `/proc` (clock ticks of 10 ms, the Linux default `CLK_TCK` of 100).
pub fn cpu_ms(pid: &str) -> Option<u64> {
    let stat = std::fs::read_to_string(format!("/proc/{pid}/stat")).ok()?;
    let rest = &stat[stat.rfind(')')? + 1..];
    let f: Vec<&str> = rest.split_whitespace().collect();
    let ticks = f.get(11)?.parse::<u64>().ok()? + f.get(12)?.parse::<u64>().ok()?;
    Some(ticks * 10)
}

/// The watchdog: an input that has used `limit_ms` of CPU time (or four times that of wall
/// time, for one that blocks) aborts the worker with a `FUZZ-HANG` line on stderr. CPU time,
/// not wall time, so that a loaded machine does not turn slow inputs into hangs.
fn start_watchdog(epoch: Instant, limit_ms: u64) {
    std::thread::spawn(move || {
        let mut current = (0u64, 0u64); // (start of the input, CPU at first sight)
        loop {
            std::thread::sleep(Duration::from_millis(20));
            let s = EXEC_START_MS.load(Relaxed);
            if s == 0 {
                continue;
            }
            let cpu = cpu_ms("self").unwrap_or(0);
            if current.0 != s {
                current = (s, cpu);
                continue;
            }
            let used = cpu.saturating_sub(current.1);
            let wall = now_ms(epoch).saturating_sub(s);
            if used > limit_ms || wall > 4 * limit_ms {
                eprintln!(
                    "FUZZ-HANG no answer within {limit_ms} ms of CPU time (CPU {used} ms, wall {wall} ms)"
                );
                std::process::abort();
            }
        }
    });
}

struct State {
    file: File,
    buf: Vec<u8>,
}

impl State {
    fn open(path: &PathBuf) -> State {
        let file = File::create(path)
            .unwrap_or_else(|e| panic!("cannot create the state file {}: {e}", path.display()));
        State {
            file,
            buf: Vec::new(),
        }
    }

    fn write(&mut self, stats: &Stats, input: &[u8]) {
        self.buf.clear();
        for v in [
            MAGIC,
            stats.execs + 1,
            stats.ok,
            stats.err,
            input.len() as u64,
            1,
        ] {
            self.buf.extend_from_slice(&v.to_le_bytes());
        }
        self.buf.extend_from_slice(input);
        // the input is what the supervisor reports if we die while it runs
        let _ = self.file.write_all_at(&self.buf, 0);
    }

    fn done(&mut self) {
        let _ = self.file.write_all_at(&0u64.to_le_bytes(), 40);
    }
}

/// Reads a worker's state file: (executions, accepted, refused, the input last started,
/// whether it was still running).
pub fn read_state(path: &std::path::Path) -> Option<(u64, u64, u64, Vec<u8>, bool)> {
    let b = std::fs::read(path).ok()?;
    if b.len() < HEADER {
        return None;
    }
    let w = |i: usize| u64::from_le_bytes(b[i * 8..i * 8 + 8].try_into().expect("8 bytes"));
    if w(0) != MAGIC {
        return None;
    }
    let len = w(4) as usize;
    let input = b.get(HEADER..HEADER + len)?.to_vec();
    Some((w(1), w(2), w(3), input, w(5) == 1))
}

#[derive(Default)]
struct Stats {
    execs: u64,
    ok: u64,
    err: u64,
    findings: u64,
    peak: usize,
    slowest_ms: u64,
    slowest_len: usize,
}

/// The dictionary of a target: the common tokens and the format's own.
pub fn dictionary(t: Target) -> Vec<String> {
    mutate::COMMON_TOKENS
        .iter()
        .chain(t.tokens())
        .map(|s| s.to_string())
        .collect()
}

/// One mutant of `parent` for target `t`: a structure-aware mutation of the format (JSON
/// tree, OBJ or DIMACS lines), a byte-level one, or both.
///
/// `gentle` (the planner driver) favours single structure-aware operations, so that more
/// mutants pass the readers and reach the planners.
#[allow(clippy::too_many_arguments)]
pub fn mutant(
    t: Target,
    rng: &mut Rng,
    parent: &[u8],
    entries: &[Vec<u8>],
    pool: &[&[u8]],
    dict: &[String],
    max_len: usize,
    gentle: bool,
) -> Vec<u8> {
    let structured = if gentle {
        rng.chance(17, 20)
    } else {
        rng.chance(3, 5)
    };
    let mut out = parent.to_vec();
    if structured {
        let mild = gentle && rng.chance(1, 2);
        out = match t {
            Target::Obj => lines::mutate_obj(rng, parent, mild),
            Target::Dimacs => lines::mutate_dimacs(rng, parent, mild),
            _ => {
                let partner: &[u8] = if rng.chance(1, 2) && !entries.is_empty() {
                    &entries[rng.below(entries.len())]
                } else {
                    pool[rng.below(pool.len())]
                };
                let rounds = if gentle && rng.chance(3, 4) {
                    1
                } else {
                    1 + rng.below(3)
                };
                json::mutate(rng, parent, Some(partner), t == Target::Rows, rounds, mild)
                    .unwrap_or_else(|| parent.to_vec())
            }
        };
    }
    if !structured || (!gentle && rng.chance(1, 5)) {
        mutate::mutate_bytes(rng, &mut out, pool, dict, max_len);
    }
    out.truncate(max_len);
    out
}

/// The worker's main: runs target `t` until its budget is spent, or one input (repro mode).
pub fn main(t: Target) -> ! {
    let env = Env::get();
    let epoch = Instant::now();
    install_panic_hook();
    start_watchdog(epoch, env.timeout_ms);
    if let Some(list) = &env.repro {
        // replay mode: the inputs listed in a file, from an index on; only the models are
        // needed (oracle tables refer to them)
        let corpus = targets::Corpus {
            seeds: Vec::new(),
            pool: Vec::new(),
            models: targets::relational_models(&targets::fixture_files()),
        };
        let text = std::fs::read_to_string(list)
            .unwrap_or_else(|e| panic!("cannot read {}: {e}", list.display()));
        let from = num("APART_FUZZ_WORKER_FROM", 0) as usize;
        let mut state = State::open(&env.state);
        let mut stats = Stats::default();
        for (i, f) in text.lines().enumerate().skip(from) {
            let bytes = std::fs::read(f).unwrap_or_default();
            stats.execs = i as u64;
            let v = exec(
                t,
                &corpus,
                &bytes,
                &env,
                epoch,
                Some(&mut state),
                &mut stats,
            );
            match v {
                Verdict::Ok(sig) => println!("VERDICT\t{i}\tok\t{sig}"),
                Verdict::Finding(class, msg) => println!("VERDICT\t{i}\t{class}\t{msg}"),
            }
        }
        std::process::exit(0);
    }
    let corpus = targets::corpus(t);
    let mut state = State::open(&env.state);
    let mut rng = Rng::new(env.seed);
    let pool: Vec<&[u8]> = corpus.pool.iter().map(|b| b.as_slice()).collect();
    let dict = dictionary(t);
    let mut entries: Vec<Vec<u8>> = corpus.seeds.iter().map(|s| s.bytes.clone()).collect();
    let n_seeds = entries.len();
    let mut seen: HashSet<String> = HashSet::new();
    let mut reported: HashSet<String> = HashSet::new();
    let mut stats = Stats::default();
    let fixtures = corpus
        .seeds
        .iter()
        .filter(|s| !s.name.starts_with("generated:"))
        .count();
    println!("SEEDS\t{fixtures}\t{}", n_seeds - fixtures);
    let deadline = epoch + env.budget;
    let mut kept_bytes = 0usize;
    if env.run_seeds {
        for s in &corpus.seeds {
            let v = exec(
                t,
                &corpus,
                &s.bytes,
                &env,
                epoch,
                Some(&mut state),
                &mut stats,
            );
            note(
                t,
                v,
                &s.bytes,
                &env,
                &mut stats,
                &mut seen,
                &mut reported,
                None,
            );
        }
    }
    while Instant::now() < deadline {
        // parents: seeds and kept inputs alike, the seeds a little more often
        let parent = if rng.chance(1, 3) {
            &entries[rng.below(n_seeds.max(1)).min(entries.len() - 1)]
        } else {
            &entries[rng.below(entries.len())]
        };
        let child = mutant(
            t,
            &mut rng,
            parent,
            &entries,
            &pool,
            &dict,
            env.max_len,
            false,
        );
        let v = exec(
            t,
            &corpus,
            &child,
            &env,
            epoch,
            Some(&mut state),
            &mut stats,
        );
        let mut keep = None;
        note(
            t,
            v,
            &child,
            &env,
            &mut stats,
            &mut seen,
            &mut reported,
            Some(&mut keep),
        );
        if let Some(k) = keep {
            if entries.len() < n_seeds + MAX_ENTRIES
                && k.len() <= MAX_KEPT_LEN
                && kept_bytes + k.len() <= MAX_KEPT_TOTAL
            {
                kept_bytes += k.len();
                entries.push(k);
            }
        }
    }
    println!(
        "STATS\t{}\t{}\t{}\t{}\t{}\t{}",
        stats.execs,
        stats.ok,
        stats.err,
        stats.findings,
        entries.len() - n_seeds,
        stats.peak
    );
    std::process::exit(0);
}

#[allow(clippy::too_many_arguments)]
fn note(
    t: Target,
    v: Verdict,
    input: &[u8],
    env: &Env,
    stats: &mut Stats,
    seen: &mut HashSet<String>,
    reported: &mut HashSet<String>,
    keep: Option<&mut Option<Vec<u8>>>,
) {
    match v {
        Verdict::Ok(sig) => {
            if sig == "ok" {
                stats.ok += 1;
            } else {
                stats.err += 1;
            }
            if seen.insert(sig) {
                if let Some(k) = keep {
                    *k = Some(input.to_vec());
                }
            }
        }
        Verdict::Finding(class, msg) => {
            stats.findings += 1;
            let key = findings::key(t.name(), &class, &msg);
            if reported.insert(key) {
                let f = Finding {
                    target: t.name(),
                    class: &class,
                    message: &msg,
                    input,
                    ext: t.ext(),
                    seed: env.run_seed,
                    args: None,
                    extra: "",
                };
                if let Err(e) = findings::record(&env.out, &env.log, &f) {
                    eprintln!("fuzz: cannot record a finding: {e}");
                }
            }
        }
    }
}

fn exec(
    t: Target,
    corpus: &targets::Corpus,
    input: &[u8],
    env: &Env,
    epoch: Instant,
    state: Option<&mut State>,
    stats: &mut Stats,
) -> Verdict {
    let mut state = state;
    if let Some(s) = state.as_deref_mut() {
        s.write(stats, input);
    }
    stats.execs += 1;
    let base = alloc::live();
    let t0 = Instant::now();
    EXEC_START_MS.store(now_ms(epoch), Relaxed);
    alloc::arm(env.memory);
    let r = std::panic::catch_unwind(std::panic::AssertUnwindSafe(|| {
        targets::run(t, &corpus.models, input)
    }));
    let (peak, _refused) = alloc::disarm();
    EXEC_START_MS.store(0, Relaxed);
    if let Some(s) = state {
        s.done();
    }
    stats.peak = stats.peak.max(peak.saturating_sub(base));
    let ms = t0.elapsed().as_millis() as u64;
    if ms > stats.slowest_ms {
        stats.slowest_ms = ms;
        stats.slowest_len = input.len();
        println!("SLOWEST\t{ms}\t{}", input.len());
        if ms >= 1000 {
            // slow but within the limit: kept for a look (target/fuzz/slow/)
            let dir = env.out.join("slow");
            let _ = std::fs::create_dir_all(&dir);
            let _ = std::fs::write(dir.join(format!("{}-{ms}ms.{}", t.name(), t.ext())), input);
        }
    }
    match r {
        Ok(v) => v,
        Err(_) => {
            let msg = LAST_PANIC
                .with(|p| p.borrow_mut().take())
                .unwrap_or_else(|| "panicked".to_string());
            Verdict::Finding("panic".into(), msg)
        }
    }
}
