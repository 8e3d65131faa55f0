//! Regressions, one-input reproduction and the minimisation of findings.

use crate::supervise::{run_many, run_one};
use crate::targets::{self, Target};
use crate::{Config, cli, env_f64, findings, minimize};
use std::path::{Path, PathBuf};
use std::time::{Duration, Instant};

fn default_args(file: &Path) -> Vec<String> {
    let ext = file.extension().and_then(|e| e.to_str()).unwrap_or("");
    let v: &[&str] = match ext {
        "cnf" => &["gadget", "verify", "--cnf", "{}"],
        _ => &["partition", "--all", "{}"],
    };
    v.iter().map(|s| s.to_string()).collect()
}

fn cli_args_for(file: &Path) -> Vec<String> {
    let a = file.with_extension("args");
    match std::fs::read_to_string(&a) {
        Ok(t) => t
            .lines()
            .filter(|l| !l.is_empty())
            .map(|l| l.replace("$FIXTURES", &targets::fixtures_dir().display().to_string()))
            .collect(),
        Err(_) => default_args(file),
    }
}

/// Runs one input of the planner driver: the finding, if any.
fn run_one_cli(cfg: &Config, file: &Path) -> Option<(String, String)> {
    let tmp = cfg
        .out
        .join("tmp")
        .join(format!("repro-{}", std::process::id()));
    std::fs::create_dir_all(&tmp).expect("tmp dir");
    let args = cli_args_for(file);
    let abs = std::fs::canonicalize(file).unwrap_or_else(|_| file.to_path_buf());
    // an error may name the input, another file of the command (a model) or an output
    let mut named: Vec<PathBuf> = vec![abs.clone(), tmp.join("out.svg"), tmp.join("out.json")];
    named.extend(
        args.iter()
            .filter(|a| a.starts_with('/'))
            .map(PathBuf::from),
    );
    let named_refs: Vec<&Path> = named.iter().map(PathBuf::as_path).collect();
    let r = cli::run_apart(&args, &abs, &named_refs, &tmp, &cfg.limits());
    let _ = std::fs::remove_dir_all(&tmp);
    // the driver prefixes its findings with the input's format, stored in the description
    let fmt = std::fs::read_to_string(file.with_extension("txt"))
        .ok()
        .and_then(|d| {
            d.lines()
                .find_map(|l| l.strip_prefix("message: ["))
                .and_then(|m| m.split(']').next())
                .map(str::to_string)
        });
    r.finding.map(|(c, m)| match fmt {
        Some(f) => (c, format!("[{f}] {m}")),
        None => (c, m),
    })
}

/// `APART_FUZZ_REPRO=DIR`, a findings directory (another campaign's, or one kept from an
/// older harness): reruns every stored input and records what it gives now under the
/// current keys, into this run's findings; returns 1 if anything still fails.
pub fn retriage(cfg: &Config, dir: &Path) -> i32 {
    let started = std::time::SystemTime::now()
        .duration_since(std::time::UNIX_EPOCH)
        .map(|d| d.as_secs())
        .unwrap_or(0);
    let log = cfg.out.join("runs").join(format!("{started}-retriage.log"));
    std::fs::create_dir_all(cfg.out.join("runs")).expect("runs dir");
    let (mut runs, mut failing) = (0, 0);
    for t in Target::ALL {
        let Ok(rd) = std::fs::read_dir(dir.join(t.name())) else {
            continue;
        };
        let mut files: Vec<PathBuf> = rd
            .flatten()
            .map(|e| e.path())
            .filter(|p| is_input(p) && !p.to_string_lossy().contains(".min."))
            .collect();
        files.sort();
        let results = if t == Target::Cli {
            files.iter().map(|f| run_one_cli(cfg, f)).collect()
        } else {
            run_many(cfg, t, &files, &log)
        };
        for (f, r) in files.into_iter().zip(results) {
            runs += 1;
            let Some((class, msg)) = r else { continue };
            failing += 1;
            let desc = std::fs::read_to_string(f.with_extension("txt")).unwrap_or_default();
            let seed = desc
                .lines()
                .find_map(|l| l.strip_prefix("seed: "))
                .and_then(|x| x.parse().ok())
                .unwrap_or(cfg.seed);
            let args = (t == Target::Cli).then(|| cli_args_for(&f));
            let input = std::fs::read(&f).unwrap_or_default();
            let ext = f
                .extension()
                .and_then(|e| e.to_str())
                .unwrap_or("txt")
                .to_string();
            let extra = format!("retriaged from {}", f.display());
            let finding = findings::Finding {
                target: t.name(),
                class: &class,
                message: &msg,
                input: &input,
                ext: &ext,
                seed,
                args: args.as_deref(),
                extra: &extra,
            };
            if let Err(e) = findings::record(&cfg.out, &log, &finding) {
                eprintln!("fuzz: cannot record a finding: {e}");
            }
        }
    }
    let (distinct, _) = crate::summarize(&log);
    println!(
        "fuzz: retriaged {runs} stored inputs: {failing} still fail, {distinct} distinct findings"
    );
    if cfg.minimize != "0" {
        minimize_findings(cfg, &log, false);
    }
    i32::from(failing > 0)
}

fn is_input(p: &Path) -> bool {
    let name = p.file_name().and_then(|n| n.to_str()).unwrap_or("");
    p.is_file()
        && !name.starts_with("README")
        && !name.ends_with(".args")
        && !name.ends_with(".md")
        && !name.ends_with(".txt")
}

/// Replays `tests/fuzz/regressions/<target>/`: every input there once gave a finding that
/// has been fixed; each must now run clean. Returns the number that do not.
pub fn replay_regressions(cfg: &Config, log: &Path) -> usize {
    let root = Path::new(env!("CARGO_MANIFEST_DIR")).join("tests/fuzz/regressions");
    let mut n = 0;
    let mut failures = 0;
    for &t in &cfg.targets {
        let dir = root.join(t.name());
        let Ok(rd) = std::fs::read_dir(&dir) else {
            continue;
        };
        let mut files: Vec<PathBuf> = rd
            .flatten()
            .map(|e| e.path())
            .filter(|p| is_input(p))
            .collect();
        files.sort();
        let results = if t == Target::Cli {
            files.iter().map(|f| run_one_cli(cfg, f)).collect()
        } else {
            run_many(cfg, t, &files, log)
        };
        for (f, r) in files.into_iter().zip(results) {
            n += 1;
            if let Some((class, msg)) = r {
                failures += 1;
                println!(
                    "fuzz: REGRESSION {} ({}): {class}: {msg}",
                    f.display(),
                    t.name()
                );
            }
        }
    }
    println!("fuzz: replayed {n} regression inputs, {failures} failing");
    failures
}

/// `APART_FUZZ_REPRO=FILE`: runs one input on each selected target.
pub fn repro(cfg: &Config, file: &Path) -> i32 {
    if file.is_dir() {
        return retriage(cfg, file);
    }
    let log = cfg.out.join("runs").join("repro.log");
    std::fs::create_dir_all(cfg.out.join("runs")).expect("runs dir");
    let mut code = 0;
    let targets = if cfg.targets.len() == Target::ALL.len() {
        guess_target(file)
    } else {
        cfg.targets.clone()
    };
    for t in targets {
        let r = if t == Target::Cli {
            run_one_cli(cfg, file)
        } else {
            run_one(cfg, t, file, &log)
        };
        match r {
            None => println!(
                "fuzz: {} on {}: clean (accepted or refused with a one-line error)",
                t.name(),
                file.display()
            ),
            Some((class, msg)) => {
                code = 1;
                println!("fuzz: {} on {}: {class}: {msg}", t.name(), file.display());
            }
        }
    }
    code
}

fn guess_target(file: &Path) -> Vec<Target> {
    let dir = file
        .parent()
        .and_then(|d| d.file_name())
        .and_then(|n| n.to_str())
        .and_then(Target::from_name);
    if let Some(t) = dir {
        return vec![t];
    }
    match file.extension().and_then(|e| e.to_str()) {
        Some("obj") => vec![Target::Obj],
        Some("cnf") => vec![Target::Dimacs],
        _ => vec![
            Target::Json2,
            Target::Json3,
            Target::Contact,
            Target::Relational,
            Target::Rows,
        ],
    }
}

/// Shrinks this run's new findings (or, with `all`, every stored one without a minimal
/// input yet), writing `<id>.min.<ext>` beside each.
pub fn minimize_findings(cfg: &Config, log: &Path, all: bool) {
    let dir = findings::findings_dir(&cfg.out);
    let mut todo: Vec<(String, String)> = Vec::new();
    if all {
        for t in Target::ALL {
            let Ok(rd) = std::fs::read_dir(dir.join(t.name())) else {
                continue;
            };
            let mut ids: Vec<String> = rd
                .flatten()
                .filter_map(|e| {
                    e.file_name()
                        .to_str()
                        .and_then(|n| n.strip_suffix(".txt"))
                        .map(str::to_string)
                })
                .collect();
            ids.sort();
            todo.extend(ids.into_iter().map(|id| (t.name().to_string(), id)));
        }
    } else {
        let text = std::fs::read_to_string(log).unwrap_or_default();
        for l in text.lines() {
            let f: Vec<&str> = l.splitn(5, '\t').collect();
            if f.len() == 5
                && (f[3] == "new" || f[3] == "smaller")
                && !todo.contains(&(f[0].to_string(), f[2].to_string()))
            {
                todo.push((f[0].to_string(), f[2].to_string()));
            }
        }
    }
    let per = Duration::from_secs_f64(env_f64("APART_FUZZ_MINIMIZE_SECONDS").unwrap_or(30.0));
    for (tname, id) in todo {
        let Some(t) = Target::from_name(&tname) else {
            continue;
        };
        let tdir = dir.join(&tname);
        let Ok(desc) = std::fs::read_to_string(tdir.join(format!("{id}.txt"))) else {
            continue;
        };
        let ext = if t == Target::Cli {
            ["json", "obj", "cnf", "txt"]
                .into_iter()
                .find(|e| tdir.join(format!("{id}.{e}")).exists())
                .unwrap_or("json")
        } else {
            t.ext()
        };
        let input_path = tdir.join(format!("{id}.{ext}"));
        let min_path = tdir.join(format!("{id}.min.{ext}"));
        if min_path.exists() && all {
            continue;
        }
        let Ok(input) = std::fs::read(&input_path) else {
            continue;
        };
        let field = |k: &str| {
            desc.lines()
                .find_map(|l| l.strip_prefix(k))
                .unwrap_or("")
                .to_string()
        };
        let class = field("class: ");
        if class == "hang" && t != Target::Cli {
            // each attempt costs the whole time limit; keep the stored input
        }
        let probe = cfg
            .out
            .join("tmp")
            .join(format!("probe-{}.{ext}", std::process::id()));
        let args = std::fs::read_to_string(tdir.join(format!("{id}.args")))
            .ok()
            .map(|a| a.lines().map(str::to_string).collect::<Vec<_>>());
        let started = Instant::now();
        let mut tries = 0u32;
        let mut still = |cand: &[u8]| -> bool {
            tries += 1;
            if std::fs::write(&probe, cand).is_err() {
                return false;
            }
            let r = if t == Target::Cli {
                let Some(a) = &args else { return false };
                let tmp = cfg
                    .out
                    .join("tmp")
                    .join(format!("min-{}", std::process::id()));
                let _ = std::fs::create_dir_all(&tmp);
                let abs = std::fs::canonicalize(&probe).unwrap_or(probe.clone());
                let fmt = field("message: ")
                    .split(']')
                    .next()
                    .unwrap_or("")
                    .to_string()
                    + "]";
                cli::run_apart(a, &abs, &[&abs], &tmp, &cfg.limits())
                    .finding
                    .map(|(c, m)| (c, format!("{fmt} {m}")))
            } else {
                run_one(cfg, t, &probe, log)
            };
            match r {
                Some((c, m)) => {
                    c == class
                        && findings::key(&tname, &c, &m)
                            == findings::key(&tname, &class, &field("message: "))
                }
                None => false,
            }
        };
        if !still(&input) {
            println!(
                "fuzz: minimize {tname}/{id}: the stored input no longer gives its finding (flaky or fixed)"
            );
            continue;
        }
        let min = minimize::minimize(&input, Instant::now() + per, &mut still);
        let _ = std::fs::write(&min_path, &min);
        let _ = std::fs::remove_file(&probe);
        let reproduce = match &args {
            Some(a) => format!(
                "target/release/apart {}",
                a.iter()
                    .map(|x| findings::shell_quote(
                        &x.replace("{}", &min_path.display().to_string())
                    ))
                    .collect::<Vec<_>>()
                    .join(" ")
            ),
            None => format!(
                "APART_FUZZ_TARGETS={tname} APART_FUZZ_REPRO={} cargo test --release --test fuzz",
                min_path.display()
            ),
        };
        let mut d = desc.clone();
        d.push_str(&format!(
            "minimized: {} ({} bytes, {} tries, {:.1} s)\nreproduce minimized: {reproduce}\n",
            min_path.display(),
            min.len(),
            tries,
            started.elapsed().as_secs_f64()
        ));
        let _ = std::fs::write(tdir.join(format!("{id}.txt")), d);
        println!(
            "fuzz: minimized {tname}/{id}: {} → {} bytes ({} tries): {}",
            input.len(),
            min.len(),
            tries,
            min_path.display()
        );
    }
}

/// Checks the harness itself before fuzzing: a panic, an allocation beyond the limit, an
/// endless loop and a two-line error, each run through a worker as a reader input is, must
/// come back as `panic`, `oom`, `hang` and `multi-line-error`, and a plain input as clean.
pub fn self_test(cfg: &Config, log: &Path) -> Result<(), String> {
    let mut c = cfg.clone();
    c.timeout = Duration::from_millis(300);
    let dir = cfg
        .out
        .join("tmp")
        .join(format!("selftest-{}", std::process::id()));
    std::fs::create_dir_all(&dir).map_err(|e| e.to_string())?;
    let cases = [
        ("panic", Some("panic")),
        ("oom", Some("oom")),
        ("hang", Some("hang")),
        ("multi-line", Some("multi-line-error")),
        ("fine", None),
    ];
    let start = Instant::now();
    for (input, want) in cases {
        let f = dir.join(format!("{input}.txt"));
        std::fs::write(&f, input).map_err(|e| e.to_string())?;
        let got = run_one(&c, Target::SelfTest, &f, log);
        if got.as_ref().map(|(class, _)| class.as_str()) != want {
            let _ = std::fs::remove_dir_all(&dir);
            return Err(format!("input {input:?} gave {got:?}, expected {want:?}"));
        }
    }
    let _ = std::fs::remove_dir_all(&dir);
    println!(
        "fuzz: self-test: a panic, an OOM, a hang and a two-line error are detected ({:.1} s)",
        start.elapsed().as_secs_f64()
    );
    Ok(())
}
