//! The answer of `partition` by single translations: the splits found, each with its free
//! directions, as JSON (`partitionable`, `splits` with `moving` and `directions`, `cells`,
//! `kernel`, `exact`, the arrangement's statistics, and with `--all` `truncated`,
//! `cells_visited`, `free_subassemblies_at_cap`) and as text.

use super::{Describe, Kernel, names_of, names_text};
use crate::blocking::PartSet;
use crate::experiments::Progress;
use crate::plan::{CellSplit, partition_all, partition_one};
use num_bigint::BigUint;
use serde_json::{Value, json};

/// How an enumeration of every split ended (`partition --all`).
pub struct AllStats {
    /// Whether the cap stopped it.
    pub truncated: bool,
    /// Cells visited.
    pub cells_visited: usize,
    /// When truncated: the free subassemblies of the cell where it stopped, if counted.
    pub count_at_cap: Option<BigUint>,
    /// The cap (`--cap`).
    pub cap: usize,
}

/// The splits of an assembly by single translations, with their free sets.
pub struct PartitionAnswer<'a, N: Describe> {
    /// The NDBG the splits were found in.
    pub ndbg: &'a N,
    /// Part names.
    pub names: &'a [String],
    /// Each split with its free set.
    pub splits: Vec<(CellSplit<N::Cell>, N::FreeSet)>,
    /// With `--all`: how the enumeration ended.
    pub all: Option<AllStats>,
    /// The kernel the answer was computed on.
    pub kernel: Kernel<'a>,
}

impl<'a, N: Describe> PartitionAnswer<'a, N> {
    /// One split of the whole assembly, or with `all = Some(cap)` every split up to `cap`
    /// ([`partition_one`], [`partition_all`]), each with its free set: with two splits or
    /// more, `progress` follows their free sets (each an arrangement of its own: in 3D, the
    /// blocked regions between its two sides).
    pub fn find(
        ndbg: &'a N,
        names: &'a [String],
        all: Option<usize>,
        kernel: Kernel<'a>,
        progress: &mut dyn Progress,
    ) -> Result<PartitionAnswer<'a, N>, N::Error> {
        let whole = PartSet::full(names.len());
        let (splits, all) = match all {
            Some(cap) => {
                let r = partition_all(ndbg, &whole, cap)?;
                let all = AllStats {
                    truncated: r.truncated,
                    cells_visited: r.cells_visited,
                    count_at_cap: r.count_at_cap,
                    cap,
                };
                (r.splits, Some(all))
            }
            None => (partition_one(ndbg, &whole)?.into_iter().collect(), None),
        };
        let total = splits.len();
        if total >= 2 {
            progress.stage("free directions of each split");
        }
        let sides: Vec<(&PartSet, &PartSet)> =
            splits.iter().map(|s| (&s.moving, &s.rest)).collect();
        let free = ndbg.free_sets(&sides, &mut |k, total| progress.update(k, total));
        let splits = splits.into_iter().zip(free).collect();
        progress.finish();
        Ok(PartitionAnswer {
            ndbg,
            names,
            splits,
            all,
            kernel,
        })
    }
}

impl<N: Describe> PartitionAnswer<'_, N> {
    /// Whether the assembly is partitionable.
    pub fn yes(&self) -> bool {
        !self.splits.is_empty()
    }

    /// The answer as JSON.
    pub fn json(&self) -> Value {
        let names = self.names;
        let js: Vec<Value> = self
            .splits
            .iter()
            .map(|(s, free)| {
                json!({"moving": names_of(names, &s.moving), "directions": self.ndbg.free_entries(free)})
            })
            .collect();
        let mut out = json!({
            "partitionable": self.yes(),
            "splits": js,
            "cells": self.ndbg.cell_count(),
            "kernel": self.kernel.name,
            "exact": self.kernel.exact,
        });
        for (k, v) in self.ndbg.stats() {
            out[k] = v;
        }
        if let Some(all) = &self.all {
            out["truncated"] = json!(all.truncated);
            out["cells_visited"] = json!(all.cells_visited);
            if all.truncated {
                out["free_subassemblies_at_cap"] =
                    json!(all.count_at_cap.as_ref().map(|c| c.to_string()));
            }
        }
        out
    }

    /// The answer as text.
    pub fn text(&self) -> String {
        let (names, label) = (self.names, self.kernel.label);
        let cells = self.ndbg.cell_count();
        let n = self.splits.len();
        let truncated = self.all.as_ref().is_some_and(|a| a.truncated);
        let mut text = if n == 0 {
            format!("not partitionable by a single translation ({cells} cells, {label} kernel)\n")
        } else {
            format!(
                "partitionable: {n} split{}{} ({cells} cells, {label} kernel)\n",
                if n == 1 { "" } else { "s" },
                if truncated { " (truncated)" } else { "" }
            )
        };
        for (k, (s, free)) in self.splits.iter().enumerate() {
            text.push_str(&format!(
                "split {}: {{{}}} moves away from {{{}}}\n",
                k + 1,
                names_text(names, &s.moving),
                names_text(names, &s.rest)
            ));
            for line in self.ndbg.free_lines(free) {
                text.push_str(&format!("    {line}\n"));
            }
        }
        if let Some(all) = self.all.as_ref().filter(|a| a.truncated) {
            text.push_str(&format!(
                "(stopped at --cap {}: the cell where it stopped alone has {} free subassemblies)\n",
                all.cap,
                all.count_at_cap
                    .as_ref()
                    .map(|c| c.to_string())
                    .unwrap_or_else(|| "too many to count".into())
            ));
        }
        text
    }
}
