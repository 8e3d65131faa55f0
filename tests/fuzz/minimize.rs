//! Shrinking a finding's input while it keeps its key: JSON elements and entries, then
//! lines, then byte chunks (delta debugging, Zeller & Hildebrandt 2002), within a deadline.

use crate::json::J;
use std::time::Instant;

/// The smallest input found that still satisfies `still` (which `input` satisfies).
pub fn minimize(input: &[u8], deadline: Instant, still: &mut dyn FnMut(&[u8]) -> bool) -> Vec<u8> {
    let mut best = input.to_vec();
    let mut round = 0;
    loop {
        let before = best.len();
        if let Some(j) = J::parse(&best) {
            best = json_pass(j, &best, deadline, still);
        }
        best = chunks(best, deadline, still, true);
        best = chunks(best, deadline, still, false);
        round += 1;
        if best.len() >= before || Instant::now() > deadline || round > 8 {
            return best;
        }
    }
}

fn json_pass(
    mut doc: J,
    orig: &[u8],
    deadline: Instant,
    still: &mut dyn FnMut(&[u8]) -> bool,
) -> Vec<u8> {
    let mut best = orig.to_vec();
    let compact = doc.to_text(false).into_bytes();
    if compact.len() < best.len() && still(&compact) {
        best = compact;
    }
    let mut changed = true;
    while changed && Instant::now() < deadline {
        changed = false;
        let mut path = Vec::new();
        let mut all = Vec::new();
        collect(&doc, &mut path, &mut all);
        // larger subtrees first
        all.sort_by_key(|(_, size)| std::cmp::Reverse(*size));
        for (p, _) in all {
            if Instant::now() > deadline {
                break;
            }
            let mut cand = doc.clone();
            if !remove(&mut cand, &p) {
                continue;
            }
            let text = cand.to_text(false).into_bytes();
            if text.len() < best.len() && still(&text) {
                doc = cand;
                best = text;
                changed = true;
                break;
            }
        }
    }
    best
}

fn size(j: &J) -> usize {
    match j {
        J::Arr(a) => 1 + a.iter().map(size).sum::<usize>(),
        J::Obj(o) => 1 + o.iter().map(|(k, v)| k.len() / 8 + size(v)).sum::<usize>(),
        J::Str(s) | J::Num(s) | J::Raw(s) => 1 + s.len() / 8,
        _ => 1,
    }
}

fn collect(j: &J, path: &mut Vec<usize>, out: &mut Vec<(Vec<usize>, usize)>) {
    let kids: Vec<&J> = match j {
        J::Arr(a) => a.iter().collect(),
        J::Obj(o) => o.iter().map(|(_, v)| v).collect(),
        _ => return,
    };
    for (i, k) in kids.into_iter().enumerate() {
        path.push(i);
        out.push((path.clone(), size(k)));
        collect(k, path, out);
        path.pop();
    }
}

fn remove(j: &mut J, p: &[usize]) -> bool {
    let (last, init) = match p.split_last() {
        Some(x) => x,
        None => return false,
    };
    let mut n = j;
    for &i in init {
        n = match n {
            J::Arr(a) => &mut a[i],
            J::Obj(o) => &mut o[i].1,
            _ => return false,
        };
    }
    match n {
        J::Arr(a) if *last < a.len() => {
            a.remove(*last);
            true
        }
        J::Obj(o) if *last < o.len() => {
            o.remove(*last);
            true
        }
        _ => false,
    }
}

/// Removes chunks of lines (`by_line`) or bytes, halving the chunk size.
fn chunks(
    best: Vec<u8>,
    deadline: Instant,
    still: &mut dyn FnMut(&[u8]) -> bool,
    by_line: bool,
) -> Vec<u8> {
    let split = |b: &[u8]| -> Vec<Vec<u8>> {
        if by_line {
            b.split_inclusive(|&c| c == b'\n')
                .map(<[u8]>::to_vec)
                .collect()
        } else {
            b.iter().map(|&c| vec![c]).collect()
        }
    };
    let mut units = split(&best);
    let mut n = (units.len() / 2).max(1);
    loop {
        let mut i = 0;
        let mut removed_any = false;
        while i < units.len() {
            if Instant::now() > deadline {
                return units.concat();
            }
            let end = (i + n).min(units.len());
            let cand: Vec<u8> = units[..i]
                .concat()
                .into_iter()
                .chain(units[end..].concat())
                .collect();
            if still(&cand) {
                units.drain(i..end);
                removed_any = true;
            } else {
                i += n;
            }
        }
        if n == 1 && !removed_any {
            return units.concat();
        }
        if !removed_any || n > 1 {
            n = (n / 2).max(1);
        }
    }
}
