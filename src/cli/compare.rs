//! `apart compare [--count N] [--seed S] [--size K] [--rotate] [--decimal] [--json] [FILES...]`:
//! how often floating-point planners give wrong answers on degenerate contacts.
//!
//! On `N` random degenerate assemblies ([`crate::geom2::random_assembly`], reproducible from
//! the seed) or on the given files, runs `partition --all` on the exact kernel (the oracle)
//! and on the `robust` and `naive` float kernels, and reports per float kernel:
//! - the share of inputs whose **set of splits** differs from the exact one, with the
//!   splits it misses, the splits it invents, and the inputs where it sees two parts
//!   overlapping (blocked in every direction) although they only touch;
//! - the share of inputs whose splits agree but where the **free directions** of some split
//!   differ, with the free sets that claim blocked directions free (unsafe: a motion picked
//!   there collides) and those that lose free directions (a tight slot vanishes).
//!
//! Free sets are compared exactly, as subsets of S¹: the float kernel reports its
//! directions as the exact values of its `f64` vectors, so a free direction rounded away
//! from the true one counts as a difference. See `proofs/float_kernels_wrong_answers.md`.

use super::common::{Progress, load_assembly2};
use super::{Error, Outcome};
use crate::arrangement::in_closed_arc;
use crate::blocking::{Ndbg, PartSet};
use crate::exact::{
    Exact, ExactBig, Kernel, KernelError, NaiveF64, RobustF64, format_rational, parse_rational,
};
use crate::geom2::{Assembly2, Family, Placement, SplitMix64, random_assembly, series_seed};
use crate::plan::{FreeDirections, TranslationNdbg2, partition_all};
use num_bigint::BigInt;
use num_integer::Integer;
use num_rational::BigRational;
use num_traits::Zero;
use serde_json::{Value, json};
use std::cmp::Ordering;
use std::collections::BTreeMap;
use std::fmt::Write;
use std::path::PathBuf;

/// The generator families, as a flag.
#[derive(Clone, Copy, Debug, PartialEq, Eq, clap::ValueEnum)]
pub enum FamilyChoice {
    /// Rectangles of a grid partition.
    Rectangles,
    /// Outlines of connected cell sets.
    Polyominoes,
    /// Grid cells cut by diagonals.
    Triangles,
    /// Squares and triangles.
    Mixed,
}

impl From<FamilyChoice> for Family {
    fn from(f: FamilyChoice) -> Family {
        match f {
            FamilyChoice::Rectangles => Family::Rectangles,
            FamilyChoice::Polyominoes => Family::Polyominoes,
            FamilyChoice::Triangles => Family::Triangles,
            FamilyChoice::Mixed => Family::Mixed,
        }
    }
}

/// Arguments of `apart compare`.
#[derive(clap::Args, Debug)]
pub struct CompareArgs {
    /// Assembly files (planar JSON) to compare on, instead of generated assemblies.
    pub files: Vec<PathBuf>,
    /// Number of generated assemblies.
    #[arg(long, default_value_t = 200, conflicts_with = "files")]
    pub count: usize,
    /// Seed of the series (input `i` is generated from a hash of the seed and `i`).
    #[arg(long, default_value_t = 1, conflicts_with = "files")]
    pub seed: u64,
    /// Parts per generated assembly (2 to 2000).
    #[arg(long, default_value_t = 8, conflicts_with = "files")]
    pub size: usize,
    /// Rotate every generated assembly by an exact Pythagorean rotation (a/c, b/c) and
    /// translate it by fractions, so no contact is axis-aligned.
    #[arg(long, conflicts_with = "files")]
    pub rotate: bool,
    /// Give generated assemblies decimal coordinates (scale 1/10 or 1/100, decimal
    /// translation; with --rotate only rotations with c = 5 or 25).
    #[arg(long, conflicts_with = "files")]
    pub decimal: bool,
    /// Translate every generated assembly further by (X, X), an exact number such as `1e7` or
    /// `123456.789` (far from the origin, an `f64` has fewer bits left for the fraction).
    #[arg(long, conflicts_with = "files", allow_hyphen_values = true)]
    pub offset: Option<String>,
    /// Generator families to cycle through (default: all four).
    #[arg(long, value_enum, conflicts_with = "files")]
    pub family: Vec<FamilyChoice>,
    /// Stop listing splits of one input after this many (inputs that reach it in any kernel
    /// are reported as truncated and left out of the rates).
    #[arg(long, default_value_t = 10_000, value_parser = super::common::positive_usize)]
    pub cap: usize,
    /// Write every generated input on which a float kernel is wrong into this directory
    /// (`compare-<index>.json`), to rerun with `apart partition`.
    #[arg(long, conflicts_with = "files")]
    pub save_failures: Option<PathBuf>,
    /// Print JSON.
    #[arg(long)]
    pub json: bool,
    /// No progress bar.
    #[arg(long, short)]
    pub quiet: bool,
}

/// The answer of one kernel: every split (by its moving side) with its free directions.
struct Answer {
    splits: BTreeMap<PartSet, Vec<FreeDirections>>,
    overlap: bool,
    truncated: bool,
}

fn answer<K: Kernel>(asm: &Assembly2, cap: usize) -> Result<Answer, KernelError> {
    let ndbg = TranslationNdbg2::<K>::new(asm)?;
    let Ok(all) = partition_all(&ndbg, &PartSet::full(asm.parts.len()), cap);
    let splits = all
        .splits
        .iter()
        .map(|s| {
            let free = ndbg.describe(&ndbg.free_set(&s.moving, &s.rest));
            (s.moving.clone(), free)
        })
        .collect();
    Ok(Answer {
        splits,
        overlap: !ndbg.full_pairs().is_empty(),
        truncated: all.truncated,
    })
}

/// How a float kernel's answer differs from the exact one on one input.
#[derive(Clone, Debug, Default, PartialEq, Eq)]
struct Diff {
    missed: usize,
    spurious: usize,
    overlap: bool,
    /// Common splits whose free sets differ.
    free_differ: usize,
    /// Common splits whose float free set contains directions the exact one does not.
    unsafe_free: usize,
    /// Common splits whose exact free set contains directions the float one does not.
    lost_free: usize,
    /// Common splits whose free sets differ in shape (number of isolated directions, of
    /// arcs, or the whole circle), not only in where the endpoints are.
    shape_differ: usize,
    /// Splits found by both kernels.
    common: usize,
}

impl Diff {
    fn splits_differ(&self) -> bool {
        self.missed > 0 || self.spurious > 0
    }
    fn any(&self) -> bool {
        self.splits_differ() || self.free_differ > 0 || self.overlap
    }
}

type V = [BigInt; 2];

fn is_zero(v: &V) -> bool {
    v[0].is_zero() && v[1].is_zero()
}

fn member(set: &[FreeDirections], d: &V) -> bool {
    set.iter().any(|f| match f {
        FreeDirections::At(p) => !is_zero(p) && ExactBig::dir_same(p, d),
        FreeDirections::Arc { from, to } => {
            !is_zero(from) && !is_zero(to) && in_closed_arc::<ExactBig>(from, to, d)
        }
        FreeDirections::Circle => true,
    })
}

/// A direction strictly inside the open counter-clockwise arc from `a` to `b` (all of S¹
/// but `a` when they are the same direction).
fn inside(a: &V, b: &V) -> V {
    let sum = ExactBig::add2(a, b);
    let v = match ExactBig::cross_sign(a, b) {
        crate::exact::Sign::Positive => sum,
        crate::exact::Sign::Negative => ExactBig::neg2(&sum),
        crate::exact::Sign::Zero if ExactBig::dir_same(a, b) => ExactBig::neg2(a),
        crate::exact::Sign::Zero => [-&a[1], a[0].clone()],
    };
    let g = v[0].gcd(&v[1]);
    [&v[0] / &g, &v[1] / &g]
}

/// `(exact ⊆ float, float ⊆ exact)` for two finite unions of closed arcs and points of S¹,
/// decided exactly: both sets are constant on the open arcs between consecutive endpoints,
/// so testing every endpoint and one direction inside each such arc decides both inclusions.
fn inclusions(exact: &[FreeDirections], float: &[FreeDirections]) -> (bool, bool) {
    let mut points: Vec<V> = exact
        .iter()
        .chain(float)
        .flat_map(|f| match f {
            FreeDirections::At(p) => vec![p.clone()],
            FreeDirections::Arc { from, to } => vec![from.clone(), to.clone()],
            FreeDirections::Circle => vec![],
        })
        .filter(|v| !is_zero(v))
        .collect();
    points.sort_by(ExactBig::polar_cmp);
    points.dedup_by(|a, b| ExactBig::polar_cmp(a, b) == Ordering::Equal);
    let mut tests = Vec::with_capacity(2 * points.len() + 1);
    for k in 0..points.len() {
        tests.push(points[k].clone());
        tests.push(inside(&points[k], &points[(k + 1) % points.len()]));
    }
    if tests.is_empty() {
        tests.push([BigInt::from(1), BigInt::zero()]);
    }
    let (mut e_in_f, mut f_in_e) = (true, true);
    for d in &tests {
        let (e, f) = (member(exact, d), member(float, d));
        e_in_f &= !e || f;
        f_in_e &= !f || e;
    }
    (e_in_f, f_in_e)
}

/// `(isolated directions, arcs, whole circle)` of a free set.
fn shape(set: &[FreeDirections]) -> (usize, usize, bool) {
    let points = set
        .iter()
        .filter(|f| matches!(f, FreeDirections::At(_)))
        .count();
    let arcs = set
        .iter()
        .filter(|f| matches!(f, FreeDirections::Arc { .. }))
        .count();
    (points, arcs, set.contains(&FreeDirections::Circle))
}

fn diff(exact: &Answer, float: &Answer) -> Diff {
    let mut d = Diff {
        overlap: float.overlap,
        ..Diff::default()
    };
    for (s, free) in &exact.splits {
        match float.splits.get(s) {
            None => d.missed += 1,
            Some(ffree) => {
                d.common += 1;
                let (e_in_f, f_in_e) = inclusions(free, ffree);
                d.free_differ += (!e_in_f || !f_in_e) as usize;
                d.lost_free += !e_in_f as usize;
                d.unsafe_free += !f_in_e as usize;
                d.shape_differ += (shape(free) != shape(ffree)) as usize;
            }
        }
    }
    d.spurious = float
        .splits
        .keys()
        .filter(|s| !exact.splits.contains_key(s))
        .count();
    d
}

/// Totals of one float kernel over the inputs.
#[derive(Clone, Debug, Default)]
struct Tally {
    compared: usize,
    refused: usize,
    splits_differ: usize,
    free_differ_only: usize,
    shape_differ_only: usize,
    missed: usize,
    inputs_missed: usize,
    spurious: usize,
    inputs_spurious: usize,
    overlap: usize,
    unsafe_free: usize,
    lost_free: usize,
    shape_free: usize,
    free_sets: usize,
}

impl Tally {
    fn add(&mut self, d: &Diff) {
        self.compared += 1;
        if d.splits_differ() {
            self.splits_differ += 1;
        } else if d.free_differ > 0 {
            self.free_differ_only += 1;
            self.shape_differ_only += (d.shape_differ > 0) as usize;
        }
        self.missed += d.missed;
        self.inputs_missed += (d.missed > 0) as usize;
        self.spurious += d.spurious;
        self.inputs_spurious += (d.spurious > 0) as usize;
        self.overlap += d.overlap as usize;
        self.unsafe_free += d.unsafe_free;
        self.lost_free += d.lost_free;
        self.shape_free += d.shape_differ;
        self.free_sets += d.common;
    }
}

/// `x / n` as a percentage with one decimal, computed exactly and rounded half up.
fn percent(x: usize, n: usize) -> String {
    if n == 0 {
        return "–".to_string();
    }
    let tenths = (x as u128 * 1000 + n as u128 / 2) / n as u128;
    format!("{}.{}%", tenths / 10, tenths % 10)
}

struct Input {
    label: String,
    asm: Assembly2,
}

const FLOAT_KERNELS: [&str; 2] = [RobustF64::NAME, NaiveF64::NAME];

fn generated_input(
    args: &CompareArgs,
    families: &[Family],
    offset: &Option<BigRational>,
    i: usize,
) -> Result<Input, Error> {
    let seed = series_seed(args.seed, i as u64);
    let family = families[i % families.len()];
    let g = random_assembly(family, args.size, seed);
    let mut m = Placement::random(
        &mut SplitMix64::new(seed.rotate_left(17)),
        args.rotate,
        args.decimal,
    );
    if let Some(o) = offset {
        m.translation = [&m.translation[0] + o, &m.translation[1] + o];
    }
    let g = g.placed(&m);
    let asm = g
        .assembly()
        .map_err(|e| Error::new(format!("generated input {i} ({}) is invalid: {e}", g.name)))?;
    Ok(Input {
        label: format!("#{i} {}", g.name),
        asm,
    })
}

/// Runs `apart compare`.
pub fn run(args: &CompareArgs) -> Result<Outcome, Error> {
    if args.files.is_empty() {
        if !(2..=2000).contains(&args.size) {
            return Err(Error::new(format!(
                "--size {} is out of range (2 to 2000 parts)",
                args.size
            )));
        }
        if args.count == 0 {
            return Err(Error::new("--count 0: nothing to compare"));
        }
    }
    let offset = args
        .offset
        .as_deref()
        .map(parse_rational)
        .transpose()
        .map_err(|e| Error::new(format!("--offset: {e}")))?;
    let families: Vec<Family> = if args.family.is_empty() {
        Family::ALL.to_vec()
    } else {
        args.family.iter().map(|&f| f.into()).collect()
    };
    if let Some(dir) = &args.save_failures {
        std::fs::create_dir_all(dir)
            .map_err(|e| Error::file(dir, format!("cannot create directory: {e}")))?;
    }
    let total = if args.files.is_empty() {
        args.count
    } else {
        args.files.len()
    };
    let progress = Progress::new(args.quiet, "comparing kernels");
    let mut tallies = [Tally::default(), Tally::default()];
    let mut truncated = 0usize;
    let mut failures: Vec<Value> = Vec::new();
    for i in 0..total {
        progress.update(i, total);
        let input = if args.files.is_empty() {
            generated_input(args, &families, &offset, i)?
        } else {
            let path = &args.files[i];
            Input {
                label: path.display().to_string(),
                asm: load_assembly2(path)?,
            }
        };
        let asm = &input.asm;
        let exact = if asm.fits_exact_i64() {
            answer::<Exact>(asm, args.cap)
        } else {
            answer::<ExactBig>(asm, args.cap)
        }
        .map_err(|e| Error::new(format!("{}: {e}", input.label)))?;
        let floats = [
            answer::<RobustF64>(asm, args.cap),
            answer::<NaiveF64>(asm, args.cap),
        ];
        if exact.truncated || floats.iter().any(|f| f.as_ref().is_ok_and(|a| a.truncated)) {
            truncated += 1;
            continue;
        }
        let mut wrong = Vec::new();
        for (k, f) in floats.iter().enumerate() {
            match f {
                Err(_) => tallies[k].refused += 1,
                Ok(a) => {
                    let d = diff(&exact, a);
                    tallies[k].add(&d);
                    if d.any() {
                        wrong.push(json!({
                            "kernel": FLOAT_KERNELS[k],
                            "missed_splits": d.missed,
                            "spurious_splits": d.spurious,
                            "overlap": d.overlap,
                            "free_sets_differ": d.free_differ,
                            "unsafe_free_sets": d.unsafe_free,
                            "lost_free_sets": d.lost_free,
                        }));
                    }
                }
            }
        }
        if !wrong.is_empty() {
            let mut rec =
                json!({"input": input.label, "exact_splits": exact.splits.len(), "kernels": wrong});
            if let (Some(dir), true) = (&args.save_failures, args.files.is_empty()) {
                let path = dir.join(format!("compare-{i:04}.json"));
                let text =
                    serde_json::to_string(&crate::io::assembly2_to_json(asm)).expect("json") + "\n";
                std::fs::write(&path, text)
                    .map_err(|e| Error::file(&path, format!("cannot write: {e}")))?;
                rec["file"] = json!(path.display().to_string());
            }
            failures.push(rec);
        }
    }
    progress.finish();
    let source = if args.files.is_empty() {
        let fams: Vec<&str> = families.iter().map(|f| f.name()).collect();
        json!({
            "generated": args.count, "seed": args.seed, "size": args.size,
            "rotate": args.rotate, "decimal": args.decimal, "families": fams,
            "offset": offset.as_ref().map(format_rational),
        })
    } else {
        json!({"files": args.files.iter().map(|p| p.display().to_string()).collect::<Vec<_>>()})
    };
    let share = |x: usize, n: usize| json!({"count": x, "of": n, "percent": percent(x, n)});
    let kernels: Vec<Value> = tallies
        .iter()
        .zip(FLOAT_KERNELS)
        .map(|(t, name)| {
            json!({
                "kernel": name,
                "compared": t.compared,
                "refused": t.refused,
                "wrong": share(t.splits_differ + t.free_differ_only, t.compared),
                "splits_differ": share(t.splits_differ, t.compared),
                "free_directions_differ": share(t.free_differ_only, t.compared),
                "free_directions_differ_in_shape": share(t.shape_differ_only, t.compared),
                "missed_splits": t.missed,
                "inputs_with_missed_splits": t.inputs_missed,
                "spurious_splits": t.spurious,
                "inputs_with_spurious_splits": t.inputs_spurious,
                "inputs_with_overlap_reported": t.overlap,
                "common_splits": t.free_sets,
                "unsafe_free_sets": t.unsafe_free,
                "lost_free_sets": t.lost_free,
                "free_sets_differing_in_shape": t.shape_free,
            })
        })
        .collect();
    if args.json {
        let out = json!({
            "oracle": "exact",
            "inputs": total,
            "truncated_inputs": truncated,
            "source": source,
            "kernels": kernels,
            "wrong_inputs": failures,
        });
        super::print_out(&(serde_json::to_string_pretty(&out).expect("json") + "\n"))?;
    } else {
        super::print_out(&text_report(args, &families, total, truncated, &tallies))?;
    }
    Ok(Outcome::Yes)
}

fn text_report(
    args: &CompareArgs,
    families: &[Family],
    total: usize,
    truncated: usize,
    tallies: &[Tally; 2],
) -> String {
    let mut s = String::new();
    if args.files.is_empty() {
        let fams: Vec<&str> = families.iter().map(|f| f.name()).collect();
        let coords = match (args.rotate, args.decimal) {
            (false, false) => "integer coordinates, axis-aligned",
            (true, false) => "rotated by Pythagorean rotations, fractional coordinates",
            (false, true) => "decimal coordinates, axis-aligned",
            (true, true) => "rotated, decimal coordinates",
        };
        let off = match &args.offset {
            Some(o) => format!(", offset by ({o}, {o})"),
            None => String::new(),
        };
        let _ = writeln!(
            s,
            "{total} generated assemblies of {} parts (seed {}, {}; {coords}{off}); oracle: exact kernel",
            args.size,
            args.seed,
            fams.join("/")
        );
    } else {
        let _ = writeln!(s, "{total} files; oracle: exact kernel");
    }
    if truncated > 0 {
        let _ = writeln!(
            s,
            "{truncated} inputs left out: more than {} splits (--cap)",
            args.cap
        );
    }
    for (t, name) in tallies.iter().zip(FLOAT_KERNELS) {
        let n = t.compared;
        let wrong = t.splits_differ + t.free_differ_only;
        let _ = writeln!(
            s,
            "\n{name}: wrong on {wrong} of {n} inputs ({})",
            percent(wrong, n)
        );
        let _ = writeln!(
            s,
            "  splits differ:                  {:>6} ({}): {} splits missed (in {} inputs), {} spurious (in {}); \
             overlap reported in {} inputs",
            t.splits_differ,
            percent(t.splits_differ, n),
            t.missed,
            t.inputs_missed,
            t.spurious,
            t.inputs_spurious,
            t.overlap
        );
        let _ = writeln!(
            s,
            "  splits agree, free sets differ: {:>6} ({}), in shape for {} ({})",
            t.free_differ_only,
            percent(t.free_differ_only, n),
            t.shape_differ_only,
            percent(t.shape_differ_only, n)
        );
        let _ = writeln!(
            s,
            "  free sets of the {} splits both found: {} claim blocked directions free, {} lose free \
             directions, {} differ in shape",
            t.free_sets, t.unsafe_free, t.lost_free, t.shape_free
        );
        if t.refused > 0 {
            let _ = writeln!(
                s,
                "  {} inputs refused (coordinates beyond the f64 range)",
                t.refused
            );
        }
    }
    s
}

#[cfg(test)]
mod tests {
    use super::*;

    fn v(x: i64, y: i64) -> V {
        [BigInt::from(x), BigInt::from(y)]
    }

    #[test]
    fn free_set_inclusions_are_exact() {
        let half = vec![FreeDirections::Arc {
            from: v(1, 0),
            to: v(-1, 0),
        }];
        let quarter = vec![FreeDirections::Arc {
            from: v(1, 0),
            to: v(0, 1),
        }];
        assert_eq!(inclusions(&half, &half), (true, true));
        assert_eq!(inclusions(&half, &quarter), (false, true));
        assert_eq!(inclusions(&quarter, &half), (true, false));
        // a tight slot rounded to a nearby direction: both unsafe and lost
        let slot = vec![FreeDirections::At(v(3, 4))];
        let rounded = vec![FreeDirections::At(v(6305039478318695, 8406719304424927))];
        assert_eq!(inclusions(&slot, &rounded), (false, false));
        // the same directions written with other (non-primitive) vectors are equal
        let slot2 = vec![FreeDirections::At(v(6, 8))];
        assert_eq!(inclusions(&slot, &slot2), (true, true));
        // an arc with an extra point, an arc wrapping through +x
        let wrap = vec![FreeDirections::Arc {
            from: v(0, -1),
            to: v(0, 1),
        }];
        let wrap_and_point = vec![wrap[0].clone(), FreeDirections::At(v(-1, 0))];
        assert_eq!(inclusions(&wrap, &wrap_and_point), (true, false));
        assert_eq!(inclusions(&[FreeDirections::Circle], &wrap), (false, true));
        assert_eq!(inclusions(&[], &[]), (true, true));
    }

    #[test]
    fn percentages_are_exact() {
        assert_eq!(percent(1, 3), "33.3%");
        assert_eq!(percent(2, 3), "66.7%");
        assert_eq!(percent(200, 200), "100.0%");
        assert_eq!(percent(0, 0), "–");
    }
}
