//! Property tests: cut-set enumeration against all subsets, and the AND/OR
//! graph against a brute-force recursive enumeration of assembly trees, on
//! small random relational models (degenerate on purpose: repeated normals,
//! coaxial and non-coaxial threads, attachments blocked by their own parts).

use apart::io::relational::ModelBuilder;
use apart::relational::*;
use num_bigint::BigUint;
use num_traits::{One, Zero};
use proptest::prelude::*;
use std::collections::{BTreeSet, HashMap};

/// Connectivity by a plain search over the model's contacts (independent of `Connections`).
fn connected(m: &Model, s: u64) -> bool {
    let Some(start) = (0..m.len()).find(|&i| s >> i & 1 == 1) else {
        return false;
    };
    let mut seen = 1u64 << start;
    let mut stack = vec![start];
    while let Some(p) = stack.pop() {
        for c in &m.contacts {
            for (a, b) in [(c.parts[0], c.parts[1]), (c.parts[1], c.parts[0])] {
                if a == p && s >> b & 1 == 1 && seen >> b & 1 == 0 {
                    seen |= 1 << b;
                    stack.push(b);
                }
            }
        }
    }
    seen == s
}

/// All decompositions `{x, s∖x}` of `s`, x not holding the first part, by brute force.
fn brute_decompositions(m: &Model, s: u64) -> BTreeSet<u64> {
    let first = s & s.wrapping_neg();
    let mut out = BTreeSet::new();
    let mut x = s;
    loop {
        x = (x - 1) & s;
        if x == 0 {
            break;
        }
        if x & first == 0 && connected(m, x) && connected(m, s & !x) {
            out.insert(x);
        }
    }
    out
}

type ContactRecipe = (u8, u8, u8, u8);

fn random_model(
    n: usize,
    extra: &[(usize, usize)],
    contacts: &[ContactRecipe],
    atts: &[(u8, u8, u8, u8)],
) -> Model {
    let normals = [
        [0, 0, 1],
        [0, 0, -1],
        [1, 0, 0],
        [0, 1, 0],
        [1, 1, 0],
        [0, 1, 1],
        [-1, 0, 0],
        [0, 0, 1],
    ];
    let mut b = ModelBuilder::new();
    for i in 0..n {
        b.part(&format!("p{i}"));
    }
    let mut edges: Vec<(usize, usize)> = (1..n)
        .map(|i| (extra.get(i).map_or(0, |e| e.0) % i, i))
        .collect();
    for &(a, c) in extra {
        let (a, c) = (a % n, c % n);
        if a != c {
            edges.push((a.min(c), a.max(c)));
        }
    }
    let mut k = 0;
    for (e, &(p, q)) in edges.iter().enumerate() {
        let recipe = contacts[e % contacts.len()];
        for rep in 0..=(recipe.3 % 2) as usize {
            let r = if rep == 0 {
                recipe
            } else {
                contacts[(e + 1) % contacts.len()]
            };
            let (pn, qn) = (format!("p{p}"), format!("p{q}"));
            let name = format!("c{k}");
            k += 1;
            match r.0 % 7 {
                0..=3 => {
                    b.planar(&name, &pn, &qn, normals[r.1 as usize % normals.len()]);
                }
                kind => {
                    let dir = [[1, 0, 0], [0, 1, 0], [0, 0, 1]][r.1 as usize % 3];
                    let point = [[0, 0, 0], [0, 0, 0], [1, 0, 0]][r.2 as usize % 3];
                    let (t, pitch) = match kind {
                        4 => ("cylindrical", None),
                        5 => ("slot", None),
                        _ => (
                            "threaded-cylindrical",
                            if r.2 % 2 == 0 { Some(1) } else { None },
                        ),
                    };
                    b.axial(&name, t, [&pn, &qn], point, dir, pitch);
                }
            }
        }
    }
    for (i, &(t, g, bl, kind)) in atts.iter().enumerate() {
        let target = format!("c{}", t as usize % k);
        // mostly the attached contact itself (releasable), sometimes another contact or a part
        let agent = match g % 4 {
            0 => format!("c{}", g as usize / 4 % k),
            1 => format!("p{}", g as usize / 4 % n),
            _ => target.clone(),
        };
        let blocked: Vec<String> = if bl % 4 == 0 {
            vec![format!("p{}", bl as usize / 3 % n)]
        } else {
            vec![]
        };
        let blocked: Vec<&str> = blocked.iter().map(String::as_str).collect();
        let kind = ["clip", "pressure", "screw", "glue"][kind as usize % 4];
        b.attachment(&format!("a{i}"), kind, &[&target], &[&agent], &blocked);
    }
    b.build().expect("random models are valid")
}

/// The number of assembly trees by brute force: every feasible split of every subset.
fn brute_trees(
    m: &Model,
    spec: &FeasibilitySpec,
    s: u64,
    memo: &mut HashMap<u64, BigUint>,
) -> BigUint {
    if s.count_ones() == 1 {
        return BigUint::one();
    }
    if let Some(v) = memo.get(&s) {
        return v.clone();
    }
    let mut test = spec.build::<u64>(m);
    let mut total = BigUint::zero();
    for x in brute_decompositions(m, s) {
        let y = s & !x;
        let d = Decomposition {
            model: m,
            assembly: &s,
            moving: &x,
            fixed: &y,
        };
        if test.test(&d).unwrap().is_feasible() {
            total += brute_trees(m, spec, x, memo) * brute_trees(m, spec, y, memo);
        }
    }
    memo.insert(s, total.clone());
    total
}

fn hyperarc_set(
    g: &apart::plan::AndOrGraph<Origin>,
) -> BTreeSet<(Vec<usize>, Vec<usize>, Vec<usize>)> {
    g.hyperarcs
        .iter()
        .map(|h| {
            (
                g.nodes[h.parent].to_vec(),
                g.nodes[h.children[0]].to_vec(),
                g.nodes[h.children[1]].to_vec(),
            )
        })
        .collect()
}

proptest! {
    #![proptest_config(crate::prop_config(300))]

    #[test]
    fn cut_sets_match_all_subsets(n in 2usize..8, extra in prop::collection::vec((0usize..8, 0usize..8), 0..10),
                                  sub in any::<u64>()) {
        let m = random_model(n, &extra, &[(0, 0, 0, 0)], &[]);
        let g = Connections::<u64>::of(&m);
        let full = (1u64 << n) - 1;
        // the whole assembly and a random connected subassembly
        let mut s = sub & full;
        if !connected(&m, s) { s = full; }
        for s in [full, s] {
            if s.count_ones() < 2 { continue; }
            let got = decompositions(&g, &s);
            let xs: BTreeSet<u64> = got.iter().map(|(x, _)| *x).collect();
            prop_assert_eq!(xs.len(), got.len(), "a decomposition enumerated twice");
            for (x, y) in &got { prop_assert_eq!(x | y, s); prop_assert_eq!(x & y, 0); }
            prop_assert_eq!(xs, brute_decompositions(&m, s));
            // the PartSet path enumerates the same
            let gp = Connections::<apart::blocking::PartSet>::of(&m);
            let sp = apart::relational::Bits::to_part_set(&s, n);
            let got_p: BTreeSet<Vec<usize>> = decompositions(&gp, &sp).iter().map(|(x, _)| x.to_vec()).collect();
            let got_u: BTreeSet<Vec<usize>> = got.iter().map(|(x, _)| apart::relational::Bits::to_vec(x)).collect();
            prop_assert_eq!(got_p, got_u);
        }
    }

    #[test]
    fn and_or_graph_matches_brute_force(
        n in 2usize..7,
        extra in prop::collection::vec((0usize..7, 0usize..7), 0..6),
        contacts in prop::collection::vec((0u8..7, 0u8..8, 0u8..3, 0u8..2), 1..8),
        atts in prop::collection::vec((0u8..20, 0u8..20, 0u8..9, 0u8..4), 0..3),
        stab in 0usize..5,
    ) {
        let m = random_model(n, &extra, &contacts, &atts);
        let spec = FeasibilitySpec {
            stability: if stab == 4 { StabilitySpec::Fixtures } else { StabilitySpec::MaxDof(stab) },
            ..FeasibilitySpec::default()
        };
        let full = (1u64 << n) - 1;
        let want = brute_trees(&m, &spec, full, &mut HashMap::new());
        let r = generate_and_or_graph(&m, &spec, GenerateOptions::default()).unwrap();
        prop_assert_eq!(r.graph.count_trees(), want.clone());
        prop_assert_eq!(r.inferred_feasible + r.inferred_infeasible, 0);
        // The pruning test infers, never changes the graph.
        let p = generate_and_or_graph(&m, &spec, GenerateOptions {
            prune: true,
            ..GenerateOptions::default()
        }).unwrap();
        prop_assert_eq!(p.graph.count_trees(), want);
        prop_assert_eq!(hyperarc_set(&p.graph), hyperarc_set(&r.graph));
        prop_assert_eq!(p.cut_sets(), r.cut_sets());
        prop_assert!(p.analysed <= r.analysed);
        // Every cut-set of every node is analysed once without pruning.
        let g = Connections::<u64>::of(&m);
        let total: usize = r.graph.nodes.iter().map(|s| {
            let s: u64 = s.iter().map(|i| 1u64 << i).sum();
            if s.count_ones() < 2 { 0 } else { decompositions(&g, &s).len() }
        }).sum();
        prop_assert_eq!(r.analysed as usize, total);
    }
}

#[test]
fn tables_small_n_by_brute_force_closed_forms() {
    use apart::relational::complexity::{Connectivity, closed_form, closed_form_pruned, run};
    for c in [Connectivity::Chain, Connectivity::Complete] {
        for shape in TreeShape::ALL {
            for n in 2..=8 {
                let r = run(c, shape, n, false);
                assert_eq!(
                    BigUint::from(r.analysed),
                    closed_form(c, shape, n),
                    "{c:?} {shape:?} {n}"
                );
                let p = run(c, shape, n, true);
                if let Some(want) = closed_form_pruned(c, shape, n) {
                    assert_eq!(
                        BigUint::from(p.analysed),
                        want,
                        "pruned {c:?} {shape:?} {n}"
                    );
                }
                assert_eq!(p.graph.count_trees(), r.graph.count_trees());
                // the shapes are what the oracles promise
                let one_arc = r.graph.out.iter().all(|o| o.len() <= 1);
                assert_eq!(one_arc, shape != TreeShape::Network || n == 2);
            }
        }
    }
}
