//! From a polygon soup to a valid [`Solid`]: weld, plane, orient, merge.

use crate::error::SolidError;
use crate::inside::ray_parity;
use crate::planarize::{planarize, PlanarizeReport};
use crate::solid::{Face, FaceId, Solid, VertexId};
use crate::soup::Soup;
use rayon::prelude::*;
use std::collections::HashMap;
use steinitz_base::parallel::{map_in_order, PAR_MIN};
use steinitz_exact::{orient2d_in_plane, plane_through, side, Plane, Point, Rational, Side, Sign};

/// Choices the builder makes on the way from soup to solid.
#[derive(Clone, Debug)]
pub struct BuildOptions {
    /// Merge adjacent faces that lie exactly in one plane (default true).
    pub merge_coplanar: bool,
    /// Drop vertices that lie on exactly two faces, i.e. inside a straight
    /// edge (default true). Together with merging this makes the solid
    /// depend only on the point set it bounds, not on how it was meshed.
    pub remove_collinear_vertices: bool,
    /// When faces are planar only to rounding, look for a nearby exactly
    /// planar realization before falling back to triangulating them
    /// (default true).
    pub planarize: bool,
}

impl Default for BuildOptions {
    fn default() -> Self {
        BuildOptions {
            merge_coplanar: true,
            remove_collinear_vertices: true,
            planarize: true,
        }
    }
}

/// What the builder did to the soup.
#[derive(Clone, Debug, Default)]
pub struct BuildReport {
    /// Points in the soup.
    pub input_points: usize,
    /// Faces in the soup.
    pub input_faces: usize,
    /// Points merged into an equal earlier point.
    pub welded_points: usize,
    /// Faces whose orientation was reversed to make the surface consistent and outward.
    pub flipped_faces: usize,
    /// Input faces absorbed into a coplanar neighbour.
    pub merged_faces: usize,
    /// Vertices dropped because they were interior to a merged face or lay
    /// inside a straight edge.
    pub removed_vertices: usize,
    /// The nearby exact realization used for faces planar only to rounding.
    pub planarized: Option<PlanarizeReport>,
    /// Input faces that were not planar and were triangulated instead.
    pub triangulated_faces: Vec<usize>,
    /// For each soup point, the solid vertex it became (if it survived).
    pub vertex_map: Vec<Option<VertexId>>,
    /// For each soup face, the solid face it became part of.
    pub face_map: Vec<Vec<FaceId>>,
}

/// A polygon on its way to becoming (part of) a face.
struct Poly {
    verts: Vec<usize>,
    plane: Plane,
    input: usize,
}

/// Builds a valid solid from `soup`, or says exactly why it is not one.
pub fn build_solid(soup: &Soup, opts: &BuildOptions) -> Result<(Solid, BuildReport), SolidError> {
    if soup.faces.is_empty() {
        return Err(SolidError::Empty);
    }
    let mut report = BuildReport {
        input_points: soup.points.len(),
        input_faces: soup.faces.len(),
        ..Default::default()
    };
    let count = soup.points.len();
    for (f, face) in soup.faces.iter().enumerate() {
        if let Some(&v) = face.iter().find(|&&v| v >= count) {
            return Err(SolidError::VertexOutOfRange {
                face: f,
                line: soup.line(f),
                vertex: v,
                count,
            });
        }
    }
    // weld equal points
    let mut ids: HashMap<ByApprox<'_>, usize, BuildApproxHasher> =
        HashMap::with_capacity_and_hasher(count, BuildApproxHasher);
    let mut points: Vec<Point> = Vec::with_capacity(count);
    let mut approx: Vec<[f64; 3]> = Vec::with_capacity(count);
    let mut first_of: Vec<usize> = Vec::with_capacity(count);
    let remap: Vec<usize> = soup
        .points
        .iter()
        .enumerate()
        .map(|(i, p)| {
            *ids.entry(ByApprox(p)).or_insert_with(|| {
                points.push(p.clone());
                approx.push(match &soup.source_positions {
                    Some(s) => s[i],
                    None => p.to_f64(),
                });
                first_of.push(i);
                points.len() - 1
            })
        })
        .collect();
    drop(ids);
    report.welded_points = count - points.len();
    let mut faces: Vec<Vec<usize>> = map_in_order(soup.faces.len(), |f| {
        let mut vs: Vec<usize> = soup.faces[f].iter().map(|&v| remap[v]).collect();
        vs.dedup();
        while vs.len() > 1 && vs.first() == vs.last() {
            vs.pop();
        }
        if vs.len() < 3 {
            return Err(SolidError::ZeroAreaFace {
                face: f,
                line: soup.line(f),
                reason: format!("only {} distinct consecutive vertices", vs.len()),
            });
        }
        Ok(vs)
    })?;
    // planes, with a nearby exact realization when faces are planar only to rounding
    let mut planes = face_planes(&points, &faces, soup)?;
    let nonplanar: Vec<usize> = (0..faces.len()).filter(|&f| planes[f].is_err()).collect();
    if !nonplanar.is_empty() && opts.planarize {
        if let Ok((new_points, pr)) = planarize(&points, &faces, &approx) {
            let candidate = face_planes(&new_points, &faces, soup)?;
            if candidate.iter().all(Result::is_ok) && distinct(&new_points) {
                points = new_points;
                planes = candidate;
                report.planarized = Some(pr);
            }
        }
    }
    let all_planar = planes.iter().all(Result::is_ok);
    let mut polys: Vec<Poly> = if faces.len() >= PAR_MIN && all_planar {
        // one polygon per face, moved on all threads
        let all: Vec<Option<Poly>> = std::mem::take(&mut faces)
            .into_par_iter()
            .zip(std::mem::take(&mut planes))
            .enumerate()
            .map(|(f, (verts, pl))| {
                pl.ok().map(|plane| Poly {
                    verts,
                    plane,
                    input: f,
                })
            })
            .collect();
        // in place (the same allocation); every element is `Some`
        all.into_iter().map_while(|x| x).collect()
    } else {
        Vec::with_capacity(faces.len())
    };
    for (f, (vs, pl)) in faces.into_iter().zip(planes).enumerate() {
        match pl {
            Ok(plane) => polys.push(Poly {
                verts: vs,
                plane,
                input: f,
            }),
            Err(_) => {
                report.triangulated_faces.push(f);
                for k in 1..vs.len() - 1 {
                    let t = vec![vs[0], vs[k], vs[k + 1]];
                    let plane = plane_through(&points[t[0]], &points[t[1]], &points[t[2]])
                        .ok_or_else(|| SolidError::NonPlanarFace {
                            face: f,
                            line: soup.line(f),
                            vertex: first_of[vs[k + 1]],
                        })?;
                    polys.push(Poly {
                        verts: t,
                        plane,
                        input: f,
                    });
                }
            }
        }
    }
    // pair half-edges
    let adjacency = pair_edges(&polys, soup, &first_of)?;
    orient(&mut polys, &adjacency, &points, soup, &mut report)?;
    // merge coplanar neighbours into regions
    let n = polys.len();
    let mut parent: Vec<usize> = (0..n).collect();
    if opts.merge_coplanar {
        for &(he, tw) in &adjacency.pairs {
            let (p, q) = (adjacency.half[he].2, adjacency.half[tw].2);
            if p != q && polys[p].plane == polys[q].plane {
                let (a, b) = (find(&mut parent, p), find(&mut parent, q));
                if a != b {
                    parent[a.max(b)] = a.min(b);
                }
            }
        }
    }
    // regions numbered in the order of their first polygon
    let mut region_of_root = vec![usize::MAX; n];
    let mut region_of: Vec<usize> = vec![0; n];
    let mut region_count = 0;
    for (p, region) in region_of.iter_mut().enumerate() {
        let r = find(&mut parent, p);
        if region_of_root[r] == usize::MAX {
            region_of_root[r] = region_count;
            region_count += 1;
        }
        *region = region_of_root[r];
    }
    report.merged_faces = n - region_count;
    let mut out_faces: Vec<Face>;
    if region_count == n && n >= PAR_MIN {
        // no merges: region p is polygon p alone, whose loop is needed
        // nowhere else (and a single loop is the outer one)
        out_faces = polys
            .par_iter_mut()
            .map(|poly| Face {
                plane: poly.plane.clone(),
                loops: vec![std::mem::take(&mut poly.verts)],
            })
            .collect();
    } else {
        let mut regions: Vec<Vec<usize>> = vec![Vec::new(); region_count];
        for (p, &r) in region_of.iter().enumerate() {
            regions[r].push(p);
        }
        // where each polygon's half-edges start in `adjacency.half`
        let mut base = Vec::with_capacity(polys.len());
        let mut b = 0;
        for p in &polys {
            base.push(b);
            b += p.verts.len();
        }
        out_faces = Vec::with_capacity(regions.len());
        for (ri, members) in regions.iter().enumerate() {
            let plane = polys[members[0]].plane.clone();
            let loops = if members.len() == 1 {
                // a lone polygon's loop is needed nowhere else
                vec![std::mem::take(&mut polys[members[0]].verts)]
            } else {
                trace_region_loops(ri, members, &polys, &base, &adjacency, &region_of, &points)?
            };
            out_faces.push(order_loops(ri, plane, loops, &points)?);
        }
    }
    if polys.len() == soup.faces.len() && n >= PAR_MIN {
        // one polygon per input face: polygon p is face p
        report.face_map = region_of.par_iter().map(|&r| vec![r]).collect();
    } else {
        report.face_map = vec![Vec::new(); soup.faces.len()];
        for (p, poly) in polys.iter().enumerate() {
            let r = region_of[p];
            let m = &mut report.face_map[poly.input];
            if !m.contains(&r) {
                m.push(r);
            }
        }
    }
    if opts.remove_collinear_vertices {
        remove_two_face_vertices(&mut out_faces, points.len())?;
    }
    // compact the vertices that are still used
    let mut new_id = vec![usize::MAX; points.len()];
    let mut kept = Vec::new();
    for face in &out_faces {
        for l in &face.loops {
            for &v in l {
                if new_id[v] == usize::MAX {
                    new_id[v] = 0;
                }
            }
        }
    }
    for (v, id) in new_id.iter_mut().enumerate() {
        if *id == 0 {
            *id = kept.len();
            kept.push(v);
        }
    }
    report.removed_vertices = points.len() - kept.len();
    for face in &mut out_faces {
        for l in &mut face.loops {
            for v in l.iter_mut() {
                *v = new_id[*v];
            }
        }
    }
    report.vertex_map = remap
        .iter()
        .map(|&w| (new_id[w] != usize::MAX).then_some(new_id[w]))
        .collect();
    let mut slots: Vec<Option<Point>> = points.into_iter().map(Some).collect();
    let vertices: Vec<Point> = kept
        .iter()
        .map(|&v| slots[v].take().expect("kept once"))
        .collect();
    drop((polys, adjacency, region_of, parent, region_of_root));
    let solid = Solid::from_faces(vertices, out_faces)?;
    Ok((solid, report))
}

/// A point as a welding key: equal as exact points, hashed by the bits of
/// its cached `f64`s where those are exact integers (equal points then have
/// equal bits, so the hash agrees with equality) with a cheap
/// multiplicative hasher.
#[derive(PartialEq, Eq)]
struct ByApprox<'a>(&'a Point);

impl std::hash::Hash for ByApprox<'_> {
    fn hash<H: std::hash::Hasher>(&self, state: &mut H) {
        // only exactly represented integers (below 2^53) are hashed: every
        // constructor gives those the same f64, whatever it rounds larger ones to
        for v in self.0.homogeneous_approx() {
            let exact = v.abs() < 9_007_199_254_740_992.0;
            state.write_u64(if exact { v.to_bits() } else { u64::MAX });
        }
    }
}

/// Builds [`ApproxHasher`]s.
#[derive(Clone, Copy, Default)]
struct BuildApproxHasher;

impl std::hash::BuildHasher for BuildApproxHasher {
    type Hasher = ApproxHasher;
    fn build_hasher(&self) -> ApproxHasher {
        ApproxHasher(0)
    }
}

/// Multiply-rotate hashing of 64-bit words (not for untrusted keys'
/// denial-of-service resistance; welding only needs a good spread).
struct ApproxHasher(u64);

impl std::hash::Hasher for ApproxHasher {
    fn write(&mut self, bytes: &[u8]) {
        for chunk in bytes.chunks(8) {
            let mut b = [0u8; 8];
            b[..chunk.len()].copy_from_slice(chunk);
            self.write_u64(u64::from_le_bytes(b));
        }
    }
    fn write_u64(&mut self, v: u64) {
        self.0 = (self.0.rotate_left(5) ^ v).wrapping_mul(0x51_7c_c1_b7_27_22_0a_95);
    }
    fn finish(&self) -> u64 {
        // fold the high bits down: hashbrown takes its bucket from the low bits
        self.0 ^ (self.0 >> 29) ^ (self.0 >> 47)
    }
}

fn distinct(points: &[Point]) -> bool {
    let mut seen = std::collections::HashSet::with_capacity(points.len());
    points.iter().all(|p| seen.insert(p))
}

fn find(p: &mut [usize], mut x: usize) -> usize {
    while p[x] != x {
        p[x] = p[p[x]];
        x = p[x];
    }
    x
}

/// The exact plane of each face (oriented by the face's vertex order), or
/// the first vertex off it. Faces whose vertices are all collinear are errors.
fn face_planes(
    points: &[Point],
    faces: &[Vec<usize>],
    soup: &Soup,
) -> Result<Vec<Result<Plane, usize>>, SolidError> {
    map_in_order(faces.len(), |f| {
        let vs = &faces[f];
        let plane = polygon_plane(points, vs).ok_or_else(|| SolidError::ZeroAreaFace {
            face: f,
            line: soup.line(f),
            reason: "all its vertices lie on one line".into(),
        })?;
        if vs.len() == 3 {
            // the plane was constructed exactly through these three points
            return Ok(Ok(plane));
        }
        Ok(
            match vs.iter().find(|&&v| side(&plane, &points[v]) != Side::On) {
                None => Ok(plane),
                Some(&v) => Err(v),
            },
        )
    })
}

/// The plane of a planar polygon, oriented so that its vertex order is
/// counter-clockwise seen from the normal's side; `None` when collinear.
pub(crate) fn polygon_plane(points: &[Point], vs: &[usize]) -> Option<Plane> {
    if vs.len() == 3 {
        return plane_through(&points[vs[0]], &points[vs[1]], &points[vs[2]]);
    }
    // A plane through three of the vertices, then orient it by the polygon's
    // exact signed area (the first three vertices may form a reflex corner).
    let a = &points[vs[0]];
    let mut plane = None;
    'outer: for i in 1..vs.len() {
        for j in i + 1..vs.len() {
            if let Some(p) = plane_through(a, &points[vs[i]], &points[vs[j]]) {
                plane = Some(p);
                break 'outer;
            }
        }
    }
    let plane = plane?;
    match crate::measure::loop_orientation(points, vs, &plane) {
        Sign::Positive => Some(plane),
        Sign::Negative => Some(plane.flipped()),
        Sign::Zero => Some(plane), // non-planar or self-overlapping: caught later
    }
}

/// The indices of `keys` in increasing key order, equal keys in index order
/// (what a stable sort gives, on any number of threads). The keys are
/// `a << 32 | b` of an edge's end vertices `a ≤ b`: a counting sort on `a`,
/// then a sort of each (small) run of equal `a` on the whole key.
pub(crate) fn order_by_keys(keys: &[u64]) -> Vec<u32> {
    let high = |k: u64| (k >> 32) as usize;
    let buckets = keys.iter().map(|&k| high(k) + 1).max().unwrap_or(0);
    let mut start = vec![0usize; buckets + 1];
    for &k in keys {
        start[high(k) + 1] += 1;
    }
    for b in 0..buckets {
        start[b + 1] += start[b];
    }
    let mut order = vec![0u32; keys.len()];
    for (i, &k) in keys.iter().enumerate() {
        let slot = &mut start[high(k)];
        order[*slot] = i as u32;
        *slot += 1;
    }
    drop(start);
    let same_run = |a: &u32, b: &u32| high(keys[*a as usize]) == high(keys[*b as usize]);
    let sort_run = |run: &mut [u32]| {
        if run.len() > 1 {
            run.sort_by_key(|&i| keys[i as usize]);
        }
    };
    if order.len() < PAR_MIN {
        order.chunk_by_mut(same_run).for_each(sort_run);
    } else {
        order.par_chunk_by_mut(same_run).for_each(sort_run);
    }
    order
}

/// Half-edges of all polygons and their pairing across edges.
struct Adjacency {
    /// (from, to, poly)
    half: Vec<(usize, usize, usize)>,
    /// Each undirected edge as a pair of half-edge indices.
    pairs: Vec<(usize, usize)>,
    /// twin[h]: the other half-edge of h's edge.
    twin: Vec<usize>,
}

fn pair_edges(polys: &[Poly], soup: &Soup, first_of: &[usize]) -> Result<Adjacency, SolidError> {
    let mut half = Vec::with_capacity(polys.iter().map(|p| p.verts.len()).sum());
    for (p, poly) in polys.iter().enumerate() {
        let l = &poly.verts;
        for i in 0..l.len() {
            half.push((l[i], l[(i + 1) % l.len()], p));
        }
    }
    let key = |h: &(usize, usize, usize)| ((h.0.min(h.1) as u64) << 32) | h.0.max(h.1) as u64;
    let keys: Vec<u64> = if half.len() < PAR_MIN {
        half.iter().map(key).collect()
    } else {
        half.par_iter().map(key).collect()
    };
    let order = order_by_keys(&keys);
    let mut twin = vec![usize::MAX; half.len()];
    let mut pairs = Vec::with_capacity(half.len() / 2);
    let mut i = 0;
    while i < order.len() {
        let k = keys[order[i] as usize];
        let mut j = i + 1;
        while j < order.len() && keys[order[j] as usize] == k {
            j += 1;
        }
        let h0 = half[order[i] as usize];
        match j - i {
            1 => {
                let f = polys[h0.2].input;
                return Err(SolidError::OpenEdge {
                    a: first_of[h0.0],
                    b: first_of[h0.1],
                    face: f,
                    line: soup.line(f),
                });
            }
            2 => {
                let (a, b) = (order[i] as usize, order[i + 1] as usize);
                twin[a] = b;
                twin[b] = a;
                pairs.push((a, b));
            }
            _ => {
                let mut faces: Vec<usize> = order[i..j]
                    .iter()
                    .map(|&h| polys[half[h as usize].2].input)
                    .collect();
                faces.dedup();
                return Err(SolidError::NonManifoldEdge {
                    a: first_of[h0.0.min(h0.1)],
                    b: first_of[h0.0.max(h0.1)],
                    faces,
                });
            }
        }
        i = j;
    }
    Ok(Adjacency { half, pairs, twin })
}

/// Orients the polygons consistently (neighbours traverse shared edges in
/// opposite directions) and outward (each shell encloses positive volume
/// unless it is nested inside an odd number of others, as a cavity is).
fn orient(
    polys: &mut [Poly],
    adj: &Adjacency,
    points: &[Point],
    soup: &Soup,
    report: &mut BuildReport,
) -> Result<(), SolidError> {
    let n = polys.len();
    // neighbours of each polygon in pair order, as one flat array with
    // offsets: polygon p's are nbr_list[nbr_start[p]..nbr_start[p + 1]]
    let mut nbr_start = vec![0usize; n + 1];
    for &(a, b) in &adj.pairs {
        let (ha, hb) = (adj.half[a], adj.half[b]);
        if ha.2 == hb.2 {
            if ha.0 == hb.0 {
                let f = polys[ha.2].input;
                return Err(SolidError::NotOrientable {
                    face: f,
                    line: soup.line(f),
                });
            }
            continue;
        }
        nbr_start[ha.2 + 1] += 1;
        nbr_start[hb.2 + 1] += 1;
    }
    for p in 0..n {
        nbr_start[p + 1] += nbr_start[p];
    }
    let mut fill = nbr_start.clone();
    let mut nbr_list = vec![(0usize, false); nbr_start[n]];
    for &(a, b) in &adj.pairs {
        let (ha, hb) = (adj.half[a], adj.half[b]);
        if ha.2 == hb.2 {
            continue;
        }
        let same_direction = ha.0 == hb.0;
        nbr_list[fill[ha.2]] = (hb.2, same_direction);
        fill[ha.2] += 1;
        nbr_list[fill[hb.2]] = (ha.2, same_direction);
        fill[hb.2] += 1;
    }
    drop(fill);
    let nbrs = |p: usize| &nbr_list[nbr_start[p]..nbr_start[p + 1]];
    let mut flip: Vec<Option<bool>> = vec![None; n];
    let mut component = vec![usize::MAX; n];
    let mut components: Vec<Vec<usize>> = Vec::new();
    for s in 0..n {
        if flip[s].is_some() {
            continue;
        }
        let c = components.len();
        components.push(vec![s]);
        flip[s] = Some(false);
        component[s] = c;
        let mut stack = vec![s];
        while let Some(p) = stack.pop() {
            let fp = flip[p].expect("visited");
            for &(q, same) in nbrs(p) {
                let want = fp ^ same;
                match flip[q] {
                    None => {
                        flip[q] = Some(want);
                        component[q] = c;
                        components[c].push(q);
                        stack.push(q);
                    }
                    Some(fq) if fq != want => {
                        let f = polys[q].input;
                        return Err(SolidError::NotOrientable {
                            face: f,
                            line: soup.line(f),
                        });
                    }
                    Some(_) => {}
                }
            }
        }
    }
    let flip_consistent = |(poly, f): (&mut Poly, &Option<bool>)| {
        if *f == Some(true) {
            poly.verts.reverse();
            poly.plane = poly.plane.flipped();
        }
    };
    if n < PAR_MIN {
        polys.iter_mut().zip(&flip).for_each(flip_consistent);
    } else {
        polys.par_iter_mut().zip(&flip).for_each(flip_consistent);
    }
    // outward: signed volume per component and nesting depth
    let scaled = scaled_points(points);
    let volumes: Vec<Sign> = components
        .iter()
        .map(|c| {
            if let Some(s) = scaled
                .as_deref()
                .and_then(|x| volume_sign_small_par(c, polys, x))
            {
                return s;
            }
            let loops = c.iter().map(|&p| polys[p].verts.as_slice());
            volume_sign(loops, points, scaled.as_deref())
        })
        .collect();
    drop(scaled);
    for (c, v) in volumes.iter().enumerate() {
        if *v == Sign::Zero {
            return Err(SolidError::ZeroVolume { shell: c });
        }
    }
    let mut reverse = vec![false; components.len()];
    for c in 0..components.len() {
        let depth = if components.len() == 1 {
            0
        } else {
            let probe = &points[polys[components[c][0]].verts[0]];
            (0..components.len())
                .filter(|&d| d != c)
                .filter(|&d| {
                    let tris = components[d].iter().flat_map(|&p| fan(&polys[p].verts));
                    ray_parity(probe, tris, points)
                })
                .count()
        };
        let positive = volumes[c] == Sign::Positive;
        reverse[c] = positive != (depth % 2 == 0);
    }
    // each polygon reversed once more if its shell is; counted when
    // reversed an odd number of times in all
    let flip_outward = |((poly, f), &c): ((&mut Poly, &Option<bool>), &usize)| {
        let net = *f == Some(true);
        if reverse[c] {
            poly.verts.reverse();
            poly.plane = poly.plane.flipped();
        }
        usize::from(net != reverse[c])
    };
    report.flipped_faces = if n < PAR_MIN {
        polys
            .iter_mut()
            .zip(&flip)
            .zip(&component)
            .map(flip_outward)
            .sum()
    } else {
        polys
            .par_iter_mut()
            .zip(&flip)
            .zip(&component)
            .map(flip_outward)
            .sum()
    };
    Ok(())
}

/// The fan triangles of a polygon.
pub(crate) fn fan(vs: &[usize]) -> impl Iterator<Item = [usize; 3]> + '_ {
    (1..vs.len() - 1).map(move |k| [vs[0], vs[k], vs[k + 1]])
}

/// The sign of the volume enclosed by the polygons (exact).
fn volume_sign<'a>(
    polys: impl Iterator<Item = &'a [usize]> + Clone,
    points: &[Point],
    scaled: Option<&[[i64; 3]]>,
) -> Sign {
    if let Some(s) = scaled.and_then(|x| volume_sign_small(polys.clone(), x)) {
        return s;
    }
    let v = six_volume(polys, points);
    if v == Rational::ZERO {
        Sign::Zero
    } else if v > Rational::ZERO {
        Sign::Positive
    } else {
        Sign::Negative
    }
}

/// The points times the lcm `L` of all their denominators, as integers below
/// `2^40` in magnitude; `None` when `L` or a scaled coordinate reaches `2^40`.
fn scaled_points(points: &[Point]) -> Option<Vec<[i64; 3]>> {
    const LIMIT: i64 = 1 << 40;
    let mut l: i64 = 1;
    for p in points {
        let w = p.small_homogeneous()?[3];
        if l % w != 0 {
            l = (l / gcd_i64(l, w)).checked_mul(w)?;
            if l >= LIMIT {
                return None;
            }
        }
    }
    let mut scaled: Vec<[i64; 3]> = Vec::with_capacity(points.len());
    for p in points {
        let h = p.small_homogeneous()?;
        let f = l / h[3];
        let mut x = [0i64; 3];
        for i in 0..3 {
            let c = h[i].checked_mul(f)?;
            if c.abs() >= LIMIT {
                return None;
            }
            x[i] = c;
        }
        scaled.push(x);
    }
    Some(scaled)
}

/// [`volume_sign`] in `i128` from [`scaled_points`]: `L³` times six times
/// the volume is the sum of the fan triangles' 3×3 determinants of the
/// scaled points (entries below `2^40`, so each determinant is below
/// `2^123`). `None` when the sum would overflow.
fn volume_sign_small<'a>(
    polys: impl Iterator<Item = &'a [usize]>,
    scaled: &[[i64; 3]],
) -> Option<Sign> {
    six_volume_small(polys, scaled).map(sign_of_i128)
}

/// `L³` times six times the volume of the polygons (see
/// [`volume_sign_small`]); `None` on overflow.
fn six_volume_small<'a>(
    polys: impl Iterator<Item = &'a [usize]>,
    scaled: &[[i64; 3]],
) -> Option<i128> {
    let scale = |v: usize| scaled[v].map(i128::from);
    let mut sum: i128 = 0;
    for vs in polys {
        let a = scale(vs[0]);
        for k in 1..vs.len() - 1 {
            let m = [a, scale(vs[k]), scale(vs[k + 1])];
            sum = sum.checked_add(steinitz_exact::predicates::det3_i128(&m))?;
        }
    }
    Some(sum)
}

/// The sign of an integer.
fn sign_of_i128(v: i128) -> Sign {
    match v.cmp(&0) {
        std::cmp::Ordering::Less => Sign::Negative,
        std::cmp::Ordering::Equal => Sign::Zero,
        std::cmp::Ordering::Greater => Sign::Positive,
    }
}

/// [`volume_sign_small`] of the polygons `shell` on all threads, for large
/// shells (`None` for small ones, or when a partial sum would overflow: the
/// caller then decides serially, and exactly either way, so the sign does
/// not depend on how the sum was split).
fn volume_sign_small_par(shell: &[usize], polys: &[Poly], scaled: &[[i64; 3]]) -> Option<Sign> {
    if shell.len() < PAR_MIN {
        return None;
    }
    let sums: Vec<Option<i128>> = shell
        .par_chunks(PAR_MIN)
        .map(|chunk| six_volume_small(chunk.iter().map(|&p| polys[p].verts.as_slice()), scaled))
        .collect();
    let mut sum: i128 = 0;
    for s in sums {
        sum = sum.checked_add(s?)?;
    }
    Some(sign_of_i128(sum))
}

fn gcd_i64(a: i64, b: i64) -> i64 {
    let (mut a, mut b) = (a.unsigned_abs(), b.unsigned_abs());
    while b != 0 {
        (a, b) = (b, a % b);
    }
    a as i64
}

/// Six times the signed volume enclosed by the polygons (exact).
fn six_volume<'a>(polys: impl Iterator<Item = &'a [usize]>, points: &[Point]) -> Rational {
    let mut s = Rational::ZERO;
    let mut si = steinitz_exact::Int::ZERO;
    for vs in polys {
        for [a, b, c] in fan(vs) {
            let (a, b, c) = (&points[a], &points[b], &points[c]);
            if a.is_integral() && b.is_integral() && c.is_integral() {
                let m = [a, b, c].map(|p| {
                    let h = p.homogeneous();
                    [h[0].clone(), h[1].clone(), h[2].clone()]
                });
                si += steinitz_exact::predicates::det3_exact(&m);
            } else {
                let (a, b, c) = (a.coords(), b.coords(), c.coords());
                s += &a[0] * (&b[1] * &c[2] - &b[2] * &c[1])
                    - &a[1] * (&b[0] * &c[2] - &b[2] * &c[0])
                    + &a[2] * (&b[0] * &c[1] - &b[1] * &c[0]);
            }
        }
    }
    s + Rational::from(si)
}

/// Traces the boundary loops of a region of coplanar polygons.
fn trace_region_loops(
    ri: usize,
    members: &[usize],
    polys: &[Poly],
    base: &[usize],
    adj: &Adjacency,
    region_of: &[usize],
    points: &[Point],
) -> Result<Vec<Vec<usize>>, SolidError> {
    let mut boundary: Vec<(usize, usize)> = Vec::new();
    for &p in members {
        for k in 0..polys[p].verts.len() {
            let h = base[p] + k;
            let t = adj.twin[h];
            if region_of[adj.half[t].2] != ri {
                boundary.push((adj.half[h].0, adj.half[h].1));
            }
        }
    }
    trace_loops(ri, &polys[members[0]].plane, &boundary, points)
}

/// Chains the directed boundary edges of one planar face (interior on the
/// left of each edge, seen from outside) into closed loops. Where the
/// boundary touches itself at a vertex, the loop turns into the first edge
/// met clockwise from the edge it arrived by, which keeps loops simple.
pub fn trace_loops(
    face: usize,
    plane: &Plane,
    edges: &[(usize, usize)],
    points: &[Point],
) -> Result<Vec<Vec<usize>>, SolidError> {
    let axis = crate::measure::dominant_axis(plane);
    let up = Sign::of(plane.normal()[axis]);
    // the edges leaving each vertex, in edge order: a linear scan for small
    // faces, a map for large ones
    const SCAN: usize = 16;
    let mut out_of: HashMap<usize, Vec<usize>> = HashMap::new();
    if edges.len() > SCAN {
        for (i, &(u, _)) in edges.iter().enumerate() {
            out_of.entry(u).or_default().push(i);
        }
    }
    let mut scanned: Vec<usize> = Vec::new();
    let mut used = vec![false; edges.len()];
    let mut loops = Vec::new();
    for h0 in 0..edges.len() {
        if used[h0] {
            continue;
        }
        let mut lp = Vec::new();
        let mut h = h0;
        loop {
            used[h] = true;
            let (u, v) = edges[h];
            lp.push(u);
            let cands: &[usize] = if edges.len() > SCAN {
                out_of.get(&v).map(Vec::as_slice).unwrap_or(&[])
            } else {
                scanned.clear();
                scanned.extend((0..edges.len()).filter(|&i| edges[i].0 == v));
                &scanned
            };
            if cands.is_empty() {
                return Err(SolidError::BadFaceBoundary {
                    face,
                    reason: format!("the boundary stops at vertex {v}"),
                });
            }
            let next = if cands.len() == 1 {
                cands[0]
            } else {
                first_clockwise(&points[v], &points[u], cands, edges, points, axis, up)
            };
            if next == h0 {
                break;
            }
            if used[next] {
                return Err(SolidError::BadFaceBoundary {
                    face,
                    reason: format!("the boundary revisits vertex {v}"),
                });
            }
            h = next;
        }
        loops.push(lp);
    }
    Ok(loops)
}

/// The face with boundary `edges` in `plane`: loops traced and the outer one put first.
pub fn assemble_face(
    face: usize,
    plane: Plane,
    edges: &[(usize, usize)],
    points: &[Point],
) -> Result<Face, SolidError> {
    let loops = trace_loops(face, &plane, edges, points)?;
    order_loops(face, plane, loops, points)
}

/// Among the half-edges leaving `v`, the first one met turning clockwise
/// (seen from outside) from the direction back to `u`.
fn first_clockwise(
    v: &Point,
    u: &Point,
    cands: &[usize],
    edges: &[(usize, usize)],
    points: &[Point],
    axis: usize,
    up: Sign,
) -> usize {
    let o = |a: &Point, b: &Point, c: &Point| {
        let s = orient2d_in_plane(a, b, c, axis);
        if up == Sign::Negative {
            s.flip()
        } else {
            s
        }
    };
    // class: 1 right of the reference ray (clockwise angle in (0,180)),
    // 2 opposite, 3 left, 4 along the reference ray itself (angle 360)
    let class = |w: &Point| match o(v, u, w) {
        Sign::Negative => 1,
        Sign::Positive => 3,
        Sign::Zero => {
            // collinear with v→u: same ray or opposite ray
            let same = (0..3).all(|i| {
                let (a, b, c) = (v.coord(i), u.coord(i), w.coord(i));
                (&b - &a) * (&c - &a) >= Rational::ZERO
            });
            if same {
                4
            } else {
                2
            }
        }
    };
    let mut best = cands[0];
    let mut best_w = &points[edges[best].1];
    let mut best_c = class(best_w);
    for &c in &cands[1..] {
        let w = &points[edges[c].1];
        let cl = class(w);
        // w comes first when its class is smaller, or same class and w lies
        // counter-clockwise... i.e. at a smaller clockwise angle: o(v, w, best) < 0
        let better = cl < best_c
            || (cl == best_c && (cl == 1 || cl == 3) && o(v, w, best_w) == Sign::Negative);
        if better {
            best = c;
            best_w = w;
            best_c = cl;
        }
    }
    best
}

/// Puts the outer loop first; checks there is exactly one.
fn order_loops(
    face: usize,
    plane: Plane,
    loops: Vec<Vec<usize>>,
    points: &[Point],
) -> Result<Face, SolidError> {
    if loops.len() == 1 {
        return Ok(Face { plane, loops });
    }
    let mut outer = Vec::new();
    let mut holes = Vec::new();
    for l in loops {
        match crate::measure::loop_orientation(points, &l, &plane) {
            Sign::Positive => outer.push(l),
            Sign::Negative => holes.push(l),
            Sign::Zero => {
                return Err(SolidError::BadFaceBoundary {
                    face,
                    reason: "a boundary loop encloses zero area".into(),
                })
            }
        }
    }
    if outer.len() != 1 {
        return Err(SolidError::BadFaceBoundary {
            face,
            reason: format!("{} outer loops", outer.len()),
        });
    }
    let mut loops = outer;
    loops.extend(holes);
    Ok(Face { plane, loops })
}

/// Removes from the loops every vertex that only two faces meet at: such a
/// vertex lies inside the straight edge between them.
fn remove_two_face_vertices(faces: &mut [Face], nv: usize) -> Result<(), SolidError> {
    // the first two distinct faces at each vertex, and whether there is a third
    let mut faces_at: Vec<[usize; 2]> = vec![[usize::MAX; 2]; nv];
    let mut third = vec![false; nv];
    for (f, face) in faces.iter().enumerate() {
        for l in &face.loops {
            for &v in l {
                let slot = &mut faces_at[v];
                if slot[0] == f || slot[1] == f {
                    continue;
                }
                if slot[0] == usize::MAX {
                    slot[0] = f;
                } else if slot[1] == usize::MAX {
                    slot[1] = f;
                } else {
                    third[v] = true;
                }
            }
        }
    }
    for (f, face) in faces.iter_mut().enumerate() {
        for l in face.loops.iter_mut() {
            l.retain(|&v| third[v] || faces_at[v][1] == usize::MAX);
            if l.len() < 3 {
                return Err(SolidError::BadFaceBoundary {
                    face: f,
                    reason: "a loop collapses when vertices inside straight edges are removed"
                        .into(),
                });
            }
        }
    }
    Ok(())
}

#[cfg(test)]
mod tests {
    use super::*;

    /// A cube of side 1/2 made of 12 triangles, every triangle with its own
    /// copies of its corners, built by different constructors (and, for
    /// some, from unreduced homogeneous integers).
    fn unwelded_cube() -> Soup {
        let corner = |c: [i128; 3], k: usize| -> Point {
            match k % 3 {
                0 => Point::from_i128([c[0], c[1], c[2], 2]).unwrap(),
                1 => Point::from_i128([3 * c[0], 3 * c[1], 3 * c[2], 6]).unwrap(),
                _ => Point::from_rationals(
                    &c.map(|v| Rational::from_parts(steinitz_exact::Int::from(v), 2u8.into())),
                ),
            }
        };
        let v = |i: usize| [(i & 1) as i128, (i >> 1 & 1) as i128, (i >> 2 & 1) as i128];
        let quads = [
            [0, 2, 3, 1],
            [4, 5, 7, 6],
            [0, 1, 5, 4],
            [2, 6, 7, 3],
            [0, 4, 6, 2],
            [1, 3, 7, 5],
        ];
        let mut points = Vec::new();
        let mut faces = Vec::new();
        for q in quads {
            for t in [[q[0], q[1], q[2]], [q[0], q[2], q[3]]] {
                let base = points.len();
                for (k, &c) in t.iter().enumerate() {
                    points.push(corner(v(c), base + k));
                }
                faces.push(vec![base, base + 1, base + 2]);
            }
        }
        Soup::new(points, faces)
    }

    #[test]
    fn equal_points_weld_whatever_their_construction() {
        let soup = unwelded_cube();
        let (solid, report) = build_solid(&soup, &BuildOptions::default()).unwrap();
        assert_eq!(report.input_points, 36);
        assert_eq!(report.welded_points, 28);
        assert_eq!(solid.vertices().len(), 8);
        assert_eq!(solid.faces().len(), 6);
        assert_eq!(report.merged_faces, 6);
        assert_eq!(
            crate::measure::volume(&solid),
            Rational::from_parts(1.into(), 8u8.into())
        );
        solid.check_geometry().unwrap();
    }
    /// The octahedral sphere of `8 n²` triangles as a soup read from a file.
    fn octasphere(n: usize) -> Soup {
        let (positions, faces) = crate::primitives::octahedral_sphere(n);
        let lines = vec![0; faces.len()];
        Soup::from_f64(&positions, faces, lines, &[], false, None)
            .unwrap()
            .0
    }

    #[test]
    fn large_builds_do_not_depend_on_the_thread_count() {
        // 8 · 34² = 9248 triangles over 4626 points: above the parallel threshold
        let n = 34;
        let soups: Vec<Soup> = [1, 3]
            .iter()
            .map(|&t| steinitz_base::parallel::with_threads(t, || octasphere(n)))
            .collect();
        assert!(soups[0].points.len() >= PAR_MIN && soups[0].faces.len() >= PAR_MIN);
        assert_eq!(soups[0].points, soups[1].points);
        let built: Vec<(Solid, BuildReport)> = [1, 3]
            .iter()
            .map(|&t| {
                steinitz_base::parallel::with_threads(t, || {
                    build_solid(&soups[0], &BuildOptions::default()).unwrap()
                })
            })
            .collect();
        let ((a, ra), (b, rb)) = (&built[0], &built[1]);
        assert_eq!(a.vertices().len(), 4 * n * n + 2);
        assert_eq!(ra.welded_points, soups[0].points.len() - a.vertices().len());
        assert_eq!(a.vertices(), b.vertices());
        assert_eq!(a.faces(), b.faces());
        assert_eq!(a.edges(), b.edges());
        assert_eq!(a.shells(), b.shells());
        assert_eq!(a.shells().len(), 1);
        assert_eq!(a.shells()[0].genus, 0);
        for v in 0..a.vertices().len() {
            assert_eq!(a.face_cycle(v), b.face_cycle(v));
        }
        assert_eq!(ra.vertex_map, rb.vertex_map);
        assert_eq!(ra.face_map, rb.face_map);
        assert_eq!(ra.flipped_faces, rb.flipped_faces);
        assert_eq!(ra.merged_faces, rb.merged_faces);
        a.check_geometry().unwrap();
    }

    #[test]
    fn large_builds_report_the_first_bad_face() {
        let mut soup = octasphere(34);
        // two faces that collapse to an edge, far apart in input order
        for f in [777, 8000] {
            let v = soup.faces[f][0];
            soup.faces[f][1] = v;
        }
        for threads in [1, 2, 4] {
            match steinitz_base::parallel::with_threads(threads, || {
                build_solid(&soup, &BuildOptions::default())
            }) {
                Err(SolidError::ZeroAreaFace { face, .. }) => assert_eq!(face, 777),
                other => panic!("{threads} threads: {:?}", other.map(|_| ())),
            }
        }
    }
}
