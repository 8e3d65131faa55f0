//! The examples of Homem de Mello & Sanderson: the product of Figures 3–5 and
//! Table 1 (graph of connections, cut-sets of Figure 13, the four feasible
//! decompositions of Section 5, the AND/OR graph of Figure 15), the assemblies
//! of Figures 6/8 and 9/10 (mechanical feasibility), Figure 22 (cones).

use apart::blocking::PartSet;
use apart::io::relational::parse_model;
use apart::relational::*;
use std::collections::BTreeSet;

fn fixture(name: &str) -> Model {
    let path = format!("{}/fixtures/relational/{name}", env!("CARGO_MANIFEST_DIR"));
    parse_model(&std::fs::read_to_string(&path).unwrap()).unwrap_or_else(|e| panic!("{path}: {e}"))
}

fn set(m: &Model, names: &[&str]) -> u64 {
    names.iter().map(|n| 1u64 << m.part_index(n).unwrap()).sum()
}

fn names(m: &Model, s: &PartSet) -> BTreeSet<String> {
    s.iter().map(|i| m.parts[i].name.clone()).collect()
}

/// All feasible decompositions of `s` under the paper's settings, as sets of names.
fn feasible(m: &Model, s: u64) -> BTreeSet<BTreeSet<String>> {
    let g = Connections::<u64>::of(m);
    let mut t = FeasibilitySpec::default().build::<u64>(m);
    let mut out = BTreeSet::new();
    for (x, y) in decompositions(&g, &s) {
        let d = Decomposition {
            model: m,
            assembly: &s,
            moving: &x,
            fixed: &y,
        };
        if t.test(&d).unwrap().is_feasible() {
            out.insert(
                x.to_part_set(m.len())
                    .iter()
                    .map(|i| m.parts[i].name.clone())
                    .collect(),
            );
        }
    }
    out
}

fn side(names: &[&str]) -> BTreeSet<String> {
    names.iter().map(|s| s.to_string()).collect()
}

#[test]
fn figure_5_graph_of_connections() {
    let m = fixture("fig3_cap_stick.json");
    let g = Connections::<u64>::of(&m);
    // cap 0, stick 1, receptacle 2, handle 3
    assert_eq!(g.edges(), vec![(0, 1), (0, 2), (1, 2), (1, 3), (2, 3)]);
    assert!(g.is_subassembly(&set(&m, &["cap", "receptacle", "stick"])));
    assert!(!g.is_subassembly(&set(&m, &["cap", "handle"])));
}

#[test]
fn figure_13_cut_sets() {
    let m = fixture("fig3_cap_stick.json");
    let g = Connections::<u64>::of(&m);
    let cuts = decompositions(&g, &0b1111u64);
    let got: BTreeSet<BTreeSet<String>> = cuts
        .iter()
        .map(|(x, _)| names(&m, &x.to_part_set(4)))
        .collect();
    assert_eq!(cuts.len(), 6);
    // The moving side never holds the cap (the first part).
    let want: BTreeSet<BTreeSet<String>> = [
        side(&["stick", "receptacle", "handle"]),
        side(&["stick", "handle"]),
        side(&["stick"]),
        side(&["receptacle"]),
        side(&["handle"]),
        side(&["receptacle", "handle"]),
    ]
    .into_iter()
    .collect();
    assert_eq!(got, want);
}

#[test]
fn section_5_four_feasible_decompositions() {
    let m = fixture("fig3_cap_stick.json");
    // Moving sides (without the cap): cap | rest, {cap, receptacle} | {stick, handle},
    // handle | rest, {cap, stick} | {receptacle, handle}.
    let want: BTreeSet<BTreeSet<String>> = [
        side(&["stick", "receptacle", "handle"]),
        side(&["stick", "handle"]),
        side(&["handle"]),
        side(&["receptacle", "handle"]),
    ]
    .into_iter()
    .collect();
    assert_eq!(feasible(&m, 0b1111), want);
    // The stick is trapped between cap and handle; the receptacle would have to turn
    // on two threads at once.
    let lm = local_motion(&m, &set(&m, &["stick"]), &[0, 2, 3]);
    assert!(matches!(lm, LocalMotion::Translation(ref c) if !c.is_nonzero()));
    assert!(matches!(
        local_motion(&m, &set(&m, &["receptacle"]), &[1, 2, 4]),
        LocalMotion::Jammed(_)
    ));
}

#[test]
fn figure_15_and_or_graph() {
    let m = fixture("fig3_cap_stick.json");
    for prune in [false, true] {
        let r = generate_and_or_graph(
            &m,
            &FeasibilitySpec::default(),
            GenerateOptions {
                prune,
                ..GenerateOptions::default()
            },
        )
        .unwrap();
        let g = &r.graph;
        assert_eq!(g.nodes.len(), 12, "prune {prune}");
        assert_eq!(g.hyperarcs.len(), 15);
        assert_eq!(g.count_trees(), 8u32.into());
        let nodes: BTreeSet<BTreeSet<String>> = g.nodes.iter().map(|s| names(&m, s)).collect();
        for n in [
            vec!["cap", "stick", "receptacle", "handle"],
            vec!["stick", "receptacle", "handle"],
            vec!["cap", "stick", "receptacle"],
            vec!["cap", "receptacle"],
            vec!["stick", "handle"],
            vec!["cap", "stick"],
            vec!["receptacle", "handle"],
            vec!["stick", "receptacle"],
            vec!["cap"],
            vec!["stick"],
            vec!["receptacle"],
            vec!["handle"],
        ] {
            assert!(nodes.contains(&side(&n)), "missing node {n:?}");
        }
        if prune {
            // Hyperarc 10 (handle | stick+receptacle) follows from hyperarcs 4 and 5.
            assert!(r.inferred_feasible > 0);
            assert!(r.analysed < 6 + 3 + 3 + 5);
        } else {
            // 6 cut-sets of the root, 3 of each three-part node, 1 of each pair.
            assert_eq!(r.analysed, 6 + 3 + 3 + 5);
        }
    }
}

#[test]
fn figures_6_and_8_bolts_blocked_by_a_part() {
    let m = fixture("fig6_bolts.json");
    let (a, b, c) = (set(&m, &["A"]), set(&m, &["B"]), set(&m, &["C"]));
    let all = a | b | c;
    let d = Decomposition {
        model: &m,
        assembly: &all,
        moving: &c,
        fixed: &(a | b),
    };
    // Geometrically feasible, mechanically not: A blocks access to the bolts.
    assert!(
        LocalGeometric::<i128>::new(&m)
            .map(|mut p| p.holds(&d).unwrap())
            .unwrap()
    );
    let why = mechanical_obstacle(&d).unwrap();
    assert!(why.contains("blocked by part 'A'"), "{why}");
    // Once A is gone the bolts can be undone.
    let bc = b | c;
    let d2 = Decomposition {
        model: &m,
        assembly: &bc,
        moving: &c,
        fixed: &b,
    };
    assert_eq!(mechanical_obstacle(&d2), None);
    let r =
        generate_and_or_graph(&m, &FeasibilitySpec::default(), GenerateOptions::default()).unwrap();
    assert_eq!(r.graph.count_trees(), 1u32.into());
    assert_eq!(r.graph.hyperarcs.len(), 2);
    let first = &r.graph.hyperarcs[r.graph.out[0][0]];
    assert_eq!(
        names(&m, &r.graph.nodes[first.children[0]]),
        side(&["B", "C"])
    );
    // With the mechanical predicate switched off, C may leave first too.
    let spec = FeasibilitySpec {
        mechanical: MechanicalSpec::Off,
        ..FeasibilitySpec::default()
    };
    let r = generate_and_or_graph(&m, &spec, GenerateOptions::default()).unwrap();
    assert_eq!(r.graph.count_trees(), 2u32.into());
}

#[test]
fn figures_9_and_10_box_cover_clip() {
    let m = fixture("fig9_box_cover_clip.json");
    let all = 0b111u64;
    let (bx, cover, clip) = (set(&m, &["box"]), set(&m, &["cover"]), set(&m, &["clip"]));
    let test = |x: u64| {
        let d = Decomposition {
            model: &m,
            assembly: &all,
            moving: &x,
            fixed: &(all & !x),
        };
        mechanical_obstacle(&d)
    };
    // The cover cannot leave while the clip (the agent) stays; the clip can leave.
    assert!(test(cover).unwrap().contains("agent 'clip'"));
    assert!(test(bx).is_some());
    assert_eq!(test(clip), None);
    let r =
        generate_and_or_graph(&m, &FeasibilitySpec::default(), GenerateOptions::default()).unwrap();
    assert_eq!(r.graph.count_trees(), 1u32.into());
    let h = &r.graph.hyperarcs[r.graph.out[0][0]];
    let kids: BTreeSet<BTreeSet<String>> = h
        .children
        .iter()
        .map(|&c| names(&m, &r.graph.nodes[c]))
        .collect();
    assert!(kids.contains(&side(&["clip"])));
    assert!(kids.contains(&side(&["box", "cover"])));
}

#[test]
fn figure_22_as_a_model() {
    let m = fixture("fig22_two_parts.json");
    let cut: Vec<usize> = (0..7).collect();
    match local_motion(&m, &set(&m, &["upper"]), &cut) {
        LocalMotion::Translation(c) => {
            let r = c.representations();
            assert_eq!(r.shape, apart::cone::Shape::Polygonal);
            let want: Vec<[num_bigint::BigInt; 3]> = [[0, 1, 2], [1, 0, 0], [0, -1, 2]]
                .iter()
                .map(|v| v.map(num_bigint::BigInt::from))
                .collect();
            assert_eq!(r.point, want);
        }
        other => panic!("{other:?}"),
    }
    // The lower part moves along the opposite cone.
    assert!(local_motion(&m, &set(&m, &["lower"]), &cut).is_feasible());
}

#[test]
fn stability_by_degrees_of_freedom() {
    let m = fixture("fig3_cap_stick.json");
    let a = LocalAnalysis::<num_bigint::BigInt>::new(&m).unwrap();
    // stick in receptacle: one translation along the axis; cap screwed on: fastened.
    assert_eq!(
        degrees_of_freedom(&m, &a, &set(&m, &["stick", "receptacle"])),
        1
    );
    assert_eq!(
        degrees_of_freedom(&m, &a, &set(&m, &["cap", "receptacle"])),
        0
    );
    // cap on stick: a halfspace of translations.
    assert_eq!(degrees_of_freedom(&m, &a, &set(&m, &["cap", "stick"])), 3);
    let spec = FeasibilitySpec {
        stability: StabilitySpec::MaxDof(1),
        ..FeasibilitySpec::default()
    };
    let r = generate_and_or_graph(&m, &spec, GenerateOptions::default()).unwrap();
    assert!(
        r.graph
            .nodes
            .iter()
            .all(|s| names(&m, s) != side(&["cap", "stick"]))
    );
    let pruned = generate_and_or_graph(
        &m,
        &spec,
        GenerateOptions {
            prune: true,
            ..GenerateOptions::default()
        },
    )
    .unwrap();
    assert_eq!(pruned.graph.count_trees(), r.graph.count_trees());
}
