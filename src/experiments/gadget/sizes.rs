//! Gadget size versus the formula (`apart gadget sizes`): parts, vertices and the largest
//! coordinate of the gadgets of random 3-SAT formulas against the number n of variables
//! (both Sidon constructions: Erdős–Turán, polynomial; powers of two, exponential) and
//! against the number m of clauses at fixed n, with fitted exponents (Wilson et al., `000`,
//! Section 3: the reduction is polynomial with the Erdős–Turán positions).

use super::{RatioError, clauses_for};
use crate::experiments::fit::{fitted_exponent, slope};
use crate::families::random_ksat;
use crate::hardness::gadget::{Gadget, GadgetError, SweepTooLarge, check_sweep};
use crate::hardness::sidon::SidonKind;
use std::fmt;

/// What `apart gadget sizes` sweeps.
#[derive(Clone, Debug)]
pub struct SizesSettings {
    /// Largest number of variables (the sweep over n is 1..=n_max).
    pub n_max: usize,
    /// Clauses per variable, an exact decimal or fraction (m = round(ratio·n)).
    pub ratio: String,
    /// Number of variables of the sweep over m (at least 1).
    pub fixed_n: usize,
    /// Seed of the random formulas.
    pub seed: u64,
    /// Refuse sweeps whose gadgets would have more rectangles than this in all.
    pub max_rectangles: usize,
}

/// Which sweep.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Sweep {
    /// Over n (m = round(ratio·n)).
    VersusN,
    /// Over m (n fixed).
    VersusM,
}

/// Why the sizes could not be measured.
#[derive(Debug)]
pub enum SizesError {
    /// The ratio is not usable.
    Ratio(RatioError),
    /// A sweep's gadgets would be too large.
    TooLarge {
        /// Which sweep.
        sweep: Sweep,
        /// By how much.
        error: SweepTooLarge,
    },
    /// A gadget of the sweep over n could not be built.
    GadgetN {
        /// Its variables.
        n: usize,
        /// Why.
        error: GadgetError,
    },
    /// A gadget of the sweep over m could not be built.
    GadgetM {
        /// Its clauses.
        m: usize,
        /// Why.
        error: GadgetError,
    },
}

impl fmt::Display for SizesError {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match self {
            SizesError::Ratio(e) => write!(f, "ratio {e}"),
            SizesError::TooLarge { error, .. } => error.fmt(f),
            SizesError::GadgetN { n, error } => write!(f, "n = {n}: {error}"),
            SizesError::GadgetM { m, error } => write!(f, "m = {m}: {error}"),
        }
    }
}

impl std::error::Error for SizesError {}

/// The size of one gadget.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct GadgetSize {
    /// Parts.
    pub parts: usize,
    /// Vertices.
    pub vertices: usize,
    /// The largest coordinate.
    pub max_coordinate: i64,
}

impl GadgetSize {
    fn of(g: &Gadget) -> GadgetSize {
        GadgetSize {
            parts: g.parts.len(),
            vertices: g.vertex_count(),
            max_coordinate: g.max_coordinate(),
        }
    }
}

/// One formula of the sweep over n.
#[derive(Clone, Debug)]
pub struct VersusN {
    /// Variables.
    pub n: usize,
    /// Clauses.
    pub m: usize,
    /// The gadget with Erdős–Turán positions.
    pub erdos_turan: GadgetSize,
    /// The gadget with powers of two (`None`: its coordinates exceed `i64`).
    pub powers_of_two: Option<GadgetSize>,
}

/// One formula of the sweep over m.
#[derive(Clone, Debug)]
pub struct VersusM {
    /// Variables.
    pub n: usize,
    /// Clauses.
    pub m: usize,
    /// The gadget (Erdős–Turán).
    pub size: GadgetSize,
}

/// Fitted exponents of the three measures.
#[derive(Clone, Copy, Debug, Default)]
pub struct Exponents {
    /// Of the parts.
    pub parts: Option<f64>,
    /// Of the vertices.
    pub vertices: Option<f64>,
    /// Of the largest coordinate.
    pub max_coordinate: Option<f64>,
}

/// The answer of `apart gadget sizes`.
#[derive(Clone, Debug)]
pub struct SizesReport {
    /// The settings swept.
    pub settings: SizesSettings,
    /// The sweep over n.
    pub versus_n: Vec<VersusN>,
    /// Exponents in n (n ≥ 2), Erdős–Turán.
    pub erdos_turan: Exponents,
    /// Exponents in n (n ≥ 2), powers of two.
    pub powers_of_two: Exponents,
    /// Growth of the powers-of-two largest coordinate: slope of its `log2` against n.
    pub log2_max_coordinate_per_variable: Option<f64>,
    /// Where the upper half of the range starts (`max(n_max / 2, 2)`).
    pub upper_half_from: f64,
    /// Exponents over the upper half (closer to the asymptotic exponent: offsets like the
    /// +2 of 2n + 2 parts pull the whole-range slope below it), Erdős–Turán.
    pub erdos_turan_upper: Exponents,
    /// The same, powers of two.
    pub powers_of_two_upper: Exponents,
    /// The number of variables of the sweep over m.
    pub fixed_n: usize,
    /// The sweep over m.
    pub versus_m: Vec<VersusM>,
    /// Exponents in m.
    pub exponents_m: Exponents,
}

/// The clause counts of the sweep over m: 4, 8, …, 512.
pub fn m_sweep() -> impl Iterator<Item = usize> {
    (0..8u32).map(|k| 4usize << k)
}

fn exponents(points: &[Vec<(f64, f64)>], fit: impl Fn(&[(f64, f64)]) -> Option<f64>) -> Exponents {
    Exponents {
        parts: fit(&points[0]),
        vertices: fit(&points[1]),
        max_coordinate: fit(&points[2]),
    }
}

/// Measures the gadget sizes (both sweeps are checked against the rectangle limit first).
pub fn sizes(settings: &SizesSettings) -> Result<SizesReport, SizesError> {
    let versus: Vec<(usize, usize)> = (1..=settings.n_max)
        .map(|n| Ok((n, clauses_for(&settings.ratio, n)?)))
        .collect::<Result<_, RatioError>>()
        .map_err(SizesError::Ratio)?;
    let too_large = |sweep| move |error| SizesError::TooLarge { sweep, error };
    // both constructions are built for every n
    check_sweep(versus.iter().flat_map(|&p| [p, p]), settings.max_rectangles)
        .map_err(too_large(Sweep::VersusN))?;
    let fixed_n = settings.fixed_n.max(1);
    check_sweep(m_sweep().map(|m| (fixed_n, m)), settings.max_rectangles)
        .map_err(too_large(Sweep::VersusM))?;
    // parts, vertices, largest coordinate: Erdős–Turán, then powers of two
    let mut f: [Vec<(f64, f64)>; 6] = Default::default();
    let mut versus_n = Vec::new();
    for &(n, m) in &versus {
        let cnf = random_ksat(n, m, 3, settings.seed);
        let et = Gadget::with_sequence(&cnf, SidonKind::ErdosTuran)
            .map_err(|error| SizesError::GadgetN { n, error })?;
        let p2 = Gadget::with_sequence(&cnf, SidonKind::PowersOfTwo).ok();
        let row = VersusN {
            n,
            m,
            erdos_turan: GadgetSize::of(&et),
            powers_of_two: p2.as_ref().map(GadgetSize::of),
        };
        if n >= 2 {
            let nf = n as f64;
            let e = row.erdos_turan;
            f[0].push((nf, e.parts as f64));
            f[1].push((nf, e.vertices as f64));
            f[2].push((nf, e.max_coordinate as f64));
            if let Some(p) = row.powers_of_two {
                f[3].push((nf, p.parts as f64));
                f[4].push((nf, p.vertices as f64));
                f[5].push((nf, p.max_coordinate as f64));
            }
        }
        versus_n.push(row);
    }
    let half = (settings.n_max / 2).max(2) as f64;
    let upper = |s: &[(f64, f64)]| {
        fitted_exponent(
            &s.iter()
                .copied()
                .filter(|p| p.0 >= half)
                .collect::<Vec<_>>(),
        )
    };
    let base2 = slope(&f[5].iter().map(|(x, y)| (*x, y.log2())).collect::<Vec<_>>());
    let mut versus_m = Vec::new();
    let mut mf: [Vec<(f64, f64)>; 3] = Default::default();
    for m in m_sweep() {
        let cnf = random_ksat(fixed_n, m, 3, settings.seed);
        let g = Gadget::new(&cnf).map_err(|error| SizesError::GadgetM { m, error })?;
        let size = GadgetSize::of(&g);
        mf[0].push((m as f64, size.parts as f64));
        mf[1].push((m as f64, size.vertices as f64));
        mf[2].push((m as f64, size.max_coordinate as f64));
        versus_m.push(VersusM {
            n: fixed_n,
            m,
            size,
        });
    }
    Ok(SizesReport {
        settings: settings.clone(),
        versus_n,
        erdos_turan: exponents(&f[0..3], fitted_exponent),
        powers_of_two: exponents(&f[3..6], fitted_exponent),
        log2_max_coordinate_per_variable: base2,
        upper_half_from: half,
        erdos_turan_upper: exponents(&f[0..3], upper),
        powers_of_two_upper: exponents(&f[3..6], upper),
        fixed_n,
        versus_m,
        exponents_m: exponents(&mf, fitted_exponent),
    })
}
