//! The invariant checker of the arrangement.

use super::S2Arrangement;
use super::geometry::in_set;
use crate::exact::Kernel3;
use std::fmt;

/// The first invariant an arrangement violates ([`S2Arrangement::sanity_check`]).
#[derive(Clone, Debug, PartialEq, Eq)]
pub enum S2SanityError {
    /// Contradictory signs during the construction, a disconnected graph, a face walk that
    /// does not close, or Euler's relation violated.
    Inconsistent,
    /// A vertex with the same direction as an earlier one.
    RepeatedVertex {
        /// The later vertex.
        vertex: usize,
    },
    /// An edge with an endpoint off its circle.
    EndpointOffCircle {
        /// The edge.
        edge: usize,
    },
    /// A face whose sets differ from a direct test at an interior point.
    FaceSets {
        /// The true face.
        face: usize,
    },
}

impl fmt::Display for S2SanityError {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match self {
            S2SanityError::Inconsistent => write!(
                f,
                "inconsistent construction (contradictory signs, or a disconnected graph)"
            ),
            S2SanityError::RepeatedVertex { vertex } => {
                write!(f, "vertex {vertex} repeats another")
            }
            S2SanityError::EndpointOffCircle { edge } => {
                write!(f, "edge {edge} has an endpoint off its circle")
            }
            S2SanityError::FaceSets { face } => write!(
                f,
                "face {face}: its sets differ from a direct test at an interior point"
            ),
        }
    }
}

impl std::error::Error for S2SanityError {}

impl<K: Kernel3> S2Arrangement<K> {
    /// Checks the invariants (exact kernels): the construction was consistent (every vertex
    /// reached from several circles got the same sets, the graph is connected, Euler's
    /// relation V − E + F = 2 holds for the refined arrangement); vertices are distinct
    /// directions; every edge lies on its circle; a set contains a face iff it contains a
    /// direct test point of it. Returns the first violation.
    pub fn sanity_check(&self) -> Result<(), S2SanityError> {
        if !self.consistent {
            return Err(S2SanityError::Inconsistent);
        }
        let mut keys = std::collections::HashSet::new();
        for (i, v) in self.vertices.iter().enumerate() {
            if !keys.insert(K::key3(&v.dir)) {
                return Err(S2SanityError::RepeatedVertex { vertex: i });
            }
        }
        for (i, e) in self.edges.iter().enumerate() {
            let n = &self.circles[e.circle];
            for v in [e.from, e.to] {
                if !K::dot3(n, &self.vertices[v].dir).is_zero() {
                    return Err(S2SanityError::EndpointOffCircle { edge: i });
                }
            }
        }
        for f in 0..self.true_faces.len() {
            let p = self.face_interior(f);
            let direct: Vec<u32> = (0..self.regions.len() as u32)
                .filter(|&r| in_set::<K>(&self.regions[r as usize], &p))
                .collect();
            if direct != self.true_faces[f].inside {
                return Err(S2SanityError::FaceSets { face: f });
            }
        }
        Ok(())
    }
}
