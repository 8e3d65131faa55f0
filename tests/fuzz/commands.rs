//! The `apart` command lines the planner driver runs, per input format.

use crate::rng::Rng;
use crate::targets::Target;
use std::path::Path;

/// The input formats the driver feeds the binary, with their weights.
pub const FORMATS: [(Target, usize); 8] = [
    (Target::Json2, 3),
    (Target::Json3, 2),
    (Target::Obj, 2),
    (Target::Contact, 3),
    (Target::Relational, 2),
    (Target::Oracle, 1),
    (Target::Rows, 2),
    (Target::Dimacs, 2),
];

fn s(v: &[&str]) -> Vec<String> {
    v.iter().map(|x| x.to_string()).collect()
}

/// A command for an input of format `t` (`{}` the input, `model` the relational model for
/// oracle tables); `small` allows the exponential methods.
pub fn command(rng: &mut Rng, t: Target, model: Option<&Path>, small: bool) -> Vec<String> {
    let k = *rng.pick(&["naive", "robust"]);
    match t {
        Target::Json2 | Target::Json3 | Target::Obj => {
            let mut c = vec![
                s(&["partition", "{}"]),
                s(&["partition", "--all", "--json", "{}"]),
                s(&["partition", "--all", "--kernel", k, "{}"]),
                s(&[
                    "partition",
                    "--motion",
                    "infinitesimal",
                    "--all",
                    "--json",
                    "{}",
                ]),
                s(&[
                    "partition",
                    "--motion",
                    "infinitesimal",
                    "--all",
                    "--kernel",
                    k,
                    "{}",
                ]),
                s(&[
                    "partition",
                    "--motion",
                    "infinitesimal",
                    "--all",
                    "--count",
                    "{}",
                ]),
                s(&["sequence", "--count", "--json", "{}"]),
                s(&["sequence", "--dot", "{}"]),
                s(&["render", "{}", "-o", "out.svg"]),
            ];
            if small {
                c.push(s(&[
                    "partition",
                    "--motion",
                    "infinitesimal",
                    "--method",
                    "rays",
                    "--json",
                    "{}",
                ]));
            }
            rng.pick(&c).clone()
        }
        Target::Contact => {
            let mut c = vec![
                s(&["partition", "--motion", "infinitesimal", "{}"]),
                s(&[
                    "partition",
                    "--motion",
                    "infinitesimal",
                    "--all",
                    "--json",
                    "{}",
                ]),
                s(&[
                    "partition",
                    "--motion",
                    "infinitesimal",
                    "--all",
                    "--count",
                    "{}",
                ]),
                s(&[
                    "partition",
                    "--motion",
                    "infinitesimal",
                    "--all",
                    "--kernel",
                    k,
                    "{}",
                ]),
            ];
            if small {
                c.push(s(&[
                    "partition",
                    "--motion",
                    "infinitesimal",
                    "--method",
                    "rays",
                    "--json",
                    "{}",
                ]));
            }
            rng.pick(&c).clone()
        }
        Target::Relational => {
            let c = [
                s(&["andor", "{}", "--count"]),
                s(&["andor", "{}", "--json"]),
                s(&["andor", "{}", "--prune", "--count"]),
                s(&["andor", "{}", "--geometric", "global", "--count"]),
                s(&[
                    "andor",
                    "{}",
                    "--geometric",
                    "off",
                    "--mechanical",
                    "off",
                    "--count",
                ]),
                s(&["andor", "{}", "--max-dof", "1", "--count"]),
                s(&[
                    "andor",
                    "{}",
                    "--trees",
                    "3",
                    "--sequences",
                    "3",
                    "--choose",
                    "parallel",
                ]),
                s(&["andor", "{}", "--choose", "reorientations", "--json"]),
                s(&["andor", "{}", "--dot"]),
            ];
            rng.pick(&c).clone()
        }
        Target::Oracle => {
            let m = model.expect("a model").display().to_string();
            let c = [
                vec![
                    "andor".to_string(),
                    m.clone(),
                    "--oracle".into(),
                    "{}".into(),
                    "--count".into(),
                ],
                vec![
                    "andor".to_string(),
                    m.clone(),
                    "--oracle".into(),
                    "{}".into(),
                    "--prune".into(),
                    "--json".into(),
                ],
                vec![
                    "andor".to_string(),
                    m,
                    "--oracle".into(),
                    "{}".into(),
                    "--trees".into(),
                    "2".into(),
                ],
            ];
            rng.pick(&c).clone()
        }
        Target::Rows => {
            let c = [
                s(&["arrangement", "{}"]),
                s(&["arrangement", "{}", "--faces", "--json"]),
                s(&["arrangement", "{}", "--kernel", k]),
                s(&["arrangement", "{}", "--max-faces", "1000"]),
            ];
            rng.pick(&c).clone()
        }
        Target::Dimacs => {
            let c = [
                s(&["gadget", "--cnf", "{}", "-o", "out.json"]),
                s(&[
                    "gadget", "--cnf", "{}", "-o", "out.json", "--svg", "out.svg",
                ]),
                s(&[
                    "gadget",
                    "--cnf",
                    "{}",
                    "--sequence",
                    "powers-of-two",
                    "-o",
                    "out.json",
                ]),
                s(&["gadget", "verify", "--cnf", "{}", "--json"]),
                s(&["gadget", "verify", "--cnf", "{}"]),
            ];
            rng.pick(&c).clone()
        }
        Target::Cli | Target::SelfTest => unreachable!("no command for {}", t.name()),
    }
}

/// The arguments of `apart cone`: a few normals, exact numbers and junk.
pub fn cone_args(rng: &mut Rng) -> Vec<String> {
    let mut a = vec!["cone".to_string()];
    if rng.chance(1, 2) {
        a.push("--json".into());
    }
    if rng.chance(1, 4) {
        a.push("--steps".into());
    }
    for _ in 0..rng.range(0, 12) {
        let mut n = Vec::new();
        for _ in 0..3 {
            n.push(match rng.below(8) {
                0 => {
                    // at most a few thousand digits: command lines have a length limit
                    let x = crate::mutate::extreme_number(rng);
                    if x.len() > 5000 {
                        crate::mutate::huge_digits(rng, 5000)
                    } else {
                        x
                    }
                }
                1 => format!("{}/{}", rng.range(0, 9) as i64 - 4, rng.range(0, 5)),
                2 => "0".into(),
                _ => (rng.range(0, 6) as i64 - 3).to_string(),
            });
        }
        if rng.chance(1, 10) {
            n.pop();
        }
        let sep = if rng.chance(1, 4) { ", " } else { " " };
        a.push(n.join(sep));
    }
    a
}
