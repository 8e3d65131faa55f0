//! Generators of degenerate row sets: repeated rows, opposite rows, zero rows, rows that are
//! combinations of a few base rows (rank-deficient sets), and fresh rows.

use proptest::prelude::*;
use proptest::sample::Index;

fn nonzero(c: i64) -> i64 {
    if c == 0 { 1 } else { c }
}

/// `(d, rows)` with `d` in `min_d..=max_d` and `1..=max_rows` rows of small integers.
pub fn degenerate_rows(
    min_d: usize,
    max_d: usize,
    max_rows: usize,
) -> BoxedStrategy<(usize, Vec<Vec<i64>>)> {
    (min_d..=max_d)
        .prop_flat_map(move |d| {
            let base = prop::collection::vec(prop::collection::vec(-2i64..=2, d), 1..=d);
            let recipe = prop::collection::vec(
                (
                    0u8..12,
                    any::<Index>(),
                    any::<Index>(),
                    -2i64..=2,
                    -2i64..=2,
                    prop::collection::vec(-3i64..=3, d),
                ),
                1..=max_rows,
            );
            (Just(d), base, recipe)
        })
        .prop_map(|(d, base, recipe)| {
            let rows = recipe
                .into_iter()
                .map(|(kind, i, j, c1, c2, fresh)| {
                    let bi = &base[i.index(base.len())];
                    let bj = &base[j.index(base.len())];
                    match kind {
                        // repeated and opposite rows
                        0..=2 => bi.iter().map(|x| x * nonzero(c1)).collect(),
                        // dependent rows
                        3..=6 => bi.iter().zip(bj).map(|(x, y)| c1 * x + c2 * y).collect(),
                        7 => vec![0; d],
                        _ => fresh,
                    }
                })
                .collect();
            (d, rows)
        })
        .boxed()
}

/// Rows on the moment curve `(1, t, …, t^(d−1))`, `t = 1 … m`: in general position.
pub fn moment_curve(d: usize, m: usize) -> Vec<Vec<i64>> {
    (1..=m as i64)
        .map(|t| (0..d as u32).map(|k| t.pow(k)).collect())
        .collect()
}
