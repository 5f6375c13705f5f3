//! A canonical form of a solid in its frame, for deciding equality.
//!
//! Because the (augmented) SDR depends only on the solid, not on how it was
//! built (thesis section 4.2), two solids in one frame are equal exactly when
//! their canonical ASDRs are equal. Colours are numbered by the exact
//! lexicographic order of the vertices they stand for, faces are sorted by
//! their planes and boundary loops, and each loop starts at its smallest
//! colour. The builder has already merged coplanar faces and dropped
//! vertices inside straight edges, so the triangulation of a face, the order
//! of vertices and faces and the file format all disappear.

use steinitz_solid::Solid;

/// The canonical form: a text equal for two solids exactly when they bound
/// the same point set with the same faces, in the same frame.
pub fn canonical_form(solid: &Solid) -> String {
    let vs = solid.vertices();
    let mut order: Vec<usize> = (0..vs.len()).collect();
    order.sort_by(|&a, &b| vs[a].cmp_lex(&vs[b]));
    // copies of one point (where a repair split touching parts) are told
    // apart by the planes of their faces, which differ from copy to copy
    let planes_at = |v: usize| -> Vec<String> {
        let mut p: Vec<String> = solid
            .face_cycle(v)
            .iter()
            .map(|&f| format!("{:?}", solid.faces()[f].plane.coefficients()))
            .collect();
        p.sort();
        p
    };
    for run in order.chunk_by_mut(|&a, &b| vs[a] == vs[b]) {
        if run.len() > 1 {
            run.sort_by_cached_key(|&v| planes_at(v));
        }
    }
    let mut rank = vec![0; vs.len()];
    for (r, &v) in order.iter().enumerate() {
        rank[v] = r;
    }
    let rotate = |l: &[usize]| -> Vec<usize> {
        let m: Vec<usize> = l.iter().map(|&v| rank[v]).collect();
        let s = (0..m.len()).min_by_key(|&i| m[i]).unwrap_or(0);
        (0..m.len()).map(|i| m[(s + i) % m.len()]).collect()
    };
    let mut faces: Vec<String> = solid
        .faces()
        .iter()
        .map(|f| {
            let c = f.plane.coefficients();
            let mut holes: Vec<Vec<usize>> = f.loops[1..].iter().map(|l| rotate(l)).collect();
            holes.sort();
            let mut s = format!(
                "{} {} {} {}:{:?}",
                c[0],
                c[1],
                c[2],
                c[3],
                rotate(&f.loops[0])
            );
            for h in holes {
                s.push_str(&format!("/{h:?}"));
            }
            s
        })
        .collect();
    faces.sort();
    let mut out = String::new();
    for &v in &order {
        out.push_str(&vs[v].to_string());
        out.push(';');
    }
    out.push('|');
    out.push_str(&faces.join(";"));
    out
}

/// A short fingerprint of [`canonical_form`] for display (64-bit FNV-1a, hex).
pub fn fingerprint(form: &str) -> String {
    let mut h: u64 = 0xcbf2_9ce4_8422_2325;
    for b in form.bytes() {
        h ^= b as u64;
        h = h.wrapping_mul(0x0100_0000_01b3);
    }
    format!("{h:016x}")
}
