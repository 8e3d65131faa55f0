//! Central hyperplane arrangements in R^d: lineality space, rays, all faces with their
//! sign vectors, face counts.
//!
//! The rows `a_1 … a_m ∈ Q^d` define the hyperplanes `{x : a_i·x = 0}`; a face is a maximal
//! set of points with the same sign vector `σ_i = sign(a_i·x)`. The faces are relatively
//! open polyhedral cones of dimensions `ℓ … d`, where `ℓ` is the dimension of the lineality
//! space `L = {x : a_i·x = 0 ∀i}` (the minimal face). For rigid motions in 3D the twists are
//! `dX = (v, ω) ∈ R^6` and a vertex `p` on a face with outward normal `n` gives the row
//! `[n, p×n]`; in the plane `(v_x, v_y, ω) ∈ R^3` and the row `[n_x, n_y, p_x n_y − p_y n_x]`
//! (Wilson et al. 1995, Section 6: the arrangement on S⁵, and S² in the plane).
//!
//! Method ([`flats`]: lattice of flats by a canonical search over restrictions, exact and
//! fraction-free; [`faces`]: faces from the covers of the lattice, no arithmetic;
//! [`counts`]: closed forms and the Euler relation). Every algorithm runs on every
//! [`RowKernel`]; the exact kernels are the oracle.
//!
//! May depend on `exact` only.

pub mod counts;
pub mod faces;
pub mod flats;
mod signs;

pub use signs::{BitSet, SignParseError, SignVector};

use crate::exact::{KernelError, RowKernel, RowSet, Sign, linalg};
use num_rational::BigRational;
use num_traits::Zero;
use std::fmt;

/// Default bound on the number of faces enumerated by [`Arrangement::build`].
pub const DEFAULT_MAX_FACES: usize = 20_000_000;

/// What to compute.
#[derive(Clone, Debug, PartialEq, Eq)]
pub struct Options {
    /// Enumerate all faces (needed for the f-vector); otherwise only the rays.
    pub faces: bool,
    /// Compute a direction vector for every ray (one null space per ray).
    pub directions: bool,
    /// Refuse to enumerate more faces than this ([`ArrangementError::TooManyFaces`]); also
    /// bounds the number of rays, and with [`Options::faces`] the flat search stops as soon
    /// as the flats it visited prove more faces (a flat left with `c` hyperplanes holds at
    /// least `2c` faces), so the work before a refusal is `O(max_faces · m · d)` and memory
    /// stays bounded.
    pub max_faces: usize,
}

impl Options {
    /// Rays and lineality only.
    pub fn rays() -> Options {
        Options {
            faces: false,
            directions: false,
            max_faces: DEFAULT_MAX_FACES,
        }
    }

    /// Rays, lineality and every face.
    pub fn faces() -> Options {
        Options {
            faces: true,
            ..Options::rays()
        }
    }

    /// The same options, with ray directions.
    pub fn with_directions(self) -> Options {
        Options {
            directions: true,
            ..self
        }
    }
}

impl Default for Options {
    fn default() -> Options {
        Options::faces()
    }
}

/// Why an arrangement could not be built.
#[derive(Clone, Debug, PartialEq, Eq)]
pub enum ArrangementError {
    /// The kernel cannot represent the rows.
    Kernel(KernelError),
    /// More faces than [`Options::max_faces`].
    TooManyFaces {
        /// The limit.
        limit: usize,
    },
}

impl fmt::Display for ArrangementError {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match self {
            ArrangementError::Kernel(e) => write!(f, "{e}"),
            ArrangementError::TooManyFaces { limit } => {
                write!(f, "the arrangement has more than {limit} faces")
            }
        }
    }
}

impl std::error::Error for ArrangementError {}

impl From<KernelError> for ArrangementError {
    fn from(e: KernelError) -> ArrangementError {
        ArrangementError::Kernel(e)
    }
}

/// A face of the arrangement.
#[derive(Clone, Debug, PartialEq, Eq)]
pub struct Face {
    /// Its dimension (in R^d, lineality included).
    pub dimension: usize,
    /// `sign(a_i · x)` for every input row `i` and every `x` in the face.
    pub signs: SignVector,
    /// For rays, when asked for: a vector `x` of the face (an integer vector for the exact
    /// kernels; unique up to positive scaling when the lineality space is `{0}`).
    pub direction: Option<Vec<BigRational>>,
}

/// A central hyperplane arrangement, computed on some kernel.
#[derive(Clone, Debug)]
pub struct Arrangement {
    dimension: usize,
    kernel: &'static str,
    number_type: &'static str,
    row_map: Vec<Option<(usize, Sign)>>,
    hyperplanes: Vec<Vec<(usize, Sign)>>,
    lineality: usize,
    lineality_basis: Vec<Vec<BigRational>>,
    flat_counts: Vec<u64>,
    rays: Vec<Face>,
    faces: Option<Vec<Face>>,
}

impl Arrangement {
    /// Computes the arrangement of `rows` on kernel `K`.
    ///
    /// Arguments: the rows and the [`Options`]. Returns the arrangement: distinct
    /// hyperplanes, lineality space, rays with sign vectors, and with [`Options::faces`]
    /// every face (sign vectors over the input rows, in order of dimension).
    ///
    /// Complexity: the flat search costs `O(#flats · m · d)` operations of the kernel's
    /// number type (see [`flats`]); faces `O(#faces · #covers · m/64)`.
    ///
    /// ```
    /// use apart::arrangement::hyperplane::{Arrangement, Options};
    /// use apart::exact::{Exact, RowSet};
    /// // the coordinate planes of R^3 and the plane x + y + z = 0
    /// let rows = RowSet::from_i64(3, &[vec![1, 0, 0], vec![0, 1, 0], vec![0, 0, 1], vec![1, 1, 1]]).unwrap();
    /// let a = Arrangement::build::<Exact>(&rows, &Options::faces()).unwrap();
    /// assert_eq!(a.f_vector().unwrap(), vec![1, 12, 24, 14]);
    /// assert_eq!(a.lineality_dimension(), 0);
    /// // every ray is a half-line in the intersection of two of the planes
    /// assert!(a.rays().iter().all(|r| r.signs.zeros() == 2));
    /// ```
    pub fn build<K: RowKernel>(
        rows: &RowSet,
        options: &Options,
    ) -> Result<Arrangement, ArrangementError> {
        let d = rows.dimension();
        let lattice = K::run_rows(
            rows,
            flats::LatticeTask {
                dimension: d,
                want_flats: options.faces,
                max_rays: options.max_faces,
                max_faces: options.max_faces,
            },
        )?;
        if !lattice.complete {
            return Err(ArrangementError::TooManyFaces {
                limit: options.max_faces,
            });
        }
        let m = lattice.hyperplane_rep.len();
        let mut hyperplanes = vec![Vec::new(); m];
        for (i, e) in lattice.row_map.iter().enumerate() {
            if let Some((h, o)) = e {
                hyperplanes[*h].push((i, *o));
            }
        }
        let expansion = signs::RowExpansion::new(&lattice.row_map, m);
        let expand = |s: &SignVector| expansion.expand(s);
        let seen = if options.directions {
            Some(K::seen_rows(rows)?)
        } else {
            None
        };
        let mut rays = Vec::with_capacity(2 * lattice.rays.len());
        for ray in &lattice.rays {
            let direction = match &seen {
                Some(seen) => Some(ray_direction::<K>(rows, seen, &lattice, ray)?),
                None => None,
            };
            let neg_direction = direction
                .as_ref()
                .map(|v| v.iter().map(|x| -x).collect::<Vec<_>>());
            let signs = expand(&ray.signs);
            let negative = -&signs;
            rays.push(Face {
                dimension: lattice.lineality + 1,
                signs,
                direction,
            });
            rays.push(Face {
                dimension: lattice.lineality + 1,
                signs: negative,
                direction: neg_direction,
            });
        }
        let faces = if options.faces {
            let raw = faces::enumerate(&lattice, options.max_faces)
                .map_err(|limit| ArrangementError::TooManyFaces { limit })?;
            debug_assert!(
                !K::EXACT || raw.len() as u64 >= lattice.faces_lower_bound,
                "the flats' lower bound on the faces holds"
            );
            Some(
                raw.iter()
                    .map(|f| Face {
                        dimension: f.dim,
                        signs: expand(&f.signs),
                        direction: None,
                    })
                    .collect(),
            )
        } else {
            None
        };
        let lineality_basis = linalg::null_space::<K>(rows)?;
        Ok(Arrangement {
            dimension: d,
            kernel: K::NAME,
            number_type: lattice.number_type,
            row_map: lattice.row_map,
            hyperplanes,
            lineality: lattice.lineality,
            lineality_basis,
            flat_counts: lattice.flat_counts,
            rays,
            faces,
        })
    }

    /// The dimension `d` of the space.
    pub fn dimension(&self) -> usize {
        self.dimension
    }

    /// The kernel it was computed on.
    pub fn kernel(&self) -> &'static str {
        self.kernel
    }

    /// The number type the flat search ran on (`"i64"` … `"bigint"`, `"f64"`).
    pub fn number_type(&self) -> &'static str {
        self.number_type
    }

    /// Number of input rows.
    pub fn row_count(&self) -> usize {
        self.row_map.len()
    }

    /// The distinct hyperplanes, each as its rows with their orientation relative to the
    /// first (repeated rows and opposite rows define the same hyperplane).
    pub fn hyperplanes(&self) -> &[Vec<(usize, Sign)>] {
        &self.hyperplanes
    }

    /// The hyperplane of row `i` and its orientation, `None` for a zero row.
    pub fn hyperplane_of(&self, i: usize) -> Option<(usize, Sign)> {
        self.row_map[i]
    }

    /// The zero rows (they define no hyperplane; their sign is 0 on every face).
    pub fn zero_rows(&self) -> Vec<usize> {
        (0..self.row_map.len())
            .filter(|&i| self.row_map[i].is_none())
            .collect()
    }

    /// The rank of the rows, `d − ℓ`.
    pub fn rank(&self) -> usize {
        self.dimension - self.lineality
    }

    /// The dimension `ℓ` of the lineality space.
    pub fn lineality_dimension(&self) -> usize {
        self.lineality
    }

    /// A basis of the lineality space `{x : a_i·x = 0 ∀i}` (integer vectors for the exact
    /// kernels).
    pub fn lineality_basis(&self) -> &[Vec<BigRational>] {
        &self.lineality_basis
    }

    /// The rays: the minimal faces above the lineality space, of dimension `ℓ + 1` (half-lines
    /// when `ℓ = 0`), two per flat of that dimension, deduplicated by zero set.
    pub fn rays(&self) -> &[Face] {
        &self.rays
    }

    /// Number of flats of each dimension `0..=d` (the Whitney numbers of the second kind).
    pub fn flat_counts(&self) -> &[u64] {
        &self.flat_counts
    }

    /// Every face, in order of dimension (with [`Options::faces`]).
    pub fn faces(&self) -> Option<&[Face]> {
        self.faces.as_deref()
    }

    /// `(f_0, …, f_d)`: number of faces of each dimension in R^d (with [`Options::faces`]).
    pub fn f_vector(&self) -> Option<Vec<u64>> {
        let faces = self.faces.as_ref()?;
        let mut f = vec![0u64; self.dimension + 1];
        for face in faces {
            f[face.dimension] += 1;
        }
        Some(f)
    }

    /// Number of full-dimensional faces (with [`Options::faces`]).
    pub fn cells(&self) -> Option<u64> {
        self.f_vector().map(|f| f[self.dimension])
    }

    /// Number of one-dimensional faces in R^d: the rays when `ℓ = 0`, the lineality line
    /// itself when `ℓ = 1`, none when `ℓ ≥ 2`.
    pub fn one_dimensional_faces(&self) -> u64 {
        match self.lineality {
            0 => self.rays.len() as u64,
            1 => 1,
            _ => 0,
        }
    }

    /// The sign vector of a point, on the input rows (exact, for checking).
    pub fn signs_of(rows: &RowSet, x: &[BigRational]) -> SignVector {
        let signs: Vec<Sign> = rows
            .rationals()
            .iter()
            .map(|r| Sign::of(&r.iter().zip(x).map(|(a, b)| a * b).sum::<BigRational>()))
            .collect();
        SignVector::from_signs(&signs)
    }
}

fn ray_direction<K: RowKernel>(
    rows: &RowSet,
    seen: &[Vec<BigRational>],
    lattice: &flats::Lattice,
    ray: &flats::RayFlat,
) -> Result<Vec<BigRational>, KernelError> {
    let (start, len) = ray.chain;
    let chain: Vec<usize> = lattice.chains[start..start + len]
        .iter()
        .map(|&h| lattice.hyperplane_rep[h])
        .collect();
    let basis = linalg::null_space::<K>(&rows.select(&chain))?;
    let reference = (0..lattice.hyperplane_rep.len()).find(|&h| !ray.signs.get(h).is_zero());
    let Some(h) = reference else {
        return Ok(basis.into_iter().next().unwrap_or_default());
    };
    let r = &seen[lattice.hyperplane_rep[h]];
    for b in basis {
        let v: BigRational = r.iter().zip(&b).map(|(x, y)| x * y).sum();
        if v.is_zero() {
            continue;
        }
        return Ok(if Sign::of(&v) == ray.signs.get(h) {
            b
        } else {
            b.iter().map(|x| -x).collect()
        });
    }
    // unreachable in exact arithmetic (the ray's line is the null space of its chain, and the
    // reference row is nonzero on it); a float kernel's inconsistent answer is an error, not
    // a zero "direction"
    Err(KernelError::RayOutsideSignVector { kernel: K::NAME })
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::exact::{Exact, ExactBig, NaiveF64, RobustF64};

    fn octant_rows() -> RowSet {
        RowSet::from_i64(
            3,
            &[
                vec![1, 0, 0],
                vec![0, 1, 0],
                vec![0, 0, 1],
                vec![0, 0, -3],
                vec![0, 0, 0],
            ],
        )
        .unwrap()
    }

    #[test]
    fn octants_on_every_kernel() {
        let rows = octant_rows();
        let opts = Options::faces().with_directions();
        let a = Arrangement::build::<Exact>(&rows, &opts).unwrap();
        assert_eq!(a.f_vector().unwrap(), vec![1, 6, 12, 8]);
        assert_eq!(a.hyperplanes().len(), 3);
        assert_eq!(a.zero_rows(), vec![4]);
        assert_eq!(a.number_type(), "i64");
        for r in a.rays() {
            let x = r.direction.as_ref().unwrap();
            assert_eq!(Arrangement::signs_of(&rows, x), r.signs);
        }
        let faces = a.faces().unwrap();
        for f in faces {
            assert_eq!(f.signs.get(3), -f.signs.get(2));
            assert_eq!(f.signs.get(4), Sign::Zero);
        }
        for other in [
            Arrangement::build::<ExactBig>(&rows, &opts).unwrap(),
            Arrangement::build::<RobustF64>(&rows, &opts).unwrap(),
            Arrangement::build::<NaiveF64>(&rows, &opts).unwrap(),
        ] {
            assert_eq!(other.f_vector(), a.f_vector());
            assert_eq!(other.faces(), a.faces());
        }
    }

    #[test]
    fn too_many_faces_is_an_error() {
        let mut o = Options::faces();
        o.max_faces = 10;
        assert_eq!(
            Arrangement::build::<Exact>(&octant_rows(), &o).unwrap_err(),
            ArrangementError::TooManyFaces { limit: 10 }
        );
    }
}
