//! Inputs and their transformed variants.
//!
//! - [`variants2`], [`variants3`], [`variants_model`]: every exact transform of a planar
//!   assembly, a polyhedral assembly, a contact model, each with what it does to answers
//!   (the similarity and the renaming); random choices come from a seeded SplitMix64, so a
//!   property-test case names its variants by its seed.
//!
//! Pegs in slots of random dimensions are in [`super::pegs`].

use super::contact_transforms::*;
use super::transforms::*;
use apart::contact::{Contact, ContactModel};
use apart::families::{PYTHAGOREAN_TRIPLES, SplitMix64};
use apart::geom2::{Assembly2, PartInput};
use apart::geom3::{Assembly3, PartInput3, PieceInput};
use apart::io::contact::{contact_model_from_json, contact_model_to_json};
use std::collections::BTreeMap;

/// Convex cells of every part of a planar assembly, from its own decomposition (for inputs
/// that come without an independent one).
pub fn cells_of(asm: &Assembly2) -> Vec<Vec<Vec<[Q; 2]>>> {
    asm.parts
        .iter()
        .map(|p| {
            p.pieces
                .iter()
                .map(|r| r.iter().map(|v| asm.rational(v)).collect())
                .collect()
        })
        .collect()
}

/// A renaming: old name → new name (empty: identity).
#[derive(Clone, Debug, Default)]
pub struct Rename(pub BTreeMap<String, String>);

impl Rename {
    /// The new name of `s`.
    pub fn of(&self, s: &str) -> String {
        self.0.get(s).cloned().unwrap_or_else(|| s.to_string())
    }

    /// The renaming back.
    pub fn inverse(&self) -> Rename {
        Rename(self.0.iter().map(|(a, b)| (b.clone(), a.clone())).collect())
    }
}

fn fresh_names(old: &[String], rng: &mut SplitMix64) -> Rename {
    let mut ids: Vec<usize> = (0..old.len()).collect();
    rng.shuffle(&mut ids);
    Rename(
        old.iter()
            .zip(ids)
            .map(|(n, k)| (n.clone(), format!("renamed {k} ({})", n.len())))
            .collect(),
    )
}

/// A permutation of `0..n` that moves index 0 when `n > 1`.
pub fn shuffled(n: usize, rng: &mut SplitMix64) -> Vec<usize> {
    let mut v: Vec<usize> = (0..n).collect();
    rng.shuffle(&mut v);
    if n > 1 && v[0] == 0 {
        v.swap(0, 1 + rng.index(n - 1));
    }
    v
}

/// A random rotation from a Pythagorean triple, in a random quadrant.
pub fn random_rotation2(rng: &mut SplitMix64) -> Sim2 {
    let (a, b, c) = PYTHAGOREAN_TRIPLES[rng.index(PYTHAGOREAN_TRIPLES.len())];
    let (a, b) = if rng.chance(1, 2) { (a, b) } else { (b, a) };
    let sa = if rng.chance(1, 2) { a } else { -a };
    let sb = if rng.chance(1, 2) { b } else { -b };
    Sim2::rotation(sa, sb, c)
}

/// A random fraction `n/d`, `|n/d| ≤ 6`, `d ≤ 9`.
pub fn random_fraction(rng: &mut SplitMix64) -> Q {
    let d = 1 + rng.below(9) as i64;
    let n = rng.below((12 * d + 1) as u64) as i64 - 6 * d;
    qf(n, d)
}

/// A random positive scale (`1/3`, `5/2`, `7/10`, `3`, `2/9`, …).
pub fn random_scale(rng: &mut SplitMix64) -> Q {
    let d = 1 + rng.below(9) as i64;
    let n = 1 + rng.below(20) as i64;
    if n == d { qf(n + 1, d) } else { qf(n, d) }
}

fn random_translation2(rng: &mut SplitMix64) -> Sim2 {
    Sim2::translation([random_fraction(rng), random_fraction(rng)])
}

fn random_line(rng: &mut SplitMix64) -> (i64, i64) {
    loop {
        let a = rng.below(7) as i64 - 3;
        let b = rng.below(7) as i64 - 3;
        if (a, b) != (0, 0) {
            return (a, b);
        }
    }
}

/// A transformed input and what the transform does to answers.
#[derive(Clone, Debug)]
pub struct Variant<T, S> {
    /// The relation (the kind of transform), for the counts.
    pub relation: &'static str,
    /// What exactly was done.
    pub label: String,
    /// The transformed input.
    pub input: T,
    /// The similarity applied (identity for combinatorial transforms).
    pub sim: S,
    /// The renaming applied.
    pub rename: Rename,
}

/// A planar variant: parts (validated by the caller).
pub type Variant2 = Variant<Vec<PartInput>, Sim2>;

fn v2(relation: &'static str, label: String, parts: Vec<PartInput>, sim: Sim2) -> Variant2 {
    Variant {
        relation,
        label,
        input: parts,
        sim,
        rename: Rename::default(),
    }
}

/// Cuts the first convex cell of `cells` that a random chord cuts into two.
fn chord_cut(cells: &[Vec<[Q; 2]>], rng: &mut SplitMix64) -> Vec<Vec<[Q; 2]>> {
    let mut out = cells.to_vec();
    for (k, c) in cells.iter().enumerate() {
        if !is_convex_ccw(c) {
            continue;
        }
        for _ in 0..8 {
            let n = c.len();
            let (i, j) = (rng.index(n), rng.index(n));
            let s = qf(rng.below(4) as i64, 4);
            let t = qf(rng.below(5) as i64, 5);
            if let Some([a, b]) = cut_convex(c, i, &s, j, &t) {
                out.splice(k..=k, [a, b]);
                return out;
            }
        }
    }
    out
}

/// Every exact transform of a planar assembly whose parts have the convex `cells` (which
/// tile each part exactly), each once with random parameters drawn from `rng`.
pub fn variants2(
    parts: &[PartInput],
    cells: &[Vec<Vec<[Q; 2]>>],
    rng: &mut SplitMix64,
) -> Vec<Variant2> {
    let mut out = Vec::new();
    let id = Sim2::identity();
    // rigid motions, scalings, reflections
    let rot = random_rotation2(rng).then(&random_translation2(rng));
    out.push(v2(
        "rotation and translation",
        rot.label.clone(),
        sim_parts2(parts, &rot),
        rot,
    ));
    let (a, b) = random_line(rng);
    let refl = Sim2::reflection(a, b).then(&random_translation2(rng));
    out.push(v2(
        "reflection",
        refl.label.clone(),
        sim_parts2(parts, &refl),
        refl,
    ));
    let sc = Sim2::scaling(random_scale(rng)).then(&random_translation2(rng));
    out.push(v2("scaling", sc.label.clone(), sim_parts2(parts, &sc), sc));
    let (a, b) = random_line(rng);
    let all = random_rotation2(rng)
        .then(&Sim2::reflection(a, b))
        .then(&Sim2::scaling(random_scale(rng)))
        .then(&random_translation2(rng));
    out.push(v2(
        "similarity",
        all.label.clone(),
        sim_parts2(parts, &all),
        all,
    ));
    // names and orders
    let names: Vec<String> = parts.iter().map(|p| p.name.clone()).collect();
    let ren = fresh_names(&names, rng);
    out.push(Variant {
        relation: "renaming parts",
        label: "parts renamed".into(),
        input: rename2(parts, |_, n| ren.of(n)),
        sim: id.clone(),
        rename: ren,
    });
    let order = shuffled(parts.len(), rng);
    out.push(v2(
        "reordering parts",
        format!("parts in the order {order:?}"),
        permute(parts, &order),
        id.clone(),
    ));
    if parts.iter().any(|p| p.polygons.len() > 1) {
        let mut p2 = parts.to_vec();
        for p in &mut p2 {
            let o = shuffled(p.polygons.len(), rng);
            p.polygons = permute(&p.polygons, &o);
        }
        out.push(v2(
            "reordering polygons",
            "polygons of each part shuffled".into(),
            p2,
            id.clone(),
        ));
    }
    // vertex lists
    let shifts: Vec<Vec<usize>> = parts
        .iter()
        .map(|p| {
            p.polygons
                .iter()
                .map(|r| 1 + rng.index(r.len() - 1))
                .collect()
        })
        .collect();
    out.push(v2(
        "rotating vertex lists",
        format!("each ring started at another vertex (shifts {shifts:?})"),
        map_rings2(parts, |i, k, r| rotate_ring(r, shifts[i][k])),
        id.clone(),
    ));
    out.push(v2(
        "reversing vertex lists",
        "every ring clockwise".into(),
        reverse_rings2(parts),
        id.clone(),
    ));
    let mut inserted = Vec::new();
    let coll = map_rings2(parts, |_, _, r| {
        let mut r = r.to_vec();
        for _ in 0..1 + rng.index(2) {
            let e = rng.index(r.len());
            let t = if rng.chance(1, 2) {
                qf(1, 2)
            } else {
                qf(1 + rng.below(6) as i64, 7)
            };
            inserted.push((e, rat_text(&t)));
            r = insert_on_edge(&r, e, &t);
        }
        r
    });
    out.push(v2(
        "inserting collinear vertices",
        format!("points inserted on edges (edge, parameter) {inserted:?}"),
        coll,
        id.clone(),
    ));
    // touching pieces of one part
    let pieces: Vec<PartInput> = parts
        .iter()
        .zip(cells)
        .map(|(p, c)| PartInput {
            name: p.name.clone(),
            polygons: c.clone(),
        })
        .collect();
    out.push(v2(
        "splitting into convex pieces",
        "every part given by its convex cells".into(),
        pieces,
        id.clone(),
    ));
    let cut: Vec<PartInput> = parts
        .iter()
        .zip(cells)
        .map(|(p, c)| PartInput {
            name: p.name.clone(),
            polygons: chord_cut(c, rng),
        })
        .collect();
    out.push(v2(
        "cutting along a chord",
        "convex cells, one per part cut along a chord".into(),
        cut,
        id,
    ));
    out
}

/// At most `keep` of the variants, chosen by `rng` (all with `APART_METAMORPHIC_HEAVY`): for
/// the inputs that cost a good part of a second per variant.
pub fn thin<T>(mut variants: Vec<T>, keep: usize, rng: &mut SplitMix64) -> Vec<T> {
    if super::heavy() || variants.len() <= keep {
        return variants;
    }
    rng.shuffle(&mut variants);
    variants.truncate(keep);
    variants
}

/// Validates the parts of a variant.
pub fn assemble2(parts: &[PartInput]) -> Result<Assembly2, String> {
    Assembly2::new(Some("variant".into()), parts.to_vec()).map_err(|e| e.to_string())
}

// ---------------------------------------------------------------------------------------
// space

/// A random rotation of an integer quaternion with entries in `−3..=3` (not the identity).
pub fn random_rotation3(rng: &mut SplitMix64) -> Sim3 {
    loop {
        let qu: [i64; 4] = std::array::from_fn(|_| rng.below(7) as i64 - 3);
        if qu[1..].iter().any(|&x| x != 0) {
            return Sim3::quaternion(qu);
        }
    }
}

fn random_translation3(rng: &mut SplitMix64) -> Sim3 {
    Sim3::translation([
        random_fraction(rng),
        random_fraction(rng),
        random_fraction(rng),
    ])
}

fn random_normal3(rng: &mut SplitMix64) -> [i64; 3] {
    loop {
        let n: [i64; 3] = std::array::from_fn(|_| rng.below(5) as i64 - 2);
        if n.iter().any(|&x| x != 0) {
            return n;
        }
    }
}

/// A polyhedral variant: the assembly as the readers built it, or why they refused it.
pub type Variant3 = Variant<Result<Assembly3, String>, Sim3>;

fn v3(
    relation: &'static str,
    label: String,
    asm: Result<Assembly3, String>,
    sim: Sim3,
) -> Variant3 {
    Variant {
        relation,
        label,
        input: asm,
        sim,
        rename: Rename::default(),
    }
}

/// Validates polyhedral parts.
pub fn assemble3(parts: Vec<PartInput3>) -> Result<Assembly3, String> {
    Assembly3::new(Some("variant".into()), parts).map_err(|e| e.to_string())
}

/// The piece's vertex list rotated by `k` (declared faces re-indexed).
fn rotate_piece(p: &PieceInput, k: usize) -> PieceInput {
    let n = p.vertices.len();
    PieceInput {
        name: p.name.clone(),
        vertices: rotate_ring(&p.vertices, k),
        faces: p
            .faces
            .iter()
            .map(|f| f.iter().map(|&i| (i + n - k % n) % n).collect())
            .collect(),
    }
}

/// Every part's pieces with one of them cut by a random plane into two convex pieces.
fn cut_parts(parts: &[PartInput3], rng: &mut SplitMix64) -> (Vec<PartInput3>, Vec<String>) {
    let mut done = Vec::new();
    let out = map_pieces3(parts, |_, k, piece| {
        if k == 0 {
            for _ in 0..6 {
                let h = random_normal3(rng);
                let lambda = qf(1 + rng.below(4) as i64, 5);
                if let Some([a, b]) = cut_piece(piece, h, &lambda) {
                    done.push(format!("{} by {h:?} at {}", piece.name, rat_text(&lambda)));
                    return vec![a, b];
                }
            }
        }
        vec![piece.clone()]
    });
    (out, done)
}

/// Every exact transform of a polyhedral assembly.
pub fn variants3(parts: &[PartInput3], rng: &mut SplitMix64) -> Vec<Variant3> {
    let mut out = Vec::new();
    let id = Sim3::identity();
    let rot = random_rotation3(rng).then(&random_translation3(rng));
    out.push(v3(
        "rotation and translation",
        rot.label.clone(),
        assemble3(sim_parts3(parts, &rot)),
        rot,
    ));
    let refl = Sim3::reflection(random_normal3(rng)).then(&random_translation3(rng));
    out.push(v3(
        "reflection",
        refl.label.clone(),
        assemble3(sim_parts3(parts, &refl)),
        refl,
    ));
    let sc = Sim3::scaling(random_scale(rng)).then(&random_translation3(rng));
    out.push(v3(
        "scaling",
        sc.label.clone(),
        assemble3(sim_parts3(parts, &sc)),
        sc,
    ));
    let all = random_rotation3(rng)
        .then(&Sim3::reflection(random_normal3(rng)))
        .then(&Sim3::scaling(random_scale(rng)))
        .then(&random_translation3(rng));
    out.push(v3(
        "similarity",
        all.label.clone(),
        assemble3(sim_parts3(parts, &all)),
        all,
    ));
    let names: Vec<String> = parts.iter().map(|p| p.name.clone()).collect();
    let ren = fresh_names(&names, rng);
    out.push(Variant {
        relation: "renaming parts",
        label: "parts renamed".into(),
        input: assemble3(rename3(parts, |_, n| ren.of(n))),
        sim: id.clone(),
        rename: ren,
    });
    let order = shuffled(parts.len(), rng);
    out.push(v3(
        "reordering parts",
        format!("parts in the order {order:?}"),
        assemble3(permute(parts, &order)),
        id.clone(),
    ));
    let mut p2 = parts.to_vec();
    for p in &mut p2 {
        let o = shuffled(p.pieces.len(), rng);
        p.pieces = permute(&p.pieces, &o);
        for piece in &mut p.pieces {
            let k = rng.index(piece.vertices.len());
            *piece = rotate_piece(piece, k);
        }
    }
    out.push(v3(
        "reordering pieces and vertices",
        "pieces shuffled, vertex lists rotated".into(),
        assemble3(p2),
        id.clone(),
    ));
    let (cut, what) = cut_parts(parts, rng);
    out.push(v3(
        "cutting a piece by a plane",
        format!("cut {what:?}"),
        assemble3(cut.clone()),
        id.clone(),
    ));
    out.push(v3(
        "OBJ round trip",
        "written as OBJ, read back".into(),
        apart::io::read_obj(&obj3(parts)).map_err(|e| e.to_string()),
        id.clone(),
    ));
    out.push(v3(
        "splitting an OBJ piece",
        format!("cut {what:?}, written as OBJ, read back"),
        apart::io::read_obj(&obj3(&cut)).map_err(|e| e.to_string()),
        id.clone(),
    ));
    out.push(v3(
        "JSON round trip",
        "written as JSON, read back".into(),
        apart::io::assembly3_from_json(&json3("round trip", parts)).map_err(|e| e.to_string()),
        id,
    ));
    out
}

// ---------------------------------------------------------------------------------------
// contact models

/// A contact-model variant.
pub type VariantC = Variant<ContactModel, Sim2OrSim3>;

fn vc(relation: &'static str, label: String, m: ContactModel, sim: Sim2OrSim3) -> VariantC {
    Variant {
        relation,
        label,
        input: m,
        sim,
        rename: Rename::default(),
    }
}

/// Every exact transform of a contact model.
pub fn variants_model(m: &ContactModel, rng: &mut SplitMix64) -> Vec<VariantC> {
    let mut out = Vec::new();
    let two = m.dimension == 2;
    let id = if two {
        Sim2OrSim3::Two(Sim2::identity())
    } else {
        Sim2OrSim3::Three(Sim3::identity())
    };
    let sims: Vec<(&'static str, Sim2OrSim3)> = if two {
        let (a, b) = random_line(rng);
        let (c, d) = random_line(rng);
        vec![
            (
                "rotation and translation",
                Sim2OrSim3::Two(random_rotation2(rng).then(&random_translation2(rng))),
            ),
            (
                "reflection",
                Sim2OrSim3::Two(Sim2::reflection(a, b).then(&random_translation2(rng))),
            ),
            (
                "scaling",
                Sim2OrSim3::Two(Sim2::scaling(random_scale(rng)).then(&random_translation2(rng))),
            ),
            (
                "similarity",
                Sim2OrSim3::Two(
                    random_rotation2(rng)
                        .then(&Sim2::reflection(c, d))
                        .then(&Sim2::scaling(random_scale(rng)))
                        .then(&random_translation2(rng)),
                ),
            ),
        ]
    } else {
        vec![
            (
                "rotation and translation",
                Sim2OrSim3::Three(random_rotation3(rng).then(&random_translation3(rng))),
            ),
            (
                "reflection",
                Sim2OrSim3::Three(
                    Sim3::reflection(random_normal3(rng)).then(&random_translation3(rng)),
                ),
            ),
            (
                "scaling",
                Sim2OrSim3::Three(Sim3::scaling(random_scale(rng)).then(&random_translation3(rng))),
            ),
            (
                "similarity",
                Sim2OrSim3::Three(
                    random_rotation3(rng)
                        .then(&Sim3::reflection(random_normal3(rng)))
                        .then(&Sim3::scaling(random_scale(rng)))
                        .then(&random_translation3(rng)),
                ),
            ),
        ]
    };
    for (rel, s) in sims {
        out.push(vc(rel, s.label().to_string(), sim_model(m, &s), s));
    }
    let ren = fresh_names(&m.parts, rng);
    let renamed = permute_model_parts(m, &(0..m.parts.len()).collect::<Vec<_>>(), |_, n| ren.of(n));
    out.push(Variant {
        relation: "renaming parts",
        label: "parts renamed".into(),
        input: renamed,
        sim: id.clone(),
        rename: ren,
    });
    let order = shuffled(m.parts.len(), rng);
    out.push(vc(
        "reordering parts",
        format!("parts in the order {order:?}"),
        permute_model_parts(m, &order, |_, n| n.to_string()),
        id.clone(),
    ));
    let corder = shuffled(m.contacts.len(), rng);
    out.push(vc(
        "reordering contacts",
        format!("contacts in the order {corder:?}"),
        rebuild(m, m.parts.clone(), permute(&m.contacts, &corder)),
        id.clone(),
    ));
    let alts: Vec<Contact> = m
        .contacts
        .iter()
        .map(|c| match c {
            Contact::AnyOf(a) => Contact::AnyOf(permute(a, &shuffled(a.len(), rng))),
            other => other.clone(),
        })
        .collect();
    out.push(vc(
        "reordering alternatives",
        "any_of alternatives shuffled".into(),
        rebuild(m, m.parts.clone(), alts),
        id.clone(),
    ));
    let swapped: Vec<Contact> = m
        .contacts
        .iter()
        .map(|c| {
            if rng.chance(1, 2) {
                swap_contact(c)
            } else {
                c.clone()
            }
        })
        .collect();
    out.push(vc(
        "swapping the parts of a contact",
        "random contacts with their parts swapped and normals negated".into(),
        rebuild(m, m.parts.clone(), swapped),
        id.clone(),
    ));
    let rotated: Vec<Contact> = m
        .contacts
        .iter()
        .map(|c| {
            let k = rng.index(4);
            let rev = rng.chance(1, 2);
            map_regions(c, &mut |p| {
                let mut r = rotate_ring(p, k % p.len());
                if rev {
                    r.reverse();
                }
                r
            })
        })
        .collect();
    out.push(vc(
        "rotating and reversing region points",
        "contact regions started elsewhere, some reversed".into(),
        rebuild(m, m.parts.clone(), rotated),
        id.clone(),
    ));
    let refined: Vec<Contact> = m
        .contacts
        .iter()
        .map(|c| map_regions(c, &mut |p| refine_region(p)))
        .collect();
    out.push(vc(
        "inserting region points",
        "midpoints of contact-region edges inserted".into(),
        rebuild(m, m.parts.clone(), refined),
        id.clone(),
    ));
    let split: Vec<Contact> = m
        .contacts
        .iter()
        .flat_map(|c| split_region(c, rng.index(4)))
        .collect();
    out.push(vc(
        "splitting a region contact",
        "region contacts split into two covering their points".into(),
        rebuild(m, m.parts.clone(), split),
        id.clone(),
    ));
    let mut dup = m.contacts.clone();
    if !dup.is_empty() {
        let k = rng.index(dup.len());
        dup.insert(rng.index(dup.len() + 1), m.contacts[k].clone());
    }
    out.push(vc(
        "duplicating a contact",
        "one contact listed twice".into(),
        rebuild(m, m.parts.clone(), dup),
        id.clone(),
    ));
    let back =
        contact_model_from_json(&contact_model_to_json(m)).expect("the writer's JSON reads back");
    out.push(vc(
        "JSON round trip",
        "written as JSON, read back".into(),
        back,
        id,
    ));
    out
}
