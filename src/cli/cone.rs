//! `apart cone "1 0 0" "0 0 1" … [--json] [--steps]`: procedure SOLVE on the
//! given inner normals (Appendix I): the shape of the cone `{x : x·nᵢ ≥ 0}`
//! with its minimal tangential and point representations. Exit 0 when the cone
//! holds a nonzero translation, 1 when it is POINT.

use super::{Error, Outcome};
use crate::cone::{V3, primitive_rational, solve};
use crate::exact::parse_rational;
pub use crate::io::cone::{cone_json, vector_json};
use num_bigint::BigInt;
use serde_json::{Value, json};

/// Arguments of `apart cone`.
#[derive(clap::Args, Debug)]
pub struct ConeArgs {
    /// Inner normals, each "x y z" (exact: integers, p/q, decimals; commas allowed).
    #[arg(allow_hyphen_values = true)]
    pub normals: Vec<String>,
    /// JSON output.
    #[arg(long)]
    pub json: bool,
    /// Also show the cone after each iteration of SOLVE.
    #[arg(long)]
    pub steps: bool,
}

/// Parses "x y z" into an exact vector, scaled to a primitive integer vector.
pub fn parse_vector(text: &str, what: &str) -> Result<V3<BigInt>, Error> {
    let qt = |t: &str| crate::exact::text::quote_with(t, '\'');
    let parts: Vec<&str> = text
        .split(|c: char| c.is_whitespace() || c == ',')
        .filter(|s| !s.is_empty())
        .collect();
    if parts.len() != 3 {
        return Err(Error::new(format!(
            "{what} {}: expected three numbers \"x y z\"",
            qt(text)
        )));
    }
    let mut v: [num_rational::BigRational; 3] = Default::default();
    for (i, p) in parts.iter().enumerate() {
        v[i] = parse_rational(p).map_err(|e| Error::new(format!("{what} {}: {e}", qt(text))))?;
    }
    let v = primitive_rational(&v);
    if v.iter().all(|x| x.sign() == num_bigint::Sign::NoSign) {
        return Err(Error::new(format!(
            "{what} {}: a normal must not be the zero vector",
            qt(text)
        )));
    }
    Ok(v)
}

fn vecs(vs: &[V3<BigInt>]) -> String {
    if vs.is_empty() {
        return "(none)".into();
    }
    vs.iter()
        .map(|v| format!("({} {} {})", v[0], v[1], v[2]))
        .collect::<Vec<_>>()
        .join(" ")
}

/// Runs `apart cone`.
pub fn run(mut args: ConeArgs) -> Result<Outcome, Error> {
    // Normals may start with '-', so the positional list takes hyphenated values;
    // the flags written after the normals are picked out of it here.
    args.normals.retain(|s| match s.as_str() {
        "--json" => {
            args.json = true;
            false
        }
        "--steps" => {
            args.steps = true;
            false
        }
        _ => true,
    });
    let normals = args
        .normals
        .iter()
        .enumerate()
        .map(|(i, s)| parse_vector(s, &format!("normal #{}", i + 1)))
        .collect::<Result<Vec<_>, _>>()?;
    let sol = solve(&normals);
    if args.json {
        let mut v = cone_json(&sol.cone);
        v["normals"] = Value::Array(sol.normals.iter().map(vector_json).collect());
        v["iterations"] = json!(sol.steps.len());
        v["machine_integers"] = json!(sol.machine_integers);
        if args.steps {
            v["steps"] = Value::Array(sol.steps.iter().map(|c| json!(c.paper_form())).collect());
        }
        outln!("{}", serde_json::to_string_pretty(&v).expect("JSON"));
    } else {
        if args.steps {
            for (i, c) in sol.steps.iter().enumerate() {
                outln!(
                    "iteration {}: n = {} -> {}",
                    i + 1,
                    vecs(&sol.normals[i..=i]),
                    c.paper_form()
                );
            }
        }
        let r = sol.cone.representations();
        outln!("shape: {}", r.shape);
        outln!("tangent (minimal): {}", vecs(&r.tangent));
        outln!("point (minimal): {}", vecs(&r.point));
        outln!("paper form: {}", sol.cone.paper_form());
    }
    Ok(Outcome::from_bool(sol.cone.is_nonzero()))
}
