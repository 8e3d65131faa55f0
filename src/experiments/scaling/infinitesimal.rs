//! Infinitesimal scaling (`--motion infinitesimal`): the arrangement of the point-plane
//! constraints on S⁵ and the planners' times against the number `c` of point-plane
//! constraints.
//!
//! Wilson et al. (`000`, Section 6): `c` constraints cut S⁵ into an arrangement of `O(c⁵)`
//! cells, built in `O(c⁵)` time, and checking the blocking graph of each cell costs `O(m)`
//! for `m` pairs of parts in contact: `O(m·c⁵)` to find a locally free subassembly. For each
//! size this measures the arrangement exactly (every face enumerated: f-vector, rays, cells,
//! beside the general-position closed forms `2·Σ_{i<6} C(h−1, i)` cells and `2·C(h, 5)` rays
//! for the same number `h` of distinct hyperplanes), the ray
//! NDBG planner (rays of the arrangement, a blocking graph at each: the paper's method) and
//! the exact cone search (`plan/infinitesimal/search.rs`: no arrangement).

use super::{Row, ScalingError, Space};
use crate::arrangement::hyperplane::counts::{general_position_cells, general_position_rays};
use crate::arrangement::hyperplane::{Arrangement, ArrangementError, Options};
use crate::blocking::PartSet;
use crate::contact::ContactModel;
use crate::exact::Exact;
use crate::experiments::fit::median;
use crate::families::{random_contact_model, random_point_contacts};
use crate::plan::{Infinitesimal, InfinitesimalNdbg, SearchOptions, partition_all};
use std::collections::BTreeSet;
use std::time::Instant;

/// The families `apart scaling --motion infinitesimal --family F` knows.
pub const FAMILIES: &[&str] = &["points", "faces", "random"];

/// The model of family `name` with about `c` point-plane constraints (seeded).
pub fn model(name: &str, c: usize, seed: u64) -> Result<ContactModel, ScalingError> {
    let parts = (c / 3).max(2);
    Ok(match name {
        // c point contacts, random points and normals: rows in general position
        "points" => random_point_contacts(parts, c, false, seed),
        // face-face contacts, four coplanar points each (rank 3 per contact)
        "faces" => random_point_contacts(parts, c, true, seed),
        // the property tests' degenerate models: repeated normals and points, slots,
        // any_of vertex contacts, cylinders and threads
        // on 8 parts, one seed: the models for growing c are prefixes of one another (the
        // first of k = 7, 8, … contacts with at least c rows)
        "random" => {
            let (parts, mut k) = (8, 7);
            loop {
                let m = random_contact_model(3, parts, k, 1 + seed / 1_000_000);
                if m.row_count() >= c || k > 4 * c {
                    break m;
                }
                k += 1;
            }
        }
        other => {
            return Err(ScalingError::UnknownFamily {
                space: Space::Infinitesimal,
                family: other.to_string(),
            });
        }
    })
}

/// Distinct unordered pairs of parts in contact (the paper's `m`).
fn pairs_in_contact(m: &ContactModel) -> usize {
    m.contacts
        .iter()
        .flat_map(|c| c.alternatives())
        .filter_map(|c| c.parts())
        .map(|[a, b]| (a.min(b), a.max(b)))
        .collect::<BTreeSet<_>>()
        .len()
}

/// One size of the infinitesimal experiment.
#[derive(Clone, Debug)]
pub struct InfinitesimalRow {
    /// Point-plane constraints (rows).
    pub rows: usize,
    /// Contacts of the model.
    pub contacts: usize,
    /// Parts of the model.
    pub parts: usize,
    /// Distinct pairs of parts in contact (`m`).
    pub pairs: usize,
    /// Distinct hyperplanes.
    pub hyperplanes: usize,
    /// Dimension of the lineality space.
    pub lineality: usize,
    /// The f-vector (`None` beyond the face limit).
    pub f_vector: Option<Vec<u64>>,
    /// Rays (one-dimensional faces).
    pub rays: u64,
    /// Cells (`None` beyond the face limit).
    pub cells: Option<u64>,
    /// All faces (`None` beyond the face limit).
    pub faces: Option<u64>,
    /// Cells of `h` hyperplanes in general position.
    pub general_position_cells: Option<u64>,
    /// Rays of `h` hyperplanes in general position.
    pub general_position_rays: Option<u64>,
    /// Rays the ray NDBG visited.
    pub rays_visited: usize,
    /// Locally free splits.
    pub splits: usize,
    /// Median milliseconds to build the arrangement with its faces (`None` beyond the
    /// face limit).
    pub arrangement_ms: Option<f64>,
    /// Median milliseconds of the ray NDBG.
    pub rays_ms: f64,
    /// Median milliseconds of the cone search.
    pub search_ms: f64,
}

impl Row for InfinitesimalRow {
    fn value(&self, key: &str) -> Option<f64> {
        match key {
            "rows" => Some(self.rows as f64),
            "general_position_cells" => self.general_position_cells.map(|x| x as f64),
            "cells" => self.cells.map(|x| x as f64),
            "general_position_rays" => self.general_position_rays.map(|x| x as f64),
            "rays" => Some(self.rays as f64),
            "faces" => self.faces.map(|x| x as f64),
            "arrangement_ms" => self.arrangement_ms,
            "rays_ms" => Some(self.rays_ms),
            "search_ms" => Some(self.search_ms),
            _ => None,
        }
    }
}

/// Rows of the infinitesimal scaling experiment: sizes up to `max_rows` constraints.
/// Beyond `max_faces` faces the f-vector is not enumerated (cells, faces and the
/// arrangement's time are then `None`); the rays and both planners still run.
pub fn rows(
    name: &str,
    max_rows: usize,
    max_faces: usize,
    repeat: usize,
) -> Result<Vec<InfinitesimalRow>, ScalingError> {
    let sizes: &[usize] = if name == "faces" {
        &[8, 12, 16, 20, 24, 28, 32, 36, 40, 48, 56, 64]
    } else {
        &[6, 8, 10, 12, 14, 16, 18, 20, 24, 28, 32, 36, 40, 48, 56, 64]
    };
    let mut out: Vec<InfinitesimalRow> = Vec::new();
    for &c in sizes {
        if c > max_rows {
            break;
        }
        let m = model(name, c, c as u64)?;
        let rows = m.rows();
        if out.last().map(|r| r.rows) == Some(rows.rows.len()) {
            continue;
        }
        let mut t_arr = Vec::new();
        let mut t_rays = Vec::new();
        let mut t_search = Vec::new();
        let mut facts = None;
        for _ in 0..repeat.max(1) {
            let t = Instant::now();
            let options = Options {
                max_faces,
                ..Options::faces()
            };
            let arr = match Arrangement::build::<Exact>(&rows.rows, &options) {
                Ok(a) => {
                    t_arr.push(t.elapsed().as_secs_f64() * 1e3);
                    a
                }
                Err(ArrangementError::TooManyFaces { .. }) => {
                    Arrangement::build::<Exact>(&rows.rows, &Options::rays())
                        .map_err(ScalingError::Arrangement)?
                }
                Err(e) => return Err(ScalingError::Arrangement(e)),
            };
            let full = PartSet::full(rows.part_count());

            let t = Instant::now();
            let ndbg = InfinitesimalNdbg::<Exact>::new(rows.clone()).map_err(ScalingError::Rays)?;
            let Ok(by_rays) = partition_all(&ndbg, &full, usize::MAX);
            t_rays.push(t.elapsed().as_secs_f64() * 1e3);

            let t = Instant::now();
            let planner =
                Infinitesimal::<Exact>::new(rows.clone()).map_err(ScalingError::Search)?;
            let found = planner
                .locally_free(&full, &SearchOptions::default(), &mut |_, _| {})
                .map_err(ScalingError::Search)?;
            t_search.push(t.elapsed().as_secs_f64() * 1e3);
            if Some(by_rays.splits.len()) != found.count.as_ref().and_then(|n| n.try_into().ok()) {
                return Err(ScalingError::Disagree {
                    family: name.to_string(),
                    c,
                    rays: by_rays.splits.len(),
                    search: found.count,
                });
            }
            facts = Some((arr, ndbg.rays, by_rays.splits.len()));
        }
        let (arr, rays_visited, splits) = facts.expect("one run");
        let f = arr.f_vector();
        let h = arr.hyperplanes().len() as u64;
        out.push(InfinitesimalRow {
            rows: rows.rows.len(),
            contacts: m.contacts.len(),
            parts: m.parts.len(),
            pairs: pairs_in_contact(&m),
            hyperplanes: arr.hyperplanes().len(),
            lineality: arr.lineality_dimension(),
            faces: f.as_ref().map(|f| f.iter().sum::<u64>()),
            f_vector: f,
            rays: arr.one_dimensional_faces(),
            cells: arr.cells(),
            general_position_cells: general_position_cells(h, 6).map(|x| x as u64),
            general_position_rays: general_position_rays(h, 6).map(|x| x as u64),
            rays_visited,
            splits,
            arrangement_ms: median(t_arr),
            rays_ms: median(t_rays).expect("one run"),
            search_ms: median(t_search).expect("one run"),
        });
    }
    Ok(out)
}
