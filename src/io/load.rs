//! Loading input files: each file is opened and read once, within the input limits
//! ([`Limits`]), and parsed once into a typed model ([`Input`]: a planar or polyhedral
//! assembly, or a contact model). Every error is a [`LoadError`] naming the file.
//!
//! `.obj` files are polyhedral assemblies; JSON files are contact models when they have
//! `"contacts"`, polyhedral assemblies when their parts have `"pieces"`, planar ones
//! otherwise. An assembly with more pairs of convex pieces of different parts than
//! [`Limits::max_piece_pairs`] allows is refused before any planner runs (a polyhedral part's
//! pieces counted once merged by [`crate::geom3::merge_pieces`], as the planner builds them:
//! a voxel puzzle is as many boxes as its parts need, not one piece per cube).

use super::contact::{ContactJsonError, contact_model_from_json, is_contact_model_json};
use super::{InputError, assembly2_from_json, assembly3_from_json, parse_json};
use crate::contact::{ContactModel, PolyhedralContactError, planar_contacts, polyhedral_contacts};
use crate::geom2::Assembly2;
use crate::geom3::Assembly3;
use serde_json::Value;
use std::fmt;
use std::path::{Path, PathBuf};

/// Default of `--max-input-bytes`: 64 MiB (the largest fixture is under 1 MB; a JSON model
/// takes about ten times its size in memory once parsed).
pub const DEFAULT_MAX_INPUT_BYTES: u64 = 64 << 20;

/// Default of `--max-piece-pairs` for planar assemblies: the planar NDBG computes one blocked
/// arc set per pair of convex pieces of different parts, about 5 µs and 150 bytes each
/// (2,000 separate squares: 2·10⁶ pairs, 9 s, 310 MB; 10,000 would need 8 GB).
pub const MAX_PIECE_PAIRS_2D: u64 = 2_000_000;

/// Default of `--max-piece-pairs` for polyhedral assemblies: the arrangement on S² grows
/// faster than the pairs (100 separate cubes, 4,950 pairs: 6 s; 200 cubes: over a minute);
/// the largest fixture, the stick maze, has 1,377.
pub const MAX_PIECE_PAIRS_3D: u64 = 10_000;

/// Bounds on what the loader accepts (the command line's `--max-input-bytes` and
/// `--max-piece-pairs`); each refusal is a [`LoadError`] naming the file, the limit and the
/// flag.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct Limits {
    /// Refuse files larger than this many bytes (read no further).
    pub max_input_bytes: u64,
    /// Refuse assemblies with more pairs of convex pieces of different parts than this
    /// (`None`: [`MAX_PIECE_PAIRS_2D`] planar, [`MAX_PIECE_PAIRS_3D`] polyhedral).
    pub max_piece_pairs: Option<u64>,
}

impl Default for Limits {
    fn default() -> Limits {
        Limits {
            max_input_bytes: DEFAULT_MAX_INPUT_BYTES,
            max_piece_pairs: None,
        }
    }
}

impl Limits {
    /// The piece-pair limit for an assembly of the given dimension.
    pub fn piece_pairs(&self, planar: bool) -> u64 {
        match self.max_piece_pairs {
            Some(n) => n,
            None if planar => MAX_PIECE_PAIRS_2D,
            None => MAX_PIECE_PAIRS_3D,
        }
    }
}

/// An assembly of either dimension.
pub enum Model {
    /// A planar assembly (JSON with `"polygon"`/`"polygons"` parts).
    Planar(Assembly2),
    /// A polyhedral assembly (OBJ, or JSON with `"pieces"` parts).
    Polyhedral(Assembly3),
}

impl Model {
    /// Part names.
    pub fn names(&self) -> Vec<String> {
        match self {
            Model::Planar(a) => a.names(),
            Model::Polyhedral(a) => a.names(),
        }
    }
    /// Whether the exact kernel runs on machine integers.
    pub fn fits_i64(&self) -> bool {
        match self {
            Model::Planar(a) => a.fits_exact_i64(),
            Model::Polyhedral(a) => a.fits_exact_i64(),
        }
    }
}

/// An input file of the planners: an assembly, or a contact model (JSON with `"contacts"`).
pub enum Input {
    /// A validated planar or polyhedral assembly.
    Model(Model),
    /// A validated contact model.
    Contacts(ContactModel),
}

/// What a contact model was read or computed from.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Source {
    /// A contact model file.
    ContactModel,
    /// A planar assembly, whose exact contacts were computed.
    PlanarAssembly,
    /// A polyhedral assembly, whose exact contacts were computed.
    PolyhedralAssembly,
}

impl Source {
    /// `"contact model"`, `"planar assembly"` or `"polyhedral assembly"` (as printed).
    pub fn name(self) -> &'static str {
        match self {
            Source::ContactModel => "contact model",
            Source::PlanarAssembly => "planar assembly",
            Source::PolyhedralAssembly => "polyhedral assembly",
        }
    }
}

impl fmt::Display for Source {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        f.write_str(self.name())
    }
}

/// A contact model and where it came from.
pub struct LoadedContacts {
    /// The model as read or computed.
    pub model: ContactModel,
    /// What it was read or computed from.
    pub source: Source,
}

/// Why a file could not be loaded.
#[derive(Debug)]
pub enum LoadErrorKind {
    /// The file cannot be opened or read.
    Read(std::io::Error),
    /// The file is larger than [`Limits::max_input_bytes`].
    TooLarge {
        /// The limit in bytes.
        limit: u64,
    },
    /// The file is not UTF-8 text.
    NotUtf8 {
        /// The offset of the first invalid byte.
        offset: usize,
    },
    /// An assembly format (JSON syntax, planar or polyhedral JSON, OBJ, the grid, validity).
    Assembly(InputError),
    /// The contact-model format.
    Contacts(ContactJsonError),
    /// The contacts of a polyhedral assembly cannot be computed.
    PolyhedralContacts(PolyhedralContactError),
    /// More pairs of convex pieces of different parts than [`Limits::piece_pairs`].
    PiecePairs {
        /// The pairs in the assembly.
        pairs: u128,
        /// The limit.
        limit: u64,
        /// Whether the assembly is planar.
        planar: bool,
    },
    /// A contact model where an assembly's geometry is needed.
    NoGeometry,
}

impl fmt::Display for LoadErrorKind {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match self {
            LoadErrorKind::Read(e) => write!(f, "cannot read: {e}"),
            LoadErrorKind::TooLarge { limit } => write!(
                f,
                "the file is larger than the limit of {limit} bytes (raise it with --max-input-bytes)"
            ),
            LoadErrorKind::NotUtf8 { offset } => write!(
                f,
                "cannot read: not UTF-8 text (invalid byte at offset {offset})"
            ),
            LoadErrorKind::Assembly(e) => e.fmt(f),
            LoadErrorKind::Contacts(e) => e.fmt(f),
            LoadErrorKind::PolyhedralContacts(e) => e.fmt(f),
            LoadErrorKind::PiecePairs {
                pairs,
                limit,
                planar,
            } => write!(
                f,
                "the assembly has {pairs} pairs of convex pieces of different parts, more than the limit of {limit} for {} assemblies (raise it with --max-piece-pairs)",
                if *planar { "planar" } else { "polyhedral" }
            ),
            LoadErrorKind::NoGeometry => f.write_str(
                "a contact model has no geometry for translations to infinity: use partition --motion infinitesimal",
            ),
        }
    }
}

/// A file that could not be loaded: the file, and why (`Display`: `FILE: why`).
#[derive(Debug)]
pub struct LoadError {
    /// The file.
    pub path: PathBuf,
    /// Why.
    pub kind: LoadErrorKind,
}

impl LoadError {
    /// An error about `path`.
    pub fn new(path: &Path, kind: LoadErrorKind) -> LoadError {
        LoadError {
            path: path.to_path_buf(),
            kind,
        }
    }
}

impl fmt::Display for LoadError {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        write!(f, "{}: {}", self.path.display(), self.kind)
    }
}

impl std::error::Error for LoadError {
    fn source(&self) -> Option<&(dyn std::error::Error + 'static)> {
        match &self.kind {
            LoadErrorKind::Read(e) => Some(e),
            _ => None,
        }
    }
}

/// Reads and parses input files within [`Limits`].
#[derive(Clone, Copy, Debug, Default)]
pub struct Loader {
    /// The limits.
    pub limits: Limits,
}

impl Loader {
    /// A loader with the given limits.
    pub fn new(limits: Limits) -> Loader {
        Loader { limits }
    }

    /// Reads a whole input file as UTF-8 text, without its byte-order mark; refuses a file
    /// larger than the limit, reading no more than the limit (a device or a pipe that never
    /// ends is refused too).
    pub fn text(&self, path: &Path) -> Result<String, LoadError> {
        use std::io::Read;
        let limit = self.limits.max_input_bytes;
        let fail = |kind| LoadError::new(path, kind);
        let file = std::fs::File::open(path).map_err(|e| fail(LoadErrorKind::Read(e)))?;
        if file
            .metadata()
            .is_ok_and(|m| m.is_file() && m.len() > limit)
        {
            return Err(fail(LoadErrorKind::TooLarge { limit }));
        }
        let mut bytes = Vec::new();
        file.take(limit.saturating_add(1))
            .read_to_end(&mut bytes)
            .map_err(|e| fail(LoadErrorKind::Read(e)))?;
        if bytes.len() as u64 > limit {
            return Err(fail(LoadErrorKind::TooLarge { limit }));
        }
        let mut text = String::from_utf8(bytes).map_err(|e| {
            fail(LoadErrorKind::NotUtf8 {
                offset: e.utf8_error().valid_up_to(),
            })
        })?;
        if text.starts_with('\u{feff}') {
            text.drain(..'\u{feff}'.len_utf8());
        }
        Ok(text)
    }

    /// Reads an input file once: an assembly of either dimension or a contact model.
    pub fn input(&self, path: &Path) -> Result<Input, LoadError> {
        let text = self.text(path)?;
        let assembly = |e| LoadError::new(path, LoadErrorKind::Assembly(e));
        let model = if is_obj_path(path) {
            super::read_obj(&text)
                .map(Model::Polyhedral)
                .map_err(assembly)?
        } else {
            let doc = parse_json(&text).map_err(assembly)?;
            if is_contact_model_json(&doc) {
                return contact_model_from_json(&doc)
                    .map(Input::Contacts)
                    .map_err(|e| LoadError::new(path, LoadErrorKind::Contacts(e)));
            }
            model_from_json(&doc).map_err(assembly)?
        };
        self.check_model(path, &model)?;
        Ok(Input::Model(model))
    }

    /// Reads an assembly file of either dimension ([`Loader::input`]; a contact model is
    /// refused: it has no geometry).
    pub fn model(&self, path: &Path) -> Result<Model, LoadError> {
        match self.input(path)? {
            Input::Model(m) => Ok(m),
            Input::Contacts(_) => Err(LoadError::new(path, LoadErrorKind::NoGeometry)),
        }
    }

    /// Reads a planar assembly file.
    pub fn planar(&self, path: &Path) -> Result<Assembly2, LoadError> {
        let text = self.text(path)?;
        let assembly = |e| LoadError::new(path, LoadErrorKind::Assembly(e));
        let doc = parse_json(&text).map_err(assembly)?;
        let a = assembly2_from_json(&doc).map_err(assembly)?;
        self.check_pairs(path, a.parts.iter().map(|p| p.pieces.len()), true)?;
        Ok(a)
    }

    /// Reads a contact model, or computes the exact contacts of an assembly file.
    pub fn contacts(&self, path: &Path) -> Result<LoadedContacts, LoadError> {
        Ok(match self.input(path)? {
            Input::Contacts(model) => LoadedContacts {
                model,
                source: Source::ContactModel,
            },
            Input::Model(Model::Planar(a)) => LoadedContacts {
                model: planar_contacts(&a),
                source: Source::PlanarAssembly,
            },
            Input::Model(Model::Polyhedral(a)) => LoadedContacts {
                model: polyhedral_contacts(&a)
                    .map_err(|e| LoadError::new(path, LoadErrorKind::PolyhedralContacts(e)))?,
                source: Source::PolyhedralAssembly,
            },
        })
    }

    /// `Ok` if the model's piece pairs are within the limit.
    fn check_model(&self, path: &Path, model: &Model) -> Result<(), LoadError> {
        match model {
            Model::Planar(a) => {
                self.check_pairs(path, a.parts.iter().map(|p| p.pieces.len()), true)
            }
            Model::Polyhedral(a) => self.check_pairs(
                path,
                a.parts
                    .iter()
                    .map(|p| crate::geom3::merge_pieces(&p.pieces).1.after),
                false,
            ),
        }
    }

    /// Refuses more pairs of pieces of different parts than the limit allows.
    fn check_pairs(
        &self,
        path: &Path,
        pieces: impl Iterator<Item = usize>,
        planar: bool,
    ) -> Result<(), LoadError> {
        let pairs = piece_pairs(pieces);
        let limit = self.limits.piece_pairs(planar);
        if pairs > limit as u128 {
            return Err(LoadError::new(
                path,
                LoadErrorKind::PiecePairs {
                    pairs,
                    limit,
                    planar,
                },
            ));
        }
        Ok(())
    }
}

/// Pairs of pieces of different parts, for parts with the given numbers of pieces.
fn piece_pairs(pieces: impl Iterator<Item = usize>) -> u128 {
    let (mut sum, mut squares) = (0u128, 0u128);
    for p in pieces {
        sum += p as u128;
        squares += (p as u128) * (p as u128);
    }
    (sum * sum - squares) / 2
}

/// Whether `path` names an OBJ file (by its extension, any case).
fn is_obj_path(path: &Path) -> bool {
    path.extension()
        .and_then(|e| e.to_str())
        .is_some_and(|e| e.eq_ignore_ascii_case("obj"))
}

/// The assembly of a parsed JSON document (planar or polyhedral).
fn model_from_json(doc: &Value) -> Result<Model, InputError> {
    if super::is_assembly3_json(doc) {
        assembly3_from_json(doc).map(Model::Polyhedral)
    } else {
        assembly2_from_json(doc).map(Model::Planar)
    }
}

/// Reads an input file with the default limits ([`Loader::input`]).
pub fn load_input(path: &Path) -> Result<Input, LoadError> {
    Loader::default().input(path)
}

/// Reads an assembly file with the default limits ([`Loader::model`]).
pub fn load_model(path: &Path) -> Result<Model, LoadError> {
    Loader::default().model(path)
}

/// Reads a contact model, or computes an assembly's contacts, with the default limits
/// ([`Loader::contacts`]).
pub fn load_contacts(path: &Path) -> Result<LoadedContacts, LoadError> {
    Loader::default().contacts(path)
}
