//! Limits checked before allocating, and bounds that stop the work early.

use super::{apart_within, discard, refused, temp, write};
use serde_json::json;

fn identity_rows(d: usize) -> String {
    let rows: Vec<Vec<i64>> = (0..d)
        .map(|i| (0..d).map(|j| i64::from(i == j)).collect())
        .collect();
    json!({"dimension": d, "rows": rows}).to_string()
}

/// A 19-byte DIMACS file `p cnf 1000000000 0`, a variable near `i32::MAX`, a header of 10⁶
/// variables: `gadget --cnf` and `gadget verify --cnf` aborted on allocation (exit 134);
/// now refused at the header, naming the limit and the flag.
#[test]
fn dimacs_headers_beyond_the_limits_are_refused_before_allocating() {
    let files = [
        ("billion.cnf", "p cnf 1000000000 0\n".to_string()),
        ("imax.cnf", "p cnf 2147483647 1\n2147483646 0\n".to_string()),
        ("million.cnf", "p cnf 1000000 0\n".to_string()),
    ];
    for (name, text) in &files {
        assert!(name != &"billion.cnf" || text.len() == 19);
        let f = write(name, text);
        for cmd in [&["gadget"][..], &["gadget", "verify"][..]] {
            let mut a = cmd.to_vec();
            a.extend(["--cnf", &f]);
            refused(
                &a,
                10,
                Some(name),
                &["line 1", "limit of", "--max-variables"],
            );
        }
    }
    // raising the variable limit hands over to the size estimate, still before building
    let f = write("million2.cnf", "p cnf 1000000 0\n");
    refused(
        &["gadget", "--cnf", &f, "--max-variables", "2000000"],
        10,
        Some("million2.cnf"),
        &["rectangles", "--max-rectangles"],
    );
    // many clauses: refused while reading, at the literal bound
    let mut big = String::from("p cnf 3 200000\n");
    for _ in 0..200_000 {
        big.push_str("1 -2 3 0\n");
    }
    let f = write("clauses.cnf", &big);
    refused(
        &["gadget", "verify", "--cnf", &f],
        10,
        Some("clauses.cnf"),
        &["literals", "--max-rectangles"],
    );
    discard(&f);
}

/// `gadget --random 3,1000000,1` passed validation and aborted at 2.4 GB; flags asking for
/// huge sweeps aborted the same way. Now the gadget's size is estimated first.
#[test]
fn gadget_sizes_are_estimated_before_building() {
    refused(
        &["gadget", "--random", "3,1000000,1"],
        10,
        None,
        &["--random", "18000019 rectangles", "--max-rectangles"],
    );
    refused(
        &["gadget", "verify", "--random", "200,20,1"],
        10,
        None,
        &["200 variables", "limit of 100", "--max-variables"],
    );
    refused(
        &["gadget", "sizes", "--fixed-n", "1000000000"],
        10,
        None,
        &["--fixed-n", "--max-rectangles"],
    );
    refused(
        &["gadget", "sizes", "--ratio", "1000000", "--n-max", "3"],
        10,
        None,
        &["--max-rectangles"],
    );
    refused(
        &["gadget", "experiment", "--ratio", "100000000"],
        10,
        None,
        &["--max-rectangles"],
    );
    // within the limits: generated as before
    let (code, err) = apart_within(&["gadget", "--random", "4,10,1"], 20);
    assert_eq!(code, Some(0), "{err}");
}

/// `arrangement --max-faces 1000` on the 20-dimensional identity rows ran past 10 s at
/// ~1 GB (200 dimensions: 2.5 GB in 10 s): the bound is now checked inside the flat search,
/// and the dimension is bounded up front.
#[test]
fn arrangement_bounds_stop_the_search_early() {
    let id20 = write("identity20.json", &identity_rows(20));
    refused(
        &["arrangement", &id20, "--max-faces", "1000"],
        10,
        Some("identity20.json"),
        &["more than 1000 faces", "--max-faces"],
    );
    // the default bound stops it too
    refused(
        &["arrangement", &id20],
        20,
        Some("identity20.json"),
        &["faces", "--max-faces"],
    );
    let id200 = write("identity200.json", &identity_rows(200));
    refused(
        &["arrangement", &id200],
        10,
        Some("identity200.json"),
        &["\"dimension\" 200", "maximum of 64", "--max-dimension"],
    );
    refused(
        &[
            "arrangement",
            &id200,
            "--max-dimension",
            "256",
            "--max-faces",
            "1000",
        ],
        10,
        Some("identity200.json"),
        &["more than 1000 faces"],
    );
    // within the bounds: answered (3^8 faces)
    let id8 = write("identity8.json", &identity_rows(8));
    let (code, err) = apart_within(&["arrangement", &id8, "--max-faces", "6561"], 20);
    assert_eq!(code, Some(0), "{err}");
    let (code, _) = apart_within(&["arrangement", &id8, "--max-faces", "6560"], 20);
    assert_eq!(code, Some(2));
}

/// `andor --max-decompositions 1000` worked 3.6 s on a complete 25-part graph before
/// refusing (the enumeration of cut-sets went on after the bound); on 30 parts, minutes.
#[test]
fn andor_max_decompositions_stops_promptly() {
    let n = 30;
    let parts: Vec<_> = (0..n).map(|i| json!({"name": format!("p{i}")})).collect();
    let mut contacts = Vec::new();
    for i in 0..n {
        for j in i + 1..n {
            contacts.push(json!({"name": format!("C{i}_{j}"), "type": "planar",
                "normal": [0, 0, 1], "back": format!("p{i}"), "forward": format!("p{j}")}));
        }
    }
    let f = write(
        "complete30.json",
        &json!({"parts": parts, "contacts": contacts}).to_string(),
    );
    refused(
        &["andor", &f, "--max-decompositions", "1000"],
        10,
        Some("complete30.json"),
        &["more than 1000 decompositions", "--max-decompositions"],
    );
}

/// One coordinate of 200,000 digits (4.9 s of parsing, then an answer); 60 vertices with
/// 400-digit denominators (the common grid's lcm explodes; every subcommand ran on); a
/// 500-byte rows file with exponents near ±4000 (9 s). Now refused before any geometry.
#[test]
fn small_inputs_with_huge_numbers_are_refused() {
    let digits = "7".repeat(200_000);
    let f = write(
        "digits.json",
        &json!({"parts": [{"name": "A", "polygon": [[0, 0], [digits, 0], [0, 1]]},
                          {"name": "B", "polygon": [[0, 2], [1, 2], [0, 3]]}]})
        .to_string(),
    );
    refused(
        &["partition", &f],
        10,
        Some("digits.json"),
        &["200000 digits", "limit of 4000", "--max-digits"],
    );
    discard(&f);
    // 15 unit squares, each vertex shifted by 1/q, q a distinct 400-digit number
    let mut q = num_bigint::BigInt::from(10u32).pow(399);
    let mut parts = Vec::new();
    for p in 0..15 {
        let mut ring = Vec::new();
        for (a, b) in [(0, 0), (1, 0), (1, 1), (0, 1)] {
            q += 7919;
            let x = format!("{}/{q}", (num_bigint::BigInt::from(3 * p + a) * &q) + 1);
            ring.push(json!([x, b]));
        }
        parts.push(json!({"name": format!("P{p}"), "polygon": ring}));
    }
    let f = write("denominators.json", &json!({"parts": parts}).to_string());
    for cmd in [
        &["partition"][..],
        &["partition", "--motion", "infinitesimal"][..],
        &["sequence", "--count"][..],
        &["compare"][..],
    ] {
        let mut a = cmd.to_vec();
        a.push(&f);
        refused(
            &a,
            10,
            Some("denominators.json"),
            &["common denominator", "limit of 4096", "--max-grid-bits"],
        );
    }
    let svg = temp("denominators.svg");
    refused(
        &["render", &f, "-o", svg.to_str().unwrap()],
        10,
        Some("denominators.json"),
        &["--max-grid-bits"],
    );
    // rows with exponents near the ±4000 cap
    let rows: Vec<Vec<String>> = (0..7)
        .map(|i| {
            (0..6)
                .map(|j| {
                    if i == j {
                        "3".to_string()
                    } else if (i + j) % 2 == 0 {
                        "1e3999".to_string()
                    } else {
                        "1e-3999".to_string()
                    }
                })
                .collect()
        })
        .collect();
    let text = json!({"dimension": 6, "rows": rows}).to_string();
    assert!(text.len() < 600);
    let f = write("exponents.json", &text);
    refused(
        &["arrangement", &f],
        10,
        Some("exponents.json"),
        &["limit of 16384", "--max-row-bits"],
    );
    // a contact model and a relational model with huge denominators
    let big = |k: u32| {
        format!(
            "1/{}",
            num_bigint::BigInt::from(10u32).pow(1000) + 2 * k + 1
        )
    };
    let contacts: Vec<_> = (0..8)
        .map(|k| json!({"parts": ["A", "B"], "point": [big(k), 0, 0], "normal": [0, 0, 1]}))
        .collect();
    let f = write(
        "contacts.json",
        &json!({"dimension": 3, "parts": ["A", "B"], "contacts": contacts}).to_string(),
    );
    refused(
        &["partition", &f, "--motion", "infinitesimal"],
        10,
        Some("contacts.json"),
        &["--max-grid-bits"],
    );
    let shape = |x: i64, k: u32| json!({"polygon": [[x, 0], [big(k), 0], [x, big(k + 1)]]});
    let f = write(
        "relational.json",
        &json!({"parts": [{"name": "a", "shape": shape(0, 1)}, {"name": "b", "shape": shape(5, 9)}],
                "contacts": [{"name": "C1", "type": "planar", "normal": [0, 0, 1], "back": "a", "forward": "b"}]})
        .to_string(),
    );
    refused(
        &["andor", &f],
        10,
        Some("relational.json"),
        &["polygons", "--max-grid-bits"],
    );
    // the flags raise the limits
    let digits = "7".repeat(5000);
    let f = write(
        "digits5000.json",
        &json!({"parts": [{"name": "A", "polygon": [[0, 0], [digits, 0], [0, 1]]},
                          {"name": "B", "polygon": [[0, 2], [1, 2], [0, 3]]}]})
        .to_string(),
    );
    refused(
        &["partition", &f],
        10,
        Some("digits5000.json"),
        &["--max-digits"],
    );
    refused(
        &["partition", &f, "--max-digits", "6000"],
        10,
        Some("digits5000.json"),
        &["--max-grid-bits"],
    );
    let (code, err) = apart_within(
        &[
            "partition",
            &f,
            "--max-digits",
            "6000",
            "--max-grid-bits",
            "20000",
        ],
        20,
    );
    assert!(code == Some(0) || code == Some(1), "{err}");
}

/// An input file is read up to the limit and no further: `/dev/zero` exhausted memory.
#[test]
fn input_files_are_read_within_a_limit() {
    #[cfg(unix)]
    refused(
        &["sequence", "/dev/zero"],
        10,
        Some("/dev/zero"),
        &["larger than the limit", "--max-input-bytes"],
    );
    // the infinitesimal planner reads its file (contact model or assembly) within the limit
    // too (it read `/dev/zero` whole, 2.1 GB, while deciding what kind of file it was)
    #[cfg(unix)]
    refused(
        &["partition", "/dev/zero", "--motion", "infinitesimal"],
        10,
        Some("/dev/zero"),
        &["larger than the limit", "--max-input-bytes"],
    );
    let f = write(
        "two_kb.json",
        &format!("{{\"name\": \"{}\"}}", "x".repeat(2000)),
    );
    refused(
        &["partition", &f, "--max-input-bytes", "1000"],
        10,
        Some("two_kb.json"),
        &["larger than the limit of 1000 bytes", "--max-input-bytes"],
    );
    // the flag works before the subcommand too
    refused(
        &["--max-input-bytes", "1000", "arrangement", &f],
        10,
        Some("two_kb.json"),
        &["--max-input-bytes"],
    );
}

/// The other bounds of the command line stop the work promptly on inputs with
/// exponentially many answers (30 separate squares: 2^29 splits).
#[test]
fn caps_on_answers_stop_promptly() {
    let parts: Vec<_> = (0..30)
        .map(|i| {
            let x = 3 * i;
            json!({"name": format!("s{i}"), "polygon": [[x, 0], [x + 1, 0], [x + 1, 1], [x, 1]]})
        })
        .collect();
    let f = write("squares30.json", &json!({"parts": parts}).to_string());
    let (code, err) = apart_within(&["partition", &f, "--all", "--cap", "10", "--json"], 20);
    assert_eq!(code, Some(0), "{err}");
    refused(
        &["sequence", &f, "--count", "--max-splits", "1000"],
        20,
        Some("squares30.json"),
        &["--max-splits"],
    );
    let svg = temp("squares30.svg");
    let (code, err) = apart_within(
        &[
            "render",
            &f,
            "-o",
            svg.to_str().unwrap(),
            "--max-splits",
            "5",
        ],
        20,
    );
    assert_eq!(code, Some(0), "{err}");
    let (code, err) = apart_within(
        &[
            "partition",
            &f,
            "--motion",
            "infinitesimal",
            "--all",
            "--cap",
            "10",
        ],
        20,
    );
    assert_eq!(code, Some(0), "{err}");
}

/// A 220 KB file of 3,000 separate squares asked the planar planner for 4.5·10⁶ blocked
/// arc sets (10,000 squares: about 8 GB); 150 separate cubes ran for minutes. The pairs of
/// pieces are counted before any planner runs.
#[test]
fn planners_refuse_too_many_piece_pairs_up_front() {
    let squares: Vec<_> = (0..3000)
        .map(|i| {
            let (x, y) = (3 * (i % 60), 3 * (i / 60));
            json!({"name": format!("s{i}"), "polygon": [[x, y], [x + 1, y], [x + 1, y + 1], [x, y + 1]]})
        })
        .collect();
    let f = write("squares3000.json", &json!({"parts": squares}).to_string());
    for cmd in [
        &["partition"][..],
        &["sequence"][..],
        &["partition", "--motion", "infinitesimal"][..],
    ] {
        let mut a = cmd.to_vec();
        a.push(&f);
        refused(
            &a,
            10,
            Some("squares3000.json"),
            &["4498500 pairs", "limit of 2000000", "--max-piece-pairs"],
        );
    }
    discard(&f);
    let cubes: Vec<_> = (0..150)
        .map(|i| {
            let (x, y) = (3 * (i % 10), 3 * (i / 10));
            let mut v = Vec::new();
            for a in 0..2 {
                for b in 0..2 {
                    for c in 0..2 {
                        v.push(json!([x + a, y + b, c]));
                    }
                }
            }
            json!({"name": format!("c{i}"), "pieces": [{"vertices": v}]})
        })
        .collect();
    let f = write("cubes150.json", &json!({"parts": cubes}).to_string());
    refused(
        &["partition", &f],
        10,
        Some("cubes150.json"),
        &[
            "11175 pairs",
            "limit of 10000",
            "polyhedral",
            "--max-piece-pairs",
        ],
    );
    // the flag lowers (or raises) the limit
    refused(
        &[
            "partition",
            "fixtures/3d/sgal/stick_maze_4_separable.obj",
            "--max-piece-pairs",
            "100",
        ],
        10,
        Some("stick_maze_4_separable.obj"),
        &["1326 pairs", "limit of 100"],
    );
}

/// `--time-limit` bounds every subcommand, whatever it is computing: the bundled 40-part
/// engine (`partition`: ~13 s building its S² arrangement), the 40-cube grid's
/// enumerations (`partition --all`, `--motion infinitesimal --all --count`: over a minute
/// each up to `--cap`), a SAT search; each stops at its limit with exit 2 and one line
/// naming the file and the flag. Answers within the limit are unchanged.
#[test]
fn time_limit_stops_every_long_computation() {
    let cases: [&[&str]; 4] = [
        &["partition", "fixtures/contact/models/engine40_boxes.json"],
        &[
            "partition",
            "--all",
            "fixtures/contact/models/cube_grid_5x4x2.json",
        ],
        &[
            "partition",
            "--motion",
            "infinitesimal",
            "--all",
            "--count",
            "fixtures/contact/models/cube_grid_5x4x2_faces.json",
        ],
        &[
            "sequence",
            "--count",
            "fixtures/contact/models/engine40_boxes.json",
        ],
    ];
    for args in cases {
        let file = args.last().unwrap();
        let mut with: Vec<&str> = args.to_vec();
        with.extend(["--time-limit", "0.5"]);
        refused(
            &with,
            10,
            Some(file),
            &["no answer within the time limit of 0.5 s", "--time-limit"],
        );
    }
    let (code, err) = apart_within(
        &["partition", "--time-limit", "60", "fixtures/2d/stack.json"],
        30,
    );
    assert_eq!(code, Some(0), "{err}");
    assert!(err.is_empty(), "{err}");
    // the flag's value is checked
    for bad in ["0", "--time-limit=-1", "abc", "1e300"] {
        let flag: Vec<&str> = if bad.starts_with("--") {
            vec![bad]
        } else {
            vec!["--time-limit", bad]
        };
        refused(
            &[&["partition"], &flag[..], &["fixtures/2d/stack.json"]].concat(),
            10,
            None,
            &["--time-limit"],
        );
    }
}
