//! Helpers: fixtures as contact models, answers of a kernel, the brute-force oracle.

use apart::blocking::PartSet;
use apart::contact::{ContactModel, ContactRows, simplify};
use apart::exact::lp::{Constraint, LpAnswer, solve_checked};
use apart::exact::{RowKernel, RowSet, linalg};
use apart::io::load::{Source, load_contacts};
use apart::plan::{Infinitesimal, LocallyFree, MotionKind, SearchOptions};
use num_rational::BigRational;
use std::collections::BTreeMap;
use std::path::Path;

/// A fixture as the command line sees it: contact models as given, assemblies' contacts
/// simplified.
pub fn fixture_model(path: &Path) -> ContactModel {
    let l = load_contacts(path).unwrap_or_else(|e| panic!("{e}"));
    if l.source == Source::ContactModel {
        l.model
    } else {
        simplify(&l.model)
    }
}

/// Every locally free split on kernel `K`, certificates checked.
pub fn search<K: RowKernel>(rows: &ContactRows) -> Result<LocallyFree, String> {
    let p = Infinitesimal::<K>::new(rows.clone()).map_err(|e| e.to_string())?;
    let opts = SearchOptions {
        verify_certificates: K::EXACT,
        ..SearchOptions::default()
    };
    p.locally_free(&PartSet::full(rows.part_count()), &opts, &mut |_, _| {})
        .map_err(|e| e.to_string())
}

/// The moving sets (sorted part indices) and kinds of an answer.
pub fn splits_of(r: &LocallyFree) -> BTreeMap<Vec<usize>, MotionKind> {
    r.splits
        .iter()
        .map(|s| (s.moving.to_vec(), s.kind))
        .collect()
}

/// Brute force over all subsets with the LP (an independent code path: `solve_checked` on
/// row sets, every certificate verified; `rank` for the sliding case; every choice of
/// `any_of` alternatives enumerated): the locally free moving sets (not containing part 0)
/// and whether some witness is separating.
pub fn brute<K: RowKernel>(rows: &ContactRows) -> BTreeMap<Vec<usize>, MotionKind> {
    let n = rows.part_count();
    let d = rows.twist_dimension();
    let mut out = BTreeMap::new();
    for mask in 1u64..(1 << n) {
        if mask & 1 == 1 {
            continue;
        }
        let moving: Vec<bool> = (0..n).map(|i| mask >> i & 1 == 1).collect();
        // the constraints across, each a list of alternatives of oriented rows
        let mut cut: Vec<Vec<Vec<Vec<BigRational>>>> = Vec::new();
        for c in &rows.constraints {
            let (a, b) = (moving[c.parts[0]], moving[c.parts[1]]);
            if a == b {
                continue;
            }
            let s = if a { 1 } else { -1 };
            cut.push(
                c.alternatives
                    .iter()
                    .map(|alt| {
                        alt.iter()
                            .map(|&r| {
                                rows.rows
                                    .rational(r)
                                    .iter()
                                    .map(|x| x * BigRational::from_integer(s.into()))
                                    .collect()
                            })
                            .collect()
                    })
                    .collect(),
            );
        }
        let mut free = false;
        let mut separating = false;
        let mut choice = vec![0usize; cut.len()];
        loop {
            let mut r: Vec<Vec<BigRational>> = Vec::new();
            for (g, &a) in cut.iter().zip(&choice) {
                r.extend(g[a].iter().cloned());
            }
            if r.is_empty() {
                free = true;
            } else {
                let mut sum = vec![BigRational::from_integer(0.into()); d];
                for row in &r {
                    for (s, x) in sum.iter_mut().zip(row) {
                        *s += x;
                    }
                }
                let mut all = r.clone();
                all.push(sum);
                let set = RowSet::new(d, all).unwrap();
                let mut pattern = vec![Constraint::NonNegative; r.len()];
                pattern.push(Constraint::Positive);
                let report = solve_checked::<K>(&set, &pattern)
                    .unwrap_or_else(|e| panic!("{}: the certificate must verify: {e}", K::NAME));
                if matches!(report.answer, LpAnswer::Feasible { .. }) {
                    free = true;
                    separating = true;
                } else if linalg::rank::<K>(&RowSet::new(d, r).unwrap()).unwrap() < d {
                    free = true;
                }
            }
            // next choice
            let mut k = 0;
            while k < choice.len() {
                choice[k] += 1;
                if choice[k] < cut[k].len() {
                    break;
                }
                choice[k] = 0;
                k += 1;
            }
            if k == choice.len() {
                break;
            }
        }
        if free {
            let kind = if separating {
                MotionKind::Separating
            } else {
                MotionKind::Sliding
            };
            out.insert((1..n).filter(|&i| moving[i]).collect(), kind);
        }
    }
    out
}
