//! A complete SAT solver (DPLL with unit propagation) and an exact model counter.
//!
//! Davis–Putnam–Logemann–Loveland: propagate unit clauses, branch on the variable
//! occurring most often in the clauses not yet satisfied (shortest clauses first), undo
//! on conflict. Counting uses the same search: a branch where every clause is satisfied
//! with `k` variables still free contributes `2^k` models (no pure-literal rule, which
//! would lose models). Small and dependable rather than fast: the formulas of the
//! hardness experiments have tens of variables. Tested against [`brute_force_count`].
//!
//! Complexity: worst case O(2^n · n · |F|); unit propagation rescans the clauses.

use super::Cnf;
use num_bigint::BigUint;
use num_traits::{One, Zero};

/// Counters of one search.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq)]
pub struct SolveStats {
    /// Branching decisions.
    pub decisions: u64,
    /// Literals set by unit propagation.
    pub propagations: u64,
    /// Conflicts (falsified clauses met).
    pub conflicts: u64,
}

/// Whether `assignment` (`assignment[v - 1]` for variable `v`) satisfies every clause.
/// Variables beyond the assignment's length count as false.
pub fn evaluate(cnf: &Cnf, assignment: &[bool]) -> bool {
    cnf.clauses.iter().all(|c| {
        c.iter().any(|&l| {
            let v = assignment
                .get(l.unsigned_abs() as usize - 1)
                .copied()
                .unwrap_or(false);
            if l > 0 { v } else { !v }
        })
    })
}

/// The number of satisfying assignments by enumeration (`None` beyond 30 variables).
///
/// Complexity: O(2^n · |F|).
pub fn brute_force_count(cnf: &Cnf) -> Option<u64> {
    if cnf.num_vars > 30 {
        return None;
    }
    let n = cnf.num_vars;
    let mut a = vec![false; n];
    let mut count = 0u64;
    for mask in 0u64..(1u64 << n) {
        for (v, x) in a.iter_mut().enumerate() {
            *x = mask >> v & 1 == 1;
        }
        if evaluate(cnf, &a) {
            count += 1;
        }
    }
    Some(count)
}

struct Search<'a> {
    cnf: &'a Cnf,
    /// Remaining branching decisions before giving up.
    budget: u64,
    /// 0 unassigned, 1 true, -1 false; index = variable.
    value: Vec<i8>,
    trail: Vec<usize>,
    stats: SolveStats,
}

enum Status {
    Conflict,
    AllSatisfied,
    Open,
}

impl<'a> Search<'a> {
    fn new(cnf: &'a Cnf) -> Search<'a> {
        Search {
            cnf,
            value: vec![0; cnf.num_vars + 1],
            trail: Vec::new(),
            stats: SolveStats::default(),
            budget: u64::MAX,
        }
    }

    fn lit_value(&self, l: i32) -> i8 {
        let v = self.value[l.unsigned_abs() as usize];
        if l > 0 { v } else { -v }
    }

    fn set(&mut self, l: i32) {
        self.value[l.unsigned_abs() as usize] = if l > 0 { 1 } else { -1 };
        self.trail.push(l.unsigned_abs() as usize);
    }

    fn undo_to(&mut self, mark: usize) {
        while self.trail.len() > mark {
            let v = self.trail.pop().expect("trail");
            self.value[v] = 0;
        }
    }

    /// Unit propagation to a fixed point.
    fn propagate(&mut self) -> Status {
        loop {
            let mut changed = false;
            let mut all = true;
            for c in &self.cnf.clauses {
                let mut sat = false;
                let mut free = 0usize;
                let mut last = 0i32;
                for &l in c {
                    match self.lit_value(l) {
                        1 => {
                            sat = true;
                            break;
                        }
                        0 => {
                            free += 1;
                            last = l;
                        }
                        _ => {}
                    }
                }
                if sat {
                    continue;
                }
                all = false;
                match free {
                    0 => {
                        self.stats.conflicts += 1;
                        return Status::Conflict;
                    }
                    1 if self.lit_value(last) == 0 => {
                        self.set(last);
                        self.stats.propagations += 1;
                        changed = true;
                    }
                    _ => {}
                }
            }
            if all {
                return Status::AllSatisfied;
            }
            if !changed {
                return Status::Open;
            }
        }
    }

    /// The branching literal: the most frequent variable in the shortest open clauses.
    fn choose(&self) -> i32 {
        let mut best_len = usize::MAX;
        let mut score = vec![0u32; self.cnf.num_vars + 1];
        let mut pos = vec![0u32; self.cnf.num_vars + 1];
        for c in &self.cnf.clauses {
            if c.iter().any(|&l| self.lit_value(l) == 1) {
                continue;
            }
            let free: Vec<i32> = c
                .iter()
                .copied()
                .filter(|&l| self.lit_value(l) == 0)
                .collect();
            if free.len() < best_len {
                best_len = free.len();
                score.iter_mut().for_each(|s| *s = 0);
                pos.iter_mut().for_each(|s| *s = 0);
            }
            if free.len() == best_len {
                for l in free {
                    let v = l.unsigned_abs() as usize;
                    score[v] += 1;
                    if l > 0 {
                        pos[v] += 1;
                    }
                }
            }
        }
        let v = (1..=self.cnf.num_vars)
            .max_by_key(|&v| (score[v], std::cmp::Reverse(v)))
            .expect("an open clause has a free variable");
        if 2 * pos[v] >= score[v] {
            v as i32
        } else {
            -(v as i32)
        }
    }

    /// Whether the formula is satisfiable under the current assignment; `None` when the
    /// decision budget ran out first.
    fn sat(&mut self) -> Option<bool> {
        match self.propagate() {
            Status::Conflict => return Some(false),
            Status::AllSatisfied => return Some(true),
            Status::Open => {}
        }
        let l = self.choose();
        for lit in [l, -l] {
            if self.budget == 0 {
                return None;
            }
            self.budget -= 1;
            let mark = self.trail.len();
            self.stats.decisions += 1;
            self.set(lit);
            if self.sat()? {
                return Some(true);
            }
            self.undo_to(mark);
        }
        Some(false)
    }

    fn count(&mut self) -> Option<BigUint> {
        let mark = self.trail.len();
        let result = match self.propagate() {
            Status::Conflict => Some(BigUint::zero()),
            Status::AllSatisfied => {
                let free = self.value[1..].iter().filter(|&&v| v == 0).count();
                Some(BigUint::one() << free)
            }
            Status::Open => {
                let l = self.choose();
                let mut total = BigUint::zero();
                let mut ok = true;
                for lit in [l, -l] {
                    if self.budget == 0 {
                        ok = false;
                        break;
                    }
                    self.budget -= 1;
                    let m = self.trail.len();
                    self.stats.decisions += 1;
                    self.set(lit);
                    match self.count() {
                        Some(c) => total += c,
                        None => ok = false,
                    }
                    self.undo_to(m);
                    if !ok {
                        break;
                    }
                }
                ok.then_some(total)
            }
        };
        self.undo_to(mark);
        result
    }
}

/// A satisfying assignment (`a[v - 1]` for variable `v`), or `None` when unsatisfiable.
///
/// ```
/// use apart::hardness::cnf::solve;
/// use apart::io::dimacs::parse_dimacs;
/// let f = parse_dimacs("p cnf 2 3\n1 2 0\n-1 2 0\n1 -2 0\n").unwrap();
/// assert_eq!(solve(&f), Some(vec![true, true]));
/// let g = parse_dimacs("p cnf 1 2\n1 0\n-1 0\n").unwrap();
/// assert_eq!(solve(&g), None);
/// ```
pub fn solve(cnf: &Cnf) -> Option<Vec<bool>> {
    solve_with_stats(cnf).0
}

/// [`solve`], with the search counters.
pub fn solve_with_stats(cnf: &Cnf) -> (Option<Vec<bool>>, SolveStats) {
    let (model, stats) = solve_bounded(cnf, u64::MAX);
    (model.expect("no budget"), stats)
}

/// [`solve`] giving up (`None`) after `max_decisions` branching decisions, with the search
/// counters: the search is exponential in the worst case (a pigeonhole formula of 90
/// variables), the budget keeps callers such as `gadget verify` bounded.
///
/// ```
/// use apart::hardness::cnf::solve_bounded;
/// use apart::io::dimacs::parse_dimacs;
/// let f = parse_dimacs("p cnf 2 3\n1 2 0\n-1 2 0\n1 -2 0\n").unwrap();
/// assert_eq!(solve_bounded(&f, 10).0, Some(Some(vec![true, true])));
/// // four pigeons, three holes: unsatisfiable, and not decided in 2 decisions
/// let mut text = String::from("p cnf 12 22\n");
/// for p in 0..4 { text += &format!("{} {} {} 0\n", 3 * p + 1, 3 * p + 2, 3 * p + 3); }
/// for h in 1..=3 { for a in 0..4 { for b in a + 1..4 { text += &format!("-{} -{} 0\n", 3 * a + h, 3 * b + h); } } }
/// let php = parse_dimacs(&text).unwrap();
/// assert_eq!(solve_bounded(&php, 2).0, None);
/// assert_eq!(solve_bounded(&php, 1_000_000).0, Some(None));
/// ```
pub fn solve_bounded(cnf: &Cnf, max_decisions: u64) -> (Option<Option<Vec<bool>>>, SolveStats) {
    let mut s = Search::new(cnf);
    s.budget = max_decisions;
    let found = s.sat();
    let model = found.map(|f| f.then(|| s.value[1..].iter().map(|&v| v == 1).collect::<Vec<_>>()));
    if let Some(Some(m)) = &model {
        debug_assert!(evaluate(cnf, m));
    }
    (model, s.stats)
}

/// The exact number of satisfying assignments over all `num_vars` variables.
///
/// ```
/// use apart::hardness::cnf::count_models;
/// use apart::io::dimacs::parse_dimacs;
/// let f = parse_dimacs("p cnf 3 1\n1 2 0\n").unwrap();
/// assert_eq!(count_models(&f), 6u32.into()); // x3 is free
/// ```
pub fn count_models(cnf: &Cnf) -> BigUint {
    Search::new(cnf).count().expect("no budget")
}

/// [`count_models`] giving up (`None`) after `max_decisions` branching decisions: the
/// count is exponential in the worst case, the budget keeps callers bounded.
///
/// ```
/// use apart::hardness::cnf::count_models_bounded;
/// use apart::families::random_ksat;
/// let f = random_ksat(40, 60, 3, 1);
/// assert!(count_models_bounded(&f, 10).is_none());
/// assert_eq!(count_models_bounded(&random_ksat(4, 2, 3, 1), 100).map(|c| c > 0u32.into()), Some(true));
/// ```
pub fn count_models_bounded(cnf: &Cnf, max_decisions: u64) -> Option<BigUint> {
    let mut s = Search::new(cnf);
    s.budget = max_decisions;
    s.count()
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn empty_and_trivial() {
        let f = Cnf {
            num_vars: 2,
            clauses: vec![vec![]],
        };
        assert_eq!(solve(&f), None);
        assert_eq!(count_models(&f), BigUint::zero());
        let g = Cnf {
            num_vars: 4,
            clauses: vec![],
        };
        assert_eq!(count_models(&g), BigUint::from(16u32));
        assert!(solve(&g).is_some());
    }
}
