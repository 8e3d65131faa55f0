//! The targets (one per reader, plus the planner driver), their corpora and the in-process
//! execution of one input.

use crate::findings::{head, normalize, short, template};
use apart::io::dimacs::ToDimacs;
use std::path::{Path, PathBuf};

/// A fuzz target.
#[derive(Clone, Copy, PartialEq, Eq, Hash, Debug)]
pub enum Target {
    /// Planar assembly JSON: `apart::io::read_assembly2`.
    Json2,
    /// Polyhedral assembly JSON: `apart::io::parse_json` + `assembly3_from_json`.
    Json3,
    /// Wavefront OBJ: `apart::io::read_obj`.
    Obj,
    /// Contact models: `apart::io::contact::contact_model_from_json`.
    Contact,
    /// Relational models: `apart::io::relational::parse_model`.
    Relational,
    /// Oracle tables: `apart::io::relational::parse_oracle_file` (against a fixture model).
    Oracle,
    /// Rows files: `apart::io::rows::parse_rows`.
    Rows,
    /// DIMACS CNF: `apart::io::dimacs::parse_dimacs`.
    Dimacs,
    /// The planners through the `apart` binary (subprocesses).
    Cli,
    /// The harness's own check (not in [`Target::ALL`]): inputs `panic`, `oom`, `hang` and
    /// `multi-line` must be classified as such, anything else accepted.
    SelfTest,
}

impl Target {
    /// Every target, in the order they run.
    pub const ALL: [Target; 9] = [
        Target::Json2,
        Target::Json3,
        Target::Obj,
        Target::Contact,
        Target::Relational,
        Target::Oracle,
        Target::Rows,
        Target::Dimacs,
        Target::Cli,
    ];

    /// The name used in `APART_FUZZ_TARGETS` and in the findings directory.
    pub fn name(self) -> &'static str {
        match self {
            Target::Json2 => "json2",
            Target::Json3 => "json3",
            Target::Obj => "obj",
            Target::Contact => "contact",
            Target::Relational => "relational",
            Target::Oracle => "oracle",
            Target::Rows => "rows",
            Target::Dimacs => "dimacs",
            Target::Cli => "cli",
            Target::SelfTest => "selftest",
        }
    }

    /// The target of a name.
    pub fn from_name(s: &str) -> Option<Target> {
        if s == "selftest" {
            return Some(Target::SelfTest);
        }
        Target::ALL.into_iter().find(|t| t.name() == s)
    }

    /// The file extension of its inputs.
    pub fn ext(self) -> &'static str {
        match self {
            Target::Obj => "obj",
            Target::Dimacs => "cnf",
            _ => "json",
        }
    }

    /// The `apart` command that reads such a file (`FILE` stands for it).
    pub fn cli_hint(self) -> &'static str {
        match self {
            Target::Json2 | Target::Json3 | Target::Obj => "apart partition FILE",
            Target::Contact => "apart partition --motion infinitesimal FILE",
            Target::Relational => "apart andor FILE",
            Target::Oracle => "apart andor MODEL --oracle FILE",
            Target::Rows => "apart arrangement FILE",
            Target::Dimacs => "apart gadget --cnf FILE -o /dev/null",
            Target::Cli => "(the command is in the finding)",
            Target::SelfTest => "(none)",
        }
    }

    /// Dictionary tokens of the format (added to the common ones).
    pub fn tokens(self) -> &'static [&'static str] {
        match self {
            Target::Json2 => &[
                "\"polygon\": [[0,0],[1,0],[1,1]]",
                "[\"1/2\", \"0.5\"]",
                "[0,0]",
            ],
            Target::Json3 => &[
                "\"pieces\": [{\"vertices\": []}]",
                "[0,0,0]",
                "\"vertices\"",
            ],
            Target::Obj => &[
                "o A\n",
                "g p\n",
                "v 0 0 0\n",
                "f 1 2 3\n",
                "f -1 -2 -3\n",
                "f 1/1/1 2//2 3\n",
                "vt ",
                "vn ",
                "s off\n",
                "usemtl ",
            ],
            Target::Contact => &[
                "\"any_of\"",
                "\"cylinder\"",
                "\"thread\"",
                "\"axis\"",
                "\"pitch\"",
                "\"polygon\"",
                "\"dimension\": 2",
                "\"dimension\": 3",
                "\"radius\"",
            ],
            Target::Relational => &[
                "\"type\": \"planar\"",
                "\"cylindrical\"",
                "\"slot\"",
                "\"threaded\"",
                "\"clip\"",
                "\"pressure\"",
                "\"screw\"",
                "\"glue\"",
                "\"back\"",
                "\"forward\"",
                "\"attachments\"",
                "\"relationships\"",
                "\"part-contact\"",
                "\"target-attachment\"",
                "\"agent-attachment\"",
                "\"blocking-part-attachment\"",
                "\"shape\"",
                "\"location\"",
                "\"axis\"",
                "\"targets\"",
                "\"agents\"",
                "\"blocked_by\"",
            ],
            Target::Oracle => &[
                "\"geometric\"",
                "\"mechanical\"",
                "\"stability\"",
                "\"feasibility\"",
                "\"default\"",
                "\"decompositions\"",
                "\"sides\"",
                "\"feasible\"",
                "\"subassemblies\"",
                "\"stable\"",
            ],
            Target::Rows => &[
                "\"dimension\": 256",
                "\"dimension\": 257",
                "\"rows\": [[]]",
                "\"1e3999\"",
                "\"1e-3999\"",
            ],
            Target::Dimacs => &[
                "p cnf 3 1\n",
                "1 -2 3 0\n",
                " 0",
                "%\n0\n",
                "c x\n",
                "-2147483648",
            ],
            Target::Cli | Target::SelfTest => &[],
        }
    }
}

/// One seed input.
#[derive(Clone, Debug)]
pub struct Seed {
    /// The fixture it came from (relative path) or `generated:…`.
    pub name: String,
    /// Its bytes.
    pub bytes: Vec<u8>,
}

/// A relational model from the fixtures (the oracle target's tables refer to its parts).
pub struct RelModel {
    /// The fixture.
    pub path: PathBuf,
    /// The model.
    pub model: apart::relational::Model,
    /// Its part names.
    pub names: Vec<String>,
}

/// The corpus of one target.
pub struct Corpus {
    /// The seeds.
    pub seeds: Vec<Seed>,
    /// Every file under `fixtures/` (splice partners for every target).
    pub pool: Vec<Vec<u8>>,
    /// The relational models of the fixtures.
    pub models: Vec<RelModel>,
}

/// The repository's `fixtures/` directory.
pub fn fixtures_dir() -> PathBuf {
    Path::new(env!("CARGO_MANIFEST_DIR")).join("fixtures")
}

/// Every file under `fixtures/`, sorted, with its path relative to the repository.
pub fn fixture_files() -> Vec<(String, Vec<u8>)> {
    fn walk(dir: &Path, out: &mut Vec<PathBuf>) {
        let Ok(rd) = std::fs::read_dir(dir) else {
            return;
        };
        for e in rd.flatten() {
            let p = e.path();
            if p.is_dir() {
                walk(&p, out);
            } else {
                out.push(p);
            }
        }
    }
    let mut paths = Vec::new();
    walk(&fixtures_dir(), &mut paths);
    paths.sort();
    let root = Path::new(env!("CARGO_MANIFEST_DIR"));
    paths
        .into_iter()
        .filter_map(|p| {
            let bytes = std::fs::read(&p).ok()?;
            let rel = p.strip_prefix(root).unwrap_or(&p).display().to_string();
            Some((rel, bytes))
        })
        .collect()
}

/// The relational models among the fixtures.
pub fn relational_models(files: &[(String, Vec<u8>)]) -> Vec<RelModel> {
    let root = Path::new(env!("CARGO_MANIFEST_DIR"));
    files
        .iter()
        .filter(|(p, _)| p.ends_with(".json"))
        .filter_map(|(p, b)| {
            let model = apart::io::relational::parse_model(std::str::from_utf8(b).ok()?).ok()?;
            let names = model.parts.iter().map(|x| x.name.clone()).collect();
            Some(RelModel {
                path: root.join(p),
                model,
                names,
            })
        })
        .collect()
}

/// The corpus of a reader target: every fixture its reader accepts or whose extension is
/// its format's, and small generated inputs.
pub fn corpus(target: Target) -> Corpus {
    let files = fixture_files();
    let models = relational_models(&files);
    let mut seeds = Vec::new();
    for (name, bytes) in &files {
        if name.ends_with(".md") {
            continue;
        }
        let by_ext = match target {
            Target::Obj => name.ends_with(".obj"),
            Target::Dimacs => name.ends_with(".cnf"),
            _ => false,
        };
        if by_ext || (target != Target::Cli && accepts(target, bytes, &models)) {
            seeds.push(Seed {
                name: name.clone(),
                bytes: bytes.clone(),
            });
        }
    }
    for (i, g) in generated(target, &models).into_iter().enumerate() {
        seeds.push(Seed {
            name: format!("generated:{}:{i}", target.name()),
            bytes: g.into_bytes(),
        });
    }
    Corpus {
        seeds,
        pool: files.into_iter().map(|(_, b)| b).collect(),
        models,
    }
}

fn accepts(target: Target, bytes: &[u8], models: &[RelModel]) -> bool {
    let r = std::panic::catch_unwind(std::panic::AssertUnwindSafe(|| run(target, models, bytes)));
    matches!(r, Ok(Verdict::Ok(s)) if s == "ok")
}

/// Small generated inputs of each format.
fn generated(target: Target, models: &[RelModel]) -> Vec<String> {
    let sq = |x: i64, y: i64| {
        format!(
            "[[{x},{y}],[{},{y}],[{},{}],[{x},{}]]",
            x + 1,
            x + 1,
            y + 1,
            y + 1
        )
    };
    match target {
        Target::Json2 => {
            let mut v = vec![
                format!(r#"{{"parts":[{{"name":"a","polygon":{}}},{{"name":"b","polygon":{}}}]}}"#, sq(0, 0), sq(0, 1)),
                format!(r#"{{"name":"two in one","parts":[{{"name":"a","polygons":[{},{}]}},{{"name":"b","polygon":{}}}]}}"#, sq(0, 0), sq(1, 0), sq(0, 1)),
                r#"{"parts":[{"name":"t1","polygon":[[0,0],[2,0],[1,1]]},{"name":"t2","polygon":[["1","1"],["2.0","2"],["0","2"]]}]}"#.to_string(),
                r#"{"parts":[{"name":"a","polygon":[[0,0],["1/3",0],["1/3","1/7"],[0,"1/7"]]},{"name":"b","polygon":[["1/3",0],["2/3",0],["2/3","1/7"],["1/3","1/7"]]}]}"#.to_string(),
            ];
            let mut wall = Vec::new();
            for r in 0..3 {
                for c in 0..3 {
                    wall.push(format!(r#"{{"name":"w{r}{c}","polygon":{}}}"#, sq(c, r)));
                }
            }
            v.push(format!(r#"{{"parts":[{}]}}"#, wall.join(",")));
            v
        }
        Target::Json3 => {
            let cube = |x: i64, y: i64, z: i64| {
                let mut vs = Vec::new();
                for dx in 0..2 {
                    for dy in 0..2 {
                        for dz in 0..2 {
                            vs.push(format!("[{},{},{}]", x + dx, y + dy, z + dz));
                        }
                    }
                }
                format!(r#"{{"vertices":[{}]}}"#, vs.join(","))
            };
            vec![
                format!(r#"{{"parts":[{{"name":"a","pieces":[{}]}},{{"name":"b","pieces":[{}]}}]}}"#, cube(0, 0, 0), cube(0, 0, 1)),
                format!(r#"{{"parts":[{{"name":"a","pieces":[{},{}]}},{{"name":"b","pieces":[{}]}}]}}"#, cube(0, 0, 0), cube(1, 0, 0), cube(0, 0, 1)),
                format!(r#"{{"parts":[{{"name":"a","pieces":[{}]}},{{"name":"tet","pieces":[{{"vertices":[[0,0,1],[1,0,1],[0,1,1],["1/3","1/3",2]]}}]}}]}}"#, cube(0, 0, 0)),
            ]
        }
        Target::Obj => {
            let cube = |x: i64, z: i64, base: usize| {
                let mut s = String::new();
                for dx in 0..2 {
                    for dy in 0..2 {
                        for dz in 0..2 {
                            s.push_str(&format!("v {} {} {}\n", x + dx, dy, z + dz));
                        }
                    }
                }
                let f = [[1, 2, 4, 3], [5, 7, 8, 6], [1, 5, 6, 2], [3, 4, 8, 7], [1, 3, 7, 5], [2, 6, 8, 4]];
                for q in f {
                    s.push_str(&format!("f {} {} {} {}\n", q[0] + base, q[1] + base, q[2] + base, q[3] + base));
                }
                s
            };
            vec![
                format!("o A\ng A0\n{}o B\ng B0\n{}", cube(0, 0, 0), cube(0, 1, 8)),
                format!("# no faces: each piece is its vertices\no A\ng A0\n{}o B\ng B0\n{}", cube(0, 0, 0).lines().filter(|l| l.starts_with('v')).collect::<Vec<_>>().join("\n") + "\n", cube(0, 1, 8).lines().filter(|l| l.starts_with('v')).collect::<Vec<_>>().join("\n") + "\n"),
                "g only_groups_a\nv 0 0 0\nv 1 0 0\nv 0 1 0\nv 0 0 1\nf -4 -2 -3\nf -4 -3 -1\nf -4 -1 -2\nf -3 -2 -1\ng only_groups_b\nv 0 0 -1\nv 1 0 0\nv 0 1 0\nv 0 0 0\nf 5/1/1 6//1 7\n".to_string(),
            ]
        }
        Target::Contact => vec![
            r#"{"dimension": 2, "parts": ["A", "B"], "contacts": [{"parts": ["A", "B"], "point": [0, "1/2"], "normal": [0, 1]}]}"#.to_string(),
            r#"{"dimension": 3, "parts": ["A", "B", "C"], "contacts": [{"parts": ["A", "B"], "point": [0, 0, 1], "normal": [0, 0, 1]}, {"parts": ["B", "C"], "polygon": [[0,0,2],[1,0,2],[1,1,2],[0,1,2]], "normal": [0, 0, 1]}]}"#.to_string(),
        ],
        Target::Relational => {
            let mut v = Vec::new();
            for n in [2usize, 3, 5] {
                let parts: Vec<String> = (0..n).map(|i| format!(r#"{{"name":"p{i}"}}"#)).collect();
                let contacts: Vec<String> = (1..n)
                    .map(|i| format!(r#"{{"name":"c{i}","type":"planar","normal":[0,0,1],"back":"p{}","forward":"p{i}"}}"#, i - 1))
                    .collect();
                v.push(format!(r#"{{"name":"chain {n}","parts":[{}],"contacts":[{}]}}"#, parts.join(","), contacts.join(",")));
            }
            v
        }
        Target::Oracle => {
            let mut v = Vec::new();
            for m in models {
                let q = |s: &String| format!("\"{s}\"");
                let first = q(&m.names[0]);
                let rest: Vec<String> = m.names[1..].iter().map(q).collect();
                let all: Vec<String> = m.names.iter().map(q).collect();
                v.push(format!(
                    r#"{{"geometric": {{"default": true, "decompositions": [{{"sides": [[{first}], [{}]], "feasible": false}}]}}}}"#,
                    rest.join(",")
                ));
                v.push(format!(
                    r#"{{"comment": "all four", "geometric": {{"decompositions": []}}, "mechanical": {{"default": false}}, "feasibility": {{"default": true, "decompositions": [{{"sides": [[{first}], [{}]], "feasible": true}}]}}, "stability": {{"default": true, "subassemblies": [{{"parts": [{}], "stable": false}}]}}}}"#,
                    rest.join(","),
                    all.join(",")
                ));
            }
            v
        }
        Target::Rows => vec![
            r#"{"dimension": 3, "rows": [[1,0,0],[0,1,0],[0,0,1]]}"#.to_string(),
            r#"{"dimension": 2, "rows": [[1,"1/2"],["-0.5",1],[0,0]]}"#.to_string(),
            r#"{"dimension": 6, "rows": [[1,0,0,0,0,1],[0,1,0,0,1,0],[0,0,1,1,0,0],[1,1,1,0,0,0]]}"#.to_string(),
            r#"{"dimension": 1, "rows": []}"#.to_string(),
        ],
        Target::Dimacs => {
            let mut v = vec!["p cnf 0 0\n".to_string(), "p cnf 1 1\n1 0\n".to_string(), "p cnf 2 2\n1 -2 0 2\n 0\n".to_string()];
            for (n, m, s) in [(3, 5, 1u64), (6, 20, 2), (12, 40, 3)] {
                v.push(apart::families::random_ksat(n, m, 3, s).to_dimacs(&["generated"]));
            }
            v
        }
        Target::Cli | Target::SelfTest => Vec::new(),
    }
}

/// What one in-process input gave.
#[derive(Debug)]
pub enum Verdict {
    /// Accepted (`"ok"`) or refused cleanly (`"err: <normalised message>"`): the signature
    /// that decides whether the input is new behaviour worth keeping in the corpus.
    Ok(String),
    /// A defect: the class (`multi-line-error`, `long-error`, `empty-error`, `roundtrip`)
    /// and a one-line description.
    Finding(String, String),
}

/// Longest error message accepted as one readable line.
pub const MAX_ERROR_LEN: usize = 4096;

/// Checks an error message about `input`: one line, not empty, not huge.
pub fn check_error(msg: &str, input: &[u8]) -> Verdict {
    if msg.trim().is_empty() {
        return Verdict::Finding("empty-error".into(), "an empty error message".into());
    }
    // the description: the message's template (quotes and numbers abstracted over the whole
    // message, so that the key does not depend on where a huge quote is cut), then its start
    let template = short(&template(msg, input));
    if msg.contains(['\n', '\r']) {
        return Verdict::Finding(
            "multi-line-error".into(),
            format!(
                "error message of {} lines: {template} | {}",
                msg.lines().count().max(2),
                head(msg, 120)
            ),
        );
    }
    if msg.len() > MAX_ERROR_LEN {
        return Verdict::Finding(
            "long-error".into(),
            format!(
                "error message of {} bytes: {template} | {}",
                msg.len(),
                head(msg, 120)
            ),
        );
    }
    Verdict::Ok(format!("err: {}", normalize(msg, &[])))
}

fn roundtrip(what: &str, ok: bool, detail: impl FnOnce() -> String) -> Verdict {
    if ok {
        Verdict::Ok("ok".into())
    } else {
        Verdict::Finding("roundtrip".into(), format!("{what}: {}", detail()))
    }
}

/// Runs one input through a reader target (in this process; the caller catches panics and
/// bounds memory and time).
pub fn run(target: Target, models: &[RelModel], bytes: &[u8]) -> Verdict {
    let text = String::from_utf8_lossy(bytes);
    let text: &str = &text;
    match target {
        Target::Json2 => match apart::io::read_assembly2(text) {
            Err(e) => check_error(&e.to_string(), bytes),
            Ok(a) => {
                let j = apart::io::assembly2_to_json(&a);
                match apart::io::assembly2_from_json(&j) {
                    Err(e) => roundtrip("the written assembly is refused", false, || e.to_string()),
                    Ok(b) => roundtrip(
                        "writing, reading and writing again changes the assembly",
                        apart::io::assembly2_to_json(&b) == j,
                        || j.to_string().chars().take(200).collect(),
                    ),
                }
            }
        },
        Target::Json3 => {
            match apart::io::parse_json(text).and_then(|d| apart::io::assembly3_from_json(&d)) {
                Err(e) => check_error(&e.to_string(), bytes),
                Ok(_) => Verdict::Ok("ok".into()),
            }
        }
        Target::Obj => match apart::io::read_obj(text) {
            Err(e) => check_error(&e.to_string(), bytes),
            Ok(_) => Verdict::Ok("ok".into()),
        },
        Target::Contact => {
            let doc: serde_json::Value = match serde_json::from_str(text) {
                Ok(d) => d,
                Err(e) => return check_error(&format!("invalid JSON: {e}"), bytes),
            };
            match apart::io::contact::contact_model_from_json(&doc) {
                Err(e) => check_error(&e.to_string(), bytes),
                Ok(m) => {
                    let j = apart::io::contact::contact_model_to_json(&m);
                    match apart::io::contact::contact_model_from_json(&j) {
                        Err(e) => roundtrip("the written contact model is refused", false, || {
                            e.to_string()
                        }),
                        Ok(m2) => roundtrip(
                            "writing, reading and writing again changes the contact model",
                            apart::io::contact::contact_model_to_json(&m2) == j,
                            || j.to_string().chars().take(200).collect(),
                        ),
                    }
                }
            }
        }
        Target::Relational => match apart::io::relational::parse_model(text) {
            Err(e) => check_error(&e.to_string(), bytes),
            Ok(_) => Verdict::Ok("ok".into()),
        },
        Target::Oracle => {
            let Some(m) = oracle_model(models, text) else {
                return Verdict::Ok("no model".into());
            };
            match apart::io::relational::parse_oracle_file(&m.model, text) {
                Err(e) => check_error(&e.to_string(), bytes),
                Ok(_) => Verdict::Ok("ok".into()),
            }
        }
        Target::Rows => match apart::io::rows::parse_rows(Path::new("rows.json"), text) {
            Err(e) => check_error(&e.to_string(), bytes),
            Ok(_) => Verdict::Ok("ok".into()),
        },
        Target::Dimacs => match apart::io::dimacs::parse_dimacs(text) {
            Err(e) => check_error(&e.to_string(), bytes),
            Ok(cnf) => {
                let back = apart::io::dimacs::parse_dimacs(&cnf.to_dimacs(&[]));
                let same = back
                    .as_ref()
                    .is_ok_and(|b| b.num_vars == cnf.num_vars && b.clauses == cnf.clauses);
                roundtrip("the written formula reads back differently", same, || {
                    format!("{back:?}").chars().take(200).collect()
                })
            }
        },
        Target::SelfTest => match text.trim() {
            "panic" => panic!("the self-test's panic"),
            "oom" => {
                // beyond any limit the harness sets: the allocator refuses, the worker aborts
                let v: Vec<u8> = Vec::with_capacity(1 << 40);
                Verdict::Ok(format!("{}", v.capacity()))
            }
            "hang" => {
                let mut x = 0u64;
                loop {
                    x = std::hint::black_box(x.wrapping_add(1));
                }
            }
            "multi-line" => check_error("line one\nline two", bytes),
            _ => Verdict::Ok("ok".into()),
        },
        Target::Cli => unreachable!("the planner driver runs subprocesses"),
    }
}

/// The model an oracle text is about: the fixture model most of whose part names it quotes
/// (ties: the first in path order), so that an input alone determines the run.
pub fn oracle_model<'a>(models: &'a [RelModel], text: &str) -> Option<&'a RelModel> {
    let mut best: Option<(&RelModel, usize)> = None;
    for m in models {
        let hits = m
            .names
            .iter()
            .filter(|n| text.contains(&format!("\"{n}\"")))
            .count();
        if best.is_none_or(|(_, h)| hits > h) {
            best = Some((m, hits));
        }
    }
    best.map(|(m, _)| m)
}
