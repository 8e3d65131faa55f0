//! The answer of `arrangement`: the central hyperplane arrangement of a set of rows as JSON
//! (at least `dimension`, `f_vector`, `rays`, the number of one-dimensional faces in R^d,
//! and `cells`, the full-dimensional faces; these names are a contract) and as text.

use crate::arrangement::hyperplane::{Arrangement, ArrangementError, Options, SignVector};
use crate::exact::{Exact, KernelChoice, NaiveF64, RobustF64, RowSet, format_rational};
use crate::io::json::rational_json;
use serde_json::{Map, Value, json};
use std::collections::HashMap;
use std::path::Path;

fn directions(a: &Arrangement) -> HashMap<&SignVector, &Vec<num_rational::BigRational>> {
    a.rays()
        .iter()
        .filter_map(|r| r.direction.as_ref().map(|d| (&r.signs, d)))
        .collect()
}

/// The JSON answer (field names documented in `docs/hyperplane_readme_section.md`).
pub fn report_json(a: &Arrangement, with_faces: bool) -> Value {
    let f = a.f_vector().expect("the command enumerates faces");
    let euler = crate::arrangement::hyperplane::counts::euler_characteristic(&f);
    let mut o = Map::new();
    o.insert("dimension".into(), json!(a.dimension()));
    o.insert("f_vector".into(), json!(f));
    o.insert("rays".into(), json!(f.get(1).copied().unwrap_or(0)));
    o.insert("cells".into(), json!(f[a.dimension()]));
    o.insert("kernel".into(), json!(a.kernel()));
    o.insert("number_type".into(), json!(a.number_type()));
    o.insert("row_count".into(), json!(a.row_count()));
    o.insert("hyperplanes".into(), json!(a.hyperplanes().len()));
    o.insert("zero_rows".into(), json!(a.zero_rows()));
    o.insert("rank".into(), json!(a.rank()));
    o.insert("lineality_dimension".into(), json!(a.lineality_dimension()));
    o.insert(
        "lineality_basis".into(),
        Value::Array(
            a.lineality_basis()
                .iter()
                .map(|v| Value::Array(v.iter().map(rational_json).collect()))
                .collect(),
        ),
    );
    o.insert("rays_modulo_lineality".into(), json!(a.rays().len()));
    o.insert("flats".into(), json!(a.flat_counts()));
    o.insert("euler_characteristic".into(), json!(euler as i64));
    if with_faces {
        let dirs = directions(a);
        let faces: Vec<Value> = a
            .faces()
            .expect("the command enumerates faces")
            .iter()
            .map(|face| {
                let mut e = Map::new();
                e.insert("dimension".into(), json!(face.dimension));
                e.insert("signs".into(), json!(face.signs.to_string()));
                if let Some(d) = dirs.get(&face.signs) {
                    e.insert(
                        "direction".into(),
                        Value::Array(d.iter().map(rational_json).collect()),
                    );
                }
                Value::Object(e)
            })
            .collect();
        o.insert("faces".into(), Value::Array(faces));
    }
    Value::Object(o)
}

fn vector(v: &[num_rational::BigRational]) -> String {
    let parts: Vec<String> = v.iter().map(format_rational).collect();
    format!("({})", parts.join(", "))
}

/// The arrangement of `rows` on the kernel asked for (exact rows widen by themselves) with
/// its faces (and a direction for each ray when `faces`), refusing more than `max_faces`
/// faces during the search.
pub fn build(
    kernel: KernelChoice,
    rows: &RowSet,
    faces: bool,
    max_faces: usize,
) -> Result<Arrangement, ArrangementError> {
    let mut options = Options::faces();
    options.max_faces = max_faces;
    if faces {
        options = options.with_directions();
    }
    match kernel {
        KernelChoice::Exact => Arrangement::build::<Exact>(rows, &options),
        KernelChoice::Robust => Arrangement::build::<RobustF64>(rows, &options),
        KernelChoice::Naive => Arrangement::build::<NaiveF64>(rows, &options),
    }
}

/// Why an arrangement was refused, naming `--max-faces` for its limit.
pub fn arrangement_error(e: &ArrangementError) -> String {
    match e {
        ArrangementError::TooManyFaces { limit } => {
            format!("the arrangement has more than {limit} faces (raise --max-faces)")
        }
        other => other.to_string(),
    }
}

/// The readable answer.
pub fn report_text(path: &Path, a: &Arrangement, with_faces: bool) -> String {
    let f = a.f_vector().expect("the command enumerates faces");
    let d = a.dimension();
    let euler = crate::arrangement::hyperplane::counts::euler_characteristic(&f);
    let mut s = String::new();
    s.push_str(&format!(
        "{}: {} rows, {} distinct hyperplanes in R^{d} (kernel {}, {})\n",
        path.display(),
        a.row_count(),
        a.hyperplanes().len(),
        a.kernel(),
        a.number_type()
    ));
    if !a.zero_rows().is_empty() {
        s.push_str(&format!("zero rows (no hyperplane): {:?}\n", a.zero_rows()));
    }
    s.push_str(&format!(
        "rank {}, lineality space of dimension {}",
        a.rank(),
        a.lineality_dimension()
    ));
    if !a.lineality_basis().is_empty() {
        let b: Vec<String> = a.lineality_basis().iter().map(|v| vector(v)).collect();
        s.push_str(&format!(" spanned by {}", b.join(", ")));
    }
    s.push('\n');
    let fs: Vec<String> = f.iter().map(u64::to_string).collect();
    s.push_str(&format!("f-vector (f_0 .. f_{d}): {}\n", fs.join(" ")));
    s.push_str(&format!(
        "rays {}, cells {}, rays modulo the lineality space {}\n",
        f.get(1).copied().unwrap_or(0),
        f[d],
        a.rays().len()
    ));
    s.push_str(&format!(
        "Euler: sum (-1)^k f_k = {euler} (expected (-1)^{d} = {})\n",
        crate::arrangement::hyperplane::counts::euler_expected(d)
    ));
    if with_faces {
        let dirs = directions(a);
        for face in a.faces().expect("the command enumerates faces") {
            s.push_str(&format!("dim {}  {}", face.dimension, face.signs));
            if let Some(v) = dirs.get(&face.signs) {
                s.push_str(&format!("  direction {}", vector(v)));
            }
            s.push('\n');
        }
    }
    s
}
