//! The engine: a 40-part assembly of boxes ([`engine`], `fixtures/contact/models/engine40_boxes.json`)
//! and a 40-part contact model with round parts written as contacts ([`engine_model`],
//! `fixtures/contact/models/engine40.json`); both fixtures are checked byte for byte against
//! these generators (`tests/infinitesimal/models.rs`).

use super::contacts::{box_piece, box_with_holes, part, qv};
use crate::contact::model::Vector;
use crate::contact::{Contact, ContactModel};
use crate::geom3::PartInput3;
use num_rational::BigRational;

/// An engine-like assembly of 40 parts made of boxes, with face-face contacts only (every
/// contact region is a rectangle: four coplanar points).
///
/// From the bottom: an oil pan held by four bolts (shanks through holes in the pan into the
/// crankcase floor, heads below the pan); the crankcase, a box with a tunnel along `x`
/// holding the crankshaft, with a pulley on each end of the shaft; the cylinder block with
/// four bores and their pistons (resting on the crankcase, sliding in the bores); the head
/// gasket and the cylinder head; six head bolts through head and gasket into blind holes in
/// the block (heads on top of the head); four spark plugs in holes of the head, three under
/// the valve cover; the valve cover with two bolts; intake and exhaust manifolds, a timing
/// cover and a thermostat housing on the head; a starter, an oil filter, an engine mount, an
/// alternator, two brackets and a dipstick on the sides. Coordinates are small integers.
pub fn engine() -> Vec<PartInput3> {
    let mut parts = Vec::new();
    let pan_bolts = [(1, 1), (14, 1), (1, 6), (14, 6)];
    let head_bolts = [(0, 1), (7, 1), (15, 1), (0, 6), (7, 6), (15, 6)];
    let cover_bolts = [(4, 4), (11, 4)];
    let plugs = [(1, 3), (6, 3), (9, 3), (14, 3)];
    let hole = |(x, y): (i64, i64)| [x, y, x + 1, y + 1];
    let one = |name: &str, lo: [i64; 3], hi: [i64; 3]| part(name, vec![box_piece(name, lo, hi)]);
    // crankcase: z 0..4, a tunnel (y 3..5, z 1..3) along x, pan bolt holes in its floor
    let floor_holes: Vec<[i64; 4]> = pan_bolts.iter().map(|&b| hole(b)).collect();
    let mut crankcase = box_with_holes("floor", [0, 0, 0], [16, 8, 1], &floor_holes);
    crankcase.push(box_piece("wall-", [0, 0, 1], [16, 3, 3]));
    crankcase.push(box_piece("wall+", [0, 5, 1], [16, 8, 3]));
    crankcase.push(box_piece("roof", [0, 0, 3], [16, 8, 4]));
    parts.push(part("crankcase", crankcase));
    parts.push(one("crankshaft", [-1, 3, 1], [17, 5, 3]));
    parts.push(one("pulley_front", [-2, 2, 0], [-1, 6, 3]));
    parts.push(one("pulley_rear", [17, 2, 0], [18, 6, 3]));
    parts.push(part(
        "oil_pan",
        box_with_holes("pan", [0, 0, -1], [16, 8, 0], &floor_holes),
    ));
    for (k, &(x, y)) in pan_bolts.iter().enumerate() {
        parts.push(part(
            &format!("pan_bolt{k}"),
            vec![
                box_piece("shank", [x, y, -1], [x + 1, y + 1, 1]),
                box_piece("head", [x - 1, y - 1, -2], [x + 2, y + 2, -1]),
            ],
        ));
    }
    // cylinder block: z 4..10, four bores; blind head bolt holes in its upper half z 7..10
    let bores: Vec<[i64; 4]> = (0..4).map(|k| [1 + 4 * k, 3, 3 + 4 * k, 5]).collect();
    let bolt_holes: Vec<[i64; 4]> = head_bolts.iter().map(|&b| hole(b)).collect();
    let mut upper_holes = bores.clone();
    upper_holes.extend(bolt_holes.iter().copied());
    let mut block = box_with_holes("lower", [0, 0, 4], [16, 8, 7], &bores);
    block.extend(box_with_holes(
        "upper",
        [0, 0, 7],
        [16, 8, 10],
        &upper_holes,
    ));
    parts.push(part("block", block));
    for (k, b) in bores.iter().enumerate() {
        parts.push(one(&format!("piston{k}"), [b[0], b[1], 4], [b[2], b[3], 7]));
    }
    parts.push(part(
        "gasket",
        box_with_holes("gasket", [0, 0, 10], [16, 8, 11], &bolt_holes),
    ));
    let mut head_holes = bolt_holes.clone();
    head_holes.extend(plugs.iter().map(|&b| hole(b)));
    head_holes.extend(cover_bolts.iter().map(|&b| hole(b)));
    parts.push(part(
        "head",
        box_with_holes("head", [0, 0, 11], [16, 8, 14], &head_holes),
    ));
    // a bolt: its shank from height `z0` up to its head, the top layer below `z1`
    let bolt = |name: String, (x, y): (i64, i64), z0: i64, z1: i64| {
        part(
            &name,
            vec![
                box_piece("shank", [x, y, z0], [x + 1, y + 1, z1 - 1]),
                box_piece("head", [x - 1, y, z1 - 1], [x + 2, y + 1, z1]),
            ],
        )
    };
    for (k, &b) in head_bolts.iter().enumerate() {
        parts.push(bolt(format!("head_bolt{k}"), b, 7, 15));
    }
    for (k, &(x, y)) in plugs.iter().enumerate() {
        parts.push(one(&format!("plug{k}"), [x, y, 12], [x + 1, y + 1, 14]));
    }
    let cover_holes: Vec<[i64; 4]> = cover_bolts.iter().map(|&b| hole(b)).collect();
    parts.push(part(
        "valve_cover",
        box_with_holes("cover", [3, 3, 14], [13, 6, 15], &cover_holes),
    ));
    for (k, &b) in cover_bolts.iter().enumerate() {
        parts.push(bolt(format!("cover_bolt{k}"), b, 12, 16));
    }
    parts.push(one("intake", [2, 8, 12], [14, 10, 14]));
    parts.push(one("exhaust", [2, -2, 12], [14, 0, 14]));
    parts.push(one("timing_cover", [-1, 0, 12], [0, 8, 14]));
    parts.push(one("thermostat", [14, 3, 14], [16, 6, 15]));
    parts.push(one("starter", [3, 8, 1], [7, 10, 3]));
    parts.push(one("oil_filter", [9, 8, 1], [11, 10, 3]));
    parts.push(one("mount", [5, -1, 1], [8, 0, 3]));
    parts.push(one("alternator", [9, -2, 5], [13, 0, 8]));
    parts.push(one("bracket_front", [-1, 0, 5], [0, 8, 9]));
    parts.push(one("bracket_rear", [16, 0, 5], [17, 8, 9]));
    parts.push(one("dipstick", [12, 8, 3], [13, 9, 9]));
    parts
}

fn rv(v: [i64; 3]) -> Vector {
    qv(&v)
}

fn square(corners: [[i64; 3]; 4]) -> Vec<Vector> {
    corners.iter().map(|&c| rv(c)).collect()
}

/// An engine as a contact model of 40 parts: twelve housings and covers made of boxes, whose
/// face-face contacts are computed from their geometry (exact, simplified: rectangles of four
/// coplanar points), and, written as contacts, the round parts: the crankshaft and the
/// camshaft turning in their bearings (cylinders with thrust faces), four pistons in their
/// bores (cylinders) pinned to the crank (cylinders about offset crank-pin axes: the
/// mechanism is locked), fourteen threaded fasteners (a cylinder with each part they pass
/// through, a thread in the part they screw into, the head resting on the last part), a
/// flywheel on the crankshaft's end held by its bolt and located by a round key, four spark
/// plugs screwed into the head under the valve cover, an oil filter screwed onto the
/// crankcase, and a dipstick sliding in its tube.
///
/// Threads make the unions of fasteners blocked (two screws about different axes have no
/// common twist), as in a real engine, so the locally free subassemblies are few: each
/// fastener alone, each single-bolted accessory spinning about its bolt or leaving with it,
/// the key, the dipstick and the oil filter.
pub fn engine_model() -> ContactModel {
    let boxes: [(&str, [i64; 3], [i64; 3]); 13] = [
        ("crankcase", [0, 0, 0], [16, 8, 4]),
        ("oil_pan", [0, 0, -1], [16, 8, 0]),
        ("block", [0, 0, 4], [16, 8, 10]),
        ("gasket", [0, 0, 10], [16, 8, 11]),
        ("head", [0, 0, 11], [16, 8, 14]),
        ("valve_cover", [2, 2, 14], [14, 6, 15]),
        ("intake", [2, 8, 12], [14, 10, 14]),
        ("exhaust", [2, -2, 12], [14, 0, 14]),
        ("timing_cover", [-1, 0, 5], [0, 8, 9]),
        ("water_pump", [-3, 2, 6], [-1, 6, 8]),
        ("alternator", [9, -2, 5], [13, 0, 8]),
        ("starter", [3, 8, 1], [7, 10, 3]),
        ("oil_filter", [9, 8, 1], [11, 10, 3]),
    ];
    let geometry: Vec<PartInput3> = boxes
        .iter()
        .map(|&(n, lo, hi)| part(n, vec![box_piece(n, lo, hi)]))
        .collect();
    let asm = crate::geom3::Assembly3::new(None, geometry).expect("the housings do not overlap");
    let housing = crate::contact::simplify(
        &crate::contact::polyhedral_contacts(&asm).expect("contacts of a valid assembly"),
    );
    let mut names: Vec<String> = housing.parts.clone();
    let mut contacts = housing.contacts;
    let id = |names: &mut Vec<String>, n: &str| -> usize {
        if let Some(i) = names.iter().position(|x| x == n) {
            return i;
        }
        names.push(n.to_string());
        names.len() - 1
    };
    let x = [1, 0, 0];
    let y = [0, 1, 0];
    let z = [0, 0, 1];
    let pitch = || BigRational::new((-1).into(), 8.into());
    let cyl = |a: usize, b: usize, p: [i64; 3], ax: [i64; 3]| Contact::Cylinder {
        parts: [a, b],
        point: rv(p),
        axis: Some(rv(ax)),
    };
    let thread = |a: usize, b: usize, p: [i64; 3], ax: [i64; 3]| Contact::Thread {
        parts: [a, b],
        point: rv(p),
        axis: rv(ax),
        pitch: pitch(),
    };
    let face = |a: usize, b: usize, c: [[i64; 3]; 4], n: [i64; 3]| Contact::Polygon {
        parts: [a, b],
        points: square(c),
        normal: rv(n),
    };
    let g = |names: &Vec<String>, n: &str| names.iter().position(|x| x == n).expect("a housing");
    let (crankcase, pan, block, gasket, head) = (
        g(&names, "crankcase"),
        g(&names, "oil_pan"),
        g(&names, "block"),
        g(&names, "gasket"),
        g(&names, "head"),
    );
    let (cover, intake, exhaust, timing, pump, alternator, starter, filter) = (
        g(&names, "valve_cover"),
        g(&names, "intake"),
        g(&names, "exhaust"),
        g(&names, "timing_cover"),
        g(&names, "water_pump"),
        g(&names, "alternator"),
        g(&names, "starter"),
        g(&names, "oil_filter"),
    );
    // the crankshaft and the camshaft: a bearing at height `axis` and a thrust face spanning
    // heights `faces` at both ends
    let shaft =
        |contacts: &mut Vec<Contact>, s: usize, housing: usize, axis: i64, [z0, z1]: [i64; 2]| {
            contacts.push(cyl(s, housing, [0, 4, axis], x));
            for (end, normal) in [(0, [-1, 0, 0]), (16, x)] {
                contacts.push(face(
                    s,
                    housing,
                    [[end, 3, z0], [end, 5, z0], [end, 5, z1], [end, 3, z1]],
                    normal,
                ));
            }
        };
    let crank = id(&mut names, "crankshaft");
    shaft(&mut contacts, crank, crankcase, 2, [1, 3]);
    let cam = id(&mut names, "camshaft");
    shaft(&mut contacts, cam, head, 13, [12, 13]);
    // pistons in their bores, pinned to crank pins (offset axes, two up and two down)
    for k in 0..4i64 {
        let p = id(&mut names, &format!("piston{k}"));
        contacts.push(cyl(p, block, [2 + 4 * k, 4, 4], z));
        let pin = if k == 0 || k == 3 { 3 } else { 1 };
        contacts.push(cyl(p, crank, [0, 4, pin], x));
    }
    // a fastener: a cylinder with every part it passes through, a thread in the last, its head
    // resting on the first (outward normal `n`)
    let bolt = |names: &mut Vec<String>,
                contacts: &mut Vec<Contact>,
                name: &str,
                through: &[usize],
                into: usize,
                p: [i64; 3],
                ax: [i64; 3],
                head_face: [[i64; 3]; 4],
                n: [i64; 3]| {
        let b = id(names, name);
        for &t in through {
            contacts.push(cyl(b, t, p, ax));
        }
        contacts.push(thread(b, into, p, ax));
        contacts.push(face(b, through[0], head_face, n));
        b
    };
    let down = [0, 0, -1];
    // the head face of a fastener: the square of half-width 1 about its axis, in the plane
    // `axis coordinate = plane`, corners counter-clockwise in the other two coordinates
    let head_face = |p: [i64; 3], axis: usize, plane: i64| -> [[i64; 3]; 4] {
        let (u, v) = match axis {
            0 => (1, 2),
            1 => (0, 2),
            _ => (0, 1),
        };
        [(-1, -1), (1, -1), (1, 1), (-1, 1)].map(|(du, dv)| {
            let mut c = p;
            c[axis] = plane;
            c[u] += du;
            c[v] += dv;
            c
        })
    };
    // (name, parts it passes through, part it screws into, a point of its axis, the axis
    // (0, 1, 2: x, y, z), the plane of its head face, the sign of that face's outward normal)
    let mut fasteners: Vec<(String, Vec<usize>, usize, [i64; 3], usize, i64, i64)> = Vec::new();
    for (k, (bx, by)) in [(1, 1), (15, 1), (1, 7), (15, 7)].into_iter().enumerate() {
        fasteners.push((
            format!("head_bolt{k}"),
            vec![head, gasket],
            block,
            [bx, by, 0],
            2,
            14,
            1,
        ));
    }
    for (k, bx) in [4, 12].into_iter().enumerate() {
        fasteners.push((
            format!("cover_bolt{k}"),
            vec![cover],
            head,
            [bx, 4, 0],
            2,
            15,
            1,
        ));
    }
    for (k, bx) in [2, 14].into_iter().enumerate() {
        fasteners.push((
            format!("pan_bolt{k}"),
            vec![pan],
            crankcase,
            [bx, 4, 0],
            2,
            -1,
            -1,
        ));
    }
    fasteners.extend([
        (
            "intake_bolt".into(),
            vec![intake],
            head,
            [8, 0, 13],
            1,
            10,
            1,
        ),
        (
            "exhaust_bolt".into(),
            vec![exhaust],
            head,
            [6, 0, 13],
            1,
            -2,
            -1,
        ),
        (
            "pump_bolt".into(),
            vec![pump, timing],
            block,
            [0, 4, 7],
            0,
            -3,
            -1,
        ),
        (
            "alternator_bolt".into(),
            vec![alternator],
            block,
            [11, 0, 6],
            1,
            -2,
            -1,
        ),
        (
            "starter_bolt".into(),
            vec![starter],
            crankcase,
            [5, 0, 2],
            1,
            10,
            1,
        ),
    ]);
    for (name, through, into, p, axis, plane, sign) in &fasteners {
        let (mut ax, mut n) = ([0; 3], [0; 3]);
        ax[*axis] = 1;
        n[*axis] = *sign;
        let square = head_face(*p, *axis, *plane);
        bolt(
            &mut names,
            &mut contacts,
            name,
            through,
            *into,
            *p,
            ax,
            square,
            n,
        );
    }
    // the flywheel on the crankshaft's end: centred by a cylinder, against the end face,
    // held by a bolt on the axis, located by a round key on an offset axis
    let fly = id(&mut names, "flywheel");
    contacts.push(cyl(fly, crank, [0, 4, 2], x));
    contacts.push(face(
        fly,
        crank,
        [[17, 3, 1], [17, 5, 1], [17, 5, 3], [17, 3, 3]],
        x,
    ));
    bolt(
        &mut names,
        &mut contacts,
        "flywheel_bolt",
        &[fly],
        crank,
        [0, 4, 2],
        x,
        head_face([0, 4, 2], 0, 18),
        x,
    );
    let key = id(&mut names, "flywheel_key");
    contacts.push(cyl(key, crank, [0, 4, 3], x));
    contacts.push(cyl(key, fly, [0, 4, 3], x));
    contacts.push(Contact::Point {
        parts: [key, crank],
        point: rv([16, 4, 3]),
        normal: rv(x),
    });
    contacts.push(Contact::Point {
        parts: [key, fly],
        point: rv([18, 4, 3]),
        normal: rv([-1, 0, 0]),
    });
    // spark plugs screwed into the head, seated on it, under the valve cover
    for k in 0..4i64 {
        let p = id(&mut names, &format!("plug{k}"));
        let cx = 3 + 3 * k;
        contacts.push(thread(p, head, [cx, 4, 0], z));
        contacts.push(face(p, head, head_face([cx, 4, 0], 2, 13), z));
        contacts.push(face(p, cover, head_face([cx, 4, 0], 2, 14), down));
    }
    // the oil filter screws onto the crankcase; the dipstick slides in its tube
    contacts.push(thread(filter, crankcase, [10, 0, 2], y));
    let dip = id(&mut names, "dipstick");
    contacts.push(cyl(dip, block, [12, 7, 0], z));
    contacts.push(Contact::Point {
        parts: [dip, crankcase],
        point: rv([12, 7, 4]),
        normal: rv(z),
    });
    ContactModel::new(
        Some("engine-like assembly, 40 parts".into()),
        3,
        names,
        contacts,
    )
    .expect("the engine's contacts are valid")
}
