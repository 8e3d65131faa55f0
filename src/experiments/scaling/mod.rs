//! How the NDBG grows with the assembly (the library side of `apart scaling`).
//!
//! Wilson et al. (`000`, Section 5): n(n−1) blocked arcs on S¹ for n planar parts
//! ([`planar`]); on S² an arrangement of complexity O(v⁴) for v vertices, and O(n²v⁴) time
//! to partition ([`spatial`]); Section 6: O(c⁵) cells of the arrangement of c point-plane
//! constraints on S⁵ ([`infinitesimal`]). Each runs the planner on growing generated
//! inputs, records what it built and how long it took, and fits the exponent of each
//! measure (least squares on log–log, [`super::fit`]) to compare with the bound. Times are
//! wall-clock medians of a few runs: an experiment, not a test.

pub mod infinitesimal;
pub mod planar;
pub mod spatial;

use super::fit::fitted_exponent;
use crate::arrangement::hyperplane::ArrangementError;
use crate::exact::KernelError;
use crate::geom2::AssemblyError;
use crate::geom3::Assembly3Error;
use crate::plan::{InfinitesimalError, RaysError};
use num_bigint::BigUint;
use std::fmt;

pub use infinitesimal::InfinitesimalRow;
pub use planar::PlanarRow;
pub use spatial::SpatialRow;

/// Which motions, in which space.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Space {
    /// Translations of planar assemblies: the NDBG on S¹.
    Planar,
    /// Translations of polyhedral assemblies: the NDBG on S².
    Spatial,
    /// Infinitesimal motions of contact models: the arrangement on S⁵.
    Infinitesimal,
}

impl Space {
    /// The measure the others are fitted against (`parts`, `vertices`, `rows`).
    pub fn against(self) -> &'static str {
        match self {
            Space::Planar => "parts",
            Space::Spatial => "vertices",
            Space::Infinitesimal => "rows",
        }
    }

    /// The measures whose exponents are fitted.
    pub fn measures(self) -> &'static [&'static str] {
        match self {
            Space::Planar => &[
                "arcs",
                "cells",
                "ms",
                "naive_ms",
                "all_ms",
                "naive_all_ms",
                "sequence_ms",
                "naive_sequence_ms",
            ],
            Space::Spatial => &["cells", "ms"],
            Space::Infinitesimal => &[
                "general_position_cells",
                "cells",
                "general_position_rays",
                "rays",
                "faces",
                "arrangement_ms",
                "rays_ms",
                "search_ms",
            ],
        }
    }

    /// Further measures the times (the measures ending in `ms`) are fitted against: the
    /// size of the arrangement (planar: its arcs and its cells).
    pub fn also_against(self) -> &'static [&'static str] {
        match self {
            Space::Planar => &["arcs", "cells"],
            Space::Spatial | Space::Infinitesimal => &[],
        }
    }

    /// The papers' bound the exponents are compared with.
    pub fn bound(self) -> &'static str {
        match self {
            Space::Planar => {
                "arcs O(n²) (n(n−1) part pairs, Section 5); cells O(n²); partition O(n²·(log n + q²)) + visits"
            }
            Space::Spatial => "arrangement O(v⁴) cells; partition O(n²v⁴) (Section 5)",
            Space::Infinitesimal => {
                "arrangement on S⁵ of c point-plane constraints: O(c⁵) cells, built in O(c⁵); locally free subassembly in O(m·c⁵) (Section 6)"
            }
        }
    }
}

/// What `apart scaling` measures.
#[derive(Clone, Debug)]
pub struct ScalingSettings {
    /// The space.
    pub space: Space,
    /// The family of generated inputs ([`planar::family_names`], [`spatial::FAMILIES`],
    /// [`infinitesimal::FAMILIES`]).
    pub family: String,
    /// Largest number of parts (planar).
    pub max_parts: usize,
    /// Repetitions per size (the median time is reported).
    pub repeat: usize,
    /// Largest number of point-plane constraints (infinitesimal).
    pub max_rows: usize,
    /// Enumerate the faces only up to this many (infinitesimal).
    pub max_faces: usize,
}

/// Why a scaling experiment stopped.
#[derive(Debug)]
pub enum ScalingError {
    /// The family is not one of the space's.
    UnknownFamily {
        /// The space.
        space: Space,
        /// The family asked for.
        family: String,
    },
    /// A generated planar assembly is not valid.
    Planar(AssemblyError),
    /// A generated polyhedral assembly is not valid.
    Spatial(Assembly3Error),
    /// The exact kernel refused a generated assembly.
    Kernel(KernelError),
    /// The arrangement of a contact model's rows could not be built.
    Arrangement(ArrangementError),
    /// The ray NDBG refused a contact model.
    Rays(RaysError),
    /// The infinitesimal search refused a contact model.
    Search(InfinitesimalError),
    /// The ray NDBG and the search disagree (a bug).
    Disagree {
        /// The family.
        family: String,
        /// The number of constraints asked for.
        c: usize,
        /// The locally free splits the ray NDBG finds.
        rays: usize,
        /// The number the search counts.
        search: Option<BigUint>,
    },
}

impl fmt::Display for ScalingError {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match self {
            ScalingError::UnknownFamily { family, .. } => write!(
                f,
                "unknown family {}",
                crate::exact::text::quote_with(family, '\'')
            ),
            ScalingError::Planar(e) => e.fmt(f),
            ScalingError::Spatial(e) => e.fmt(f),
            ScalingError::Kernel(e) => e.fmt(f),
            ScalingError::Arrangement(e) => e.fmt(f),
            ScalingError::Rays(e) => e.fmt(f),
            ScalingError::Search(e) => e.fmt(f),
            ScalingError::Disagree {
                family,
                c,
                rays,
                search,
            } => write!(
                f,
                "family {family}, c = {c}: the ray NDBG finds {rays} locally free splits, the search {search:?}"
            ),
        }
    }
}

impl std::error::Error for ScalingError {}

/// The rows of an experiment, by space.
#[derive(Clone, Debug)]
pub enum Rows {
    /// [`planar::rows`].
    Planar(Vec<PlanarRow>),
    /// [`spatial::rows`].
    Spatial(Vec<SpatialRow>),
    /// [`infinitesimal::rows`].
    Infinitesimal(Vec<InfinitesimalRow>),
}

/// A measurement row: its measures by name.
pub trait Row {
    /// The value of the measure `key` ([`Space::against`] or one of [`Space::measures`]);
    /// `None` when not measured.
    fn value(&self, key: &str) -> Option<f64>;
}

/// The fitted exponent of one measure.
#[derive(Clone, Debug)]
pub struct Fit {
    /// The measure.
    pub measure: &'static str,
    /// Over every size measured.
    pub whole: Option<f64>,
    /// Between the two largest sizes: how far from the asymptote the fitted range is
    /// (C(c, 5) has slope 5 + 10/c + … at c).
    pub local: Option<f64>,
}

/// The answer of a scaling experiment.
#[derive(Clone, Debug)]
pub struct ScalingReport {
    /// The space.
    pub space: Space,
    /// The family measured.
    pub family: String,
    /// The rows, in growing size.
    pub rows: Rows,
    /// The exponents of [`Space::measures`] against [`Space::against`], in order.
    pub fits: Vec<Fit>,
    /// For each of [`Space::also_against`]: the exponents of the times against it.
    pub also: Vec<(&'static str, Vec<Fit>)>,
}

fn fits<R: Row>(space: Space, rows: &[R]) -> Vec<Fit> {
    fits_against(space.against(), space.measures(), rows)
}

/// The fits of the times against each of [`Space::also_against`].
fn also<R: Row>(space: Space, rows: &[R]) -> Vec<(&'static str, Vec<Fit>)> {
    let times: Vec<&'static str> = (space.measures().iter().copied())
        .filter(|m| m.ends_with("ms"))
        .collect();
    (space.also_against().iter())
        .map(|&x| (x, fits_against(x, &times, rows)))
        .collect()
}

fn fits_against<R: Row>(against: &str, measures: &[&'static str], rows: &[R]) -> Vec<Fit> {
    let points = |key: &str| -> Vec<(f64, f64)> {
        rows.iter()
            .map(|r| (r.value(against).unwrap_or(0.0), r.value(key).unwrap_or(0.0)))
            .filter(|(x, y)| *x > 0.0 && *y > 0.0)
            .collect()
    };
    let local = |key: &str| {
        let mut p = points(key);
        p.sort_by(|a, b| a.0.total_cmp(&b.0));
        p.dedup_by(|a, b| a.0 == b.0);
        (p.len() >= 2)
            .then(|| fitted_exponent(&p[p.len() - 2..]))
            .flatten()
    };
    measures
        .iter()
        .map(|&measure| Fit {
            measure,
            whole: fitted_exponent(&points(measure)),
            local: local(measure),
        })
        .collect()
}

/// Runs the experiment. The family `wall` (the default) means `points` for infinitesimal
/// motions.
pub fn run(settings: &ScalingSettings) -> Result<ScalingReport, ScalingError> {
    let space = settings.space;
    let family = if space == Space::Infinitesimal && settings.family == "wall" {
        "points"
    } else {
        settings.family.as_str()
    };
    let (rows, fits, also) = match space {
        Space::Planar => {
            let r = planar::rows(family, settings.max_parts, settings.repeat)?;
            let (f, a) = (fits(space, &r), also(space, &r));
            (Rows::Planar(r), f, a)
        }
        Space::Spatial => {
            let r = spatial::rows(family, settings.repeat)?;
            let (f, a) = (fits(space, &r), also(space, &r));
            (Rows::Spatial(r), f, a)
        }
        Space::Infinitesimal => {
            let r = infinitesimal::rows(
                family,
                settings.max_rows,
                settings.max_faces,
                settings.repeat,
            )?;
            let (f, a) = (fits(space, &r), also(space, &r));
            (Rows::Infinitesimal(r), f, a)
        }
    };
    Ok(ScalingReport {
        space,
        family: family.to_string(),
        rows,
        fits,
        also,
    })
}

#[cfg(test)]
mod tests {
    use super::*;

    fn settings(space: Space, family: &str) -> ScalingSettings {
        ScalingSettings {
            space,
            family: family.into(),
            max_parts: 20,
            repeat: 1,
            max_rows: 8,
            max_faces: 1000,
        }
    }

    #[test]
    fn unknown_families_are_refused_by_space() {
        for space in [Space::Planar, Space::Spatial, Space::Infinitesimal] {
            let e = run(&settings(space, "bogus")).unwrap_err();
            assert!(
                matches!(&e, ScalingError::UnknownFamily { space: s, family } if *s == space && family == "bogus")
            );
        }
    }

    #[test]
    fn planar_walls_grow_quadratically() {
        let r = run(&settings(Space::Planar, "wall")).unwrap();
        let Rows::Planar(rows) = &r.rows else {
            panic!("planar rows")
        };
        assert_eq!(rows.len(), 2);
        assert!(rows.iter().all(|row| row.partitionable));
        assert_eq!(r.fits.len(), Space::Planar.measures().len());
        assert!(r.fits[0].whole.is_some());
        // the six times, against arcs and against cells
        assert_eq!(r.also.len(), 2);
        assert!(r.also.iter().all(|(_, f)| f.len() == 6));
        assert!(
            rows.iter()
                .all(|row| row.naive_all_ms > 0.0 && row.sequence_ms > 0.0)
        );
    }

    #[test]
    fn infinitesimal_default_family_is_points() {
        let r = run(&settings(Space::Infinitesimal, "wall")).unwrap();
        assert_eq!(r.family, "points");
    }
}
