//! Input and output formats: loading input files once (`load`), JSON and OBJ models, rows,
//! exact numbers in JSON, cones, the 3-SAT gadget and its formula, the planners' answers
//! (`answers`), the experiments' reports, SVG and DOT, and flag values as numbers (`flags`).
//!
//! May depend on every module below it; nothing here prints (but the progress bars on
//! stderr of `progress`, drawn only for a terminal).

pub mod answers;
mod assembly2;
mod assembly3;
pub mod cone;
pub mod contact;
pub mod dimacs;
pub mod dot;
mod error;
pub mod experiments;
pub mod flags;
pub mod formula;
pub mod gadget;
pub mod json;
pub mod load;
mod obj;
pub mod progress;
pub mod relational;
pub mod rows;
pub mod svg;

pub use assembly2::{
    assembly2_from_json, assembly2_text, assembly2_to_json, parse_json, parts_from_json,
    read_assembly2,
};
pub use assembly3::{
    OBJ_FREE_FORM, OBJ_IGNORED, assembly3_from_json, is_assembly3_json, parts3_from_json,
    parts3_from_obj, read_obj,
};
pub use error::{
    Assembly2JsonError, Assembly3JsonError, InputError, ObjError, VertexAt, VertexError,
    VertexProblem,
};
pub use obj::obj_text;
