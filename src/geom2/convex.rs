//! Exact decomposition of a simple polygon into convex pieces.
//!
//! Triangulate by ear clipping, then remove diagonals greedily while both of
//! their endpoints stay convex (Hertel & Mehlhorn 1983): at most four times
//! the minimum number of convex pieces. This is the "decompose into convex
//! components" step of Latombe, Wilson & Cazals (`002`, Section 3), after which
//! `P_j ⊖ P_i = ⋃ P_j^l ⊖ P_i^k`.

use super::polygon::{P2, drop_straight};
use super::triangulate::{NoEar, triangulate};
use crate::exact::{Kernel, Sign};
use std::collections::HashMap;

/// Splits a counter-clockwise simple ring into convex counter-clockwise pieces without
/// straight vertices. A convex ring comes back as itself.
///
/// Complexity: triangulation O(n³) worst case, merging O(n²).
///
/// ```
/// use apart::exact::Exact;
/// use apart::geom2::convex_pieces;
/// let l = [[0, 0], [2, 0], [2, 1], [1, 1], [1, 2], [0, 2]];
/// assert_eq!(convex_pieces::<Exact>(&l).unwrap().len(), 2);
/// let sq = [[0, 0], [1, 0], [1, 1], [0, 1]];
/// assert_eq!(convex_pieces::<Exact>(&sq).unwrap(), vec![sq.to_vec()]);
/// ```
pub fn convex_pieces<K: Kernel>(ring: &[P2<K>]) -> Result<Vec<Vec<P2<K>>>, NoEar> {
    let n = ring.len();
    if n == 3 {
        return Ok(vec![ring.to_vec()]);
    }
    if (0..n).all(|i| {
        K::orient2d(&ring[(i + n - 1) % n], &ring[i], &ring[(i + 1) % n]) != Sign::Negative
    }) {
        return Ok(vec![drop_straight::<K>(ring.to_vec())]);
    }
    let tris = triangulate::<K>(ring)?;
    let mut pieces: Vec<Option<Vec<usize>>> = tris.iter().map(|t| Some(t.to_vec())).collect();
    let mut owner: HashMap<(usize, usize), usize> = HashMap::new();
    for (p, t) in tris.iter().enumerate() {
        for k in 0..3 {
            owner.insert((t[k], t[(k + 1) % 3]), p);
        }
    }
    // diagonals: directed edges whose reverse is also an edge, each taken once (u < v)
    let mut diagonals: Vec<(usize, usize)> = owner
        .keys()
        .filter(|&&(u, v)| u < v && owner.contains_key(&(v, u)))
        .copied()
        .collect();
    diagonals.sort_unstable();
    for (u, v) in diagonals {
        let (Some(&pa), Some(&pb)) = (owner.get(&(u, v)), owner.get(&(v, u))) else {
            continue;
        };
        if pa == pb {
            continue;
        }
        let a = pieces[pa].as_ref().expect("live piece");
        let b = pieces[pb].as_ref().expect("live piece");
        let ia = a.iter().position(|&x| x == u).expect("u in A");
        let ib = b.iter().position(|&x| x == v).expect("v in B");
        let (na, nb) = (a.len(), b.len());
        // A: ... a_prev, u, v, a_next ...   B: ... b_prev, v, u, b_next ...
        let a_prev = a[(ia + na - 1) % na];
        let a_next = a[(ia + 2) % na];
        let b_prev = b[(ib + nb - 1) % nb];
        let b_next = b[(ib + 2) % nb];
        if K::orient2d(&ring[a_prev], &ring[u], &ring[b_next]) == Sign::Negative
            || K::orient2d(&ring[b_prev], &ring[v], &ring[a_next]) == Sign::Negative
        {
            continue;
        }
        // merged cycle: A from v around to u, then B after u around to before v
        let mut merged = Vec::with_capacity(na + nb - 2);
        for k in 0..na {
            merged.push(a[(ia + 1 + k) % na]);
        }
        for k in 0..nb - 2 {
            merged.push(b[(ib + 2 + k) % nb]);
        }
        owner.remove(&(u, v));
        owner.remove(&(v, u));
        let m = merged.len();
        for k in 0..m {
            owner.insert((merged[k], merged[(k + 1) % m]), pa);
        }
        pieces[pa] = Some(merged);
        pieces[pb] = None;
    }
    Ok(pieces
        .into_iter()
        .flatten()
        .map(|idx| drop_straight::<K>(idx.into_iter().map(|i| ring[i].clone()).collect()))
        .collect())
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::exact::Exact;
    use crate::geom2::{is_convex_ccw, normalize_ring};

    fn area2(p: &[[i64; 2]]) -> i128 {
        let n = p.len();
        (0..n)
            .map(|i| {
                p[i][0] as i128 * p[(i + 1) % n][1] as i128
                    - p[(i + 1) % n][0] as i128 * p[i][1] as i128
            })
            .sum()
    }

    #[test]
    fn u_shape_and_comb() {
        let u = normalize_ring::<Exact>(vec![
            [0, 0],
            [3, 0],
            [3, 3],
            [2, 3],
            [2, 1],
            [1, 1],
            [1, 3],
            [0, 3],
        ])
        .unwrap();
        let pieces = convex_pieces::<Exact>(&u).unwrap();
        assert!(pieces.len() >= 3 && pieces.len() <= 4, "{pieces:?}");
        assert!(
            pieces
                .iter()
                .all(|p| is_convex_ccw::<Exact>(p) && p.len() >= 3)
        );
        assert_eq!(pieces.iter().map(|p| area2(p)).sum::<i128>(), area2(&u));
    }

    #[test]
    fn star_polygon() {
        let star = normalize_ring::<Exact>(vec![
            [0, 3],
            [1, 1],
            [3, 0],
            [1, -1],
            [0, -3],
            [-1, -1],
            [-3, 0],
            [-1, 1],
        ])
        .unwrap();
        let pieces = convex_pieces::<Exact>(&star).unwrap();
        assert!(pieces.iter().all(|p| is_convex_ccw::<Exact>(p)));
        assert_eq!(pieces.iter().map(|p| area2(p)).sum::<i128>(), area2(&star));
        assert!(pieces.len() <= 5);
    }
}
