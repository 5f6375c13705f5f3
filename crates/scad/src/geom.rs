//! Geometry in doubles as `OpenSCAD` builds it: primitives, 2-D shapes, extrusions and affine maps.
//!
//! Vertex placement follows `OpenSCAD` 2021.01 (`primitives.cc`, `GeometryEvaluator.cc`, `calc.cc`,
//! `degree_trig.cc`) operation for operation, so that leaves have `OpenSCAD`'s vertices.

use std::collections::HashMap;

/// `OpenSCAD`'s `GRID_FINE`: radii below it give 3 fragments.
const GRID_FINE: f64 = 0.000_000_953_674_316_406_25;

/// `sin` of an angle in degrees, exact at multiples of 30° and 45° as `OpenSCAD`'s `sin_degrees`.
pub fn sin_degrees(x: f64) -> f64 {
    let mut x = x;
    if !(0.0..360.0).contains(&x) {
        if x.is_finite() && x.abs() < TRIG_HUGE {
            x -= 360.0 * (x / 360.0).floor();
        } else {
            return f64::NAN;
        }
    }
    let oppose = x >= 180.0;
    if oppose {
        x -= 180.0;
    }
    if x > 90.0 {
        x = 180.0 - x;
    }
    let v = if x < 45.0 {
        if x == 30.0 {
            0.5
        } else {
            x.to_radians_like().sin()
        }
    } else if x == 45.0 {
        std::f64::consts::FRAC_1_SQRT_2
    } else if x == 60.0 {
        SQRT3_4
    } else {
        (90.0 - x).to_radians_like().cos()
    };
    if oppose {
        -v
    } else {
        v
    }
}

/// `cos` of an angle in degrees, exact at multiples of 30° and 45° as `OpenSCAD`'s `cos_degrees`.
pub fn cos_degrees(x: f64) -> f64 {
    let mut x = x;
    if !(0.0..360.0).contains(&x) {
        if x.is_finite() && x.abs() < TRIG_HUGE {
            x -= 360.0 * (x / 360.0).floor();
        } else {
            return f64::NAN;
        }
    }
    let mut oppose = x >= 180.0;
    if oppose {
        x -= 180.0;
    }
    if x > 90.0 {
        x = 180.0 - x;
        oppose = !oppose;
    }
    let v = if x > 45.0 {
        if x == 60.0 {
            0.5
        } else {
            (90.0 - x).to_radians_like().sin()
        }
    } else if x == 45.0 {
        std::f64::consts::FRAC_1_SQRT_2
    } else if x == 30.0 {
        SQRT3_4
    } else {
        x.to_radians_like().cos()
    };
    if oppose {
        -v
    } else {
        v
    }
}

/// `tan` of an angle in degrees as `OpenSCAD`'s `tan_degrees`.
pub fn tan_degrees(x: f64) -> f64 {
    let cycles = (x / 180.0).floor();
    let mut x = x;
    if !(0.0..180.0).contains(&x) {
        if x.is_finite() && x.abs() < TRIG_HUGE {
            x -= 180.0 * cycles;
        } else {
            return f64::NAN;
        }
    }
    let even = (cycles as i64) % 2 == 0;
    let oppose = x > 90.0;
    if oppose {
        x = 180.0 - x;
    }
    let v = if x == 0.0 {
        if even {
            0.0
        } else {
            -0.0
        }
    } else if x == 30.0 {
        1.0 / 3f64.sqrt()
    } else if x == 45.0 {
        1.0
    } else if x == 60.0 {
        3f64.sqrt()
    } else if x == 90.0 {
        if even {
            f64::INFINITY
        } else {
            f64::NEG_INFINITY
        }
    } else {
        x.to_radians_like().tan()
    };
    if oppose {
        -v
    } else {
        v
    }
}

const TRIG_HUGE: f64 = (1u64 << 26) as f64 * 360.0 * (1u64 << 26) as f64;
const SQRT3_4: f64 = 0.866_025_403_784_438_6;

trait DegToRad {
    fn to_radians_like(self) -> f64;
}

impl DegToRad for f64 {
    /// `x * M_PI / 180` computed as `OpenSCAD` does (`x * M_DEG2RAD`).
    fn to_radians_like(self) -> f64 {
        self * (std::f64::consts::PI / 180.0)
    }
}

/// `OpenSCAD`'s `get_fragments_from_r`: how many segments a full circle of radius `r` gets.
pub fn fragments(r: f64, fn_: f64, fs: f64, fa: f64) -> u64 {
    if r < GRID_FINE || fn_.is_infinite() || fn_.is_nan() {
        return 3;
    }
    if fn_ > 0.0 {
        return if fn_ >= 3.0 { fn_ as u64 } else { 3 };
    }
    (360.0 / fa)
        .min(r * 2.0 * std::f64::consts::PI / fs)
        .max(5.0)
        .ceil() as u64
}

/// An affine map of 3-space in doubles, row major, the last row `[0, 0, 0, 1]` implied.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Mat(pub [[f64; 4]; 3]);

impl Mat {
    /// The identity.
    pub const IDENTITY: Mat = Mat([
        [1.0, 0.0, 0.0, 0.0],
        [0.0, 1.0, 0.0, 0.0],
        [0.0, 0.0, 1.0, 0.0],
    ]);

    /// A linear map with no translation.
    pub fn linear(m: [[f64; 3]; 3]) -> Mat {
        Mat([0, 1, 2].map(|i| [m[i][0], m[i][1], m[i][2], 0.0]))
    }

    /// The translation by `v`.
    pub fn translation(v: [f64; 3]) -> Mat {
        let mut m = Mat::IDENTITY;
        for (i, row) in m.0.iter_mut().enumerate() {
            row[3] = v[i];
        }
        m
    }

    /// The image of `p`.
    pub fn apply(&self, p: [f64; 3]) -> [f64; 3] {
        let m = &self.0;
        [0, 1, 2].map(|i| m[i][0] * p[0] + m[i][1] * p[1] + m[i][2] * p[2] + m[i][3])
    }

    /// The image of the point `(p, 0)` of the plane, as `OpenSCAD` maps 2-D geometry (x and y rows, z dropped).
    pub fn apply2(&self, p: [f64; 2]) -> [f64; 2] {
        let m = &self.0;
        [0, 1].map(|i| m[i][0] * p[0] + m[i][1] * p[1] + m[i][3])
    }
}

/// `OpenSCAD`'s `angle_axis_degrees`: the rotation by `a` degrees about `v` (the identity for `v = 0`).
pub fn angle_axis_degrees(a: f64, v: [f64; 3]) -> [[f64; 3]; 3] {
    let s = sin_degrees(a);
    let c = cos_degrees(a);
    let m = v[0] * v[0] + v[1] * v[1] + v[2] * v[2];
    if m > 0.0 {
        let k = (1.0 - c) / m;
        let cv = v.map(|x| x * k);
        let n = m.sqrt();
        let us = v.map(|x| x / n * s);
        [
            [cv[0] * v[0] + c, cv[1] * v[0] - us[2], cv[2] * v[0] + us[1]],
            [cv[0] * v[1] + us[2], cv[1] * v[1] + c, cv[2] * v[1] - us[0]],
            [cv[0] * v[2] - us[1], cv[1] * v[2] + us[0], cv[2] * v[2] + c],
        ]
    } else {
        [[1.0, 0.0, 0.0], [0.0, 1.0, 0.0], [0.0, 0.0, 1.0]]
    }
}

/// `OpenSCAD`'s rotation by Euler angles `[x, y, z]` in degrees: about x, then y, then z.
pub fn euler_degrees(x: f64, y: f64, z: f64) -> [[f64; 3]; 3] {
    let (sx, cx) = (sin_degrees(x), cos_degrees(x));
    let (sy, cy) = (sin_degrees(y), cos_degrees(y));
    let (sz, cz) = (sin_degrees(z), cos_degrees(z));
    [
        [cy * cz, cz * sx * sy - cx * sz, cx * cz * sy + sx * sz],
        [cy * sz, cx * cz + sx * sy * sz, -cz * sx + cx * sy * sz],
        [-sy, cy * sx, cx * cy],
    ]
}

/// A polyhedron in doubles being built: equal positions share one vertex.
#[derive(Default)]
pub struct MeshBuilder {
    /// The vertex positions.
    pub positions: Vec<[f64; 3]>,
    /// The faces as indices.
    pub faces: Vec<Vec<u32>>,
    index: HashMap<[u64; 3], u32>,
}

impl MeshBuilder {
    /// The index of the vertex at `p` (`-0` and `0` are one position).
    pub fn vertex(&mut self, p: [f64; 3]) -> u32 {
        let p = p.map(|x| x + 0.0);
        let key = p.map(f64::to_bits);
        if let Some(&i) = self.index.get(&key) {
            return i;
        }
        let i = self.positions.len() as u32;
        self.positions.push(p);
        self.index.insert(key, i);
        i
    }

    /// Adds the polygon through `points` in order; repeated consecutive vertices are merged, and a polygon left
    /// with fewer than 3 vertices is dropped (`OpenSCAD` drops such degenerate polygons too).
    pub fn face(&mut self, points: &[[f64; 3]]) {
        let mut f: Vec<u32> = Vec::with_capacity(points.len());
        for p in points {
            let v = self.vertex(*p);
            if f.last() != Some(&v) {
                f.push(v);
            }
        }
        while f.len() > 1 && f.first() == f.last() {
            f.pop();
        }
        if f.len() >= 3 {
            self.faces.push(f);
        }
    }
}

/// `cube(size, center)`, faces as `OpenSCAD` lists them (outward, counter-clockwise).
pub fn cube(b: &mut MeshBuilder, size: [f64; 3], center: bool) {
    let (x1, y1, z1, x2, y2, z2) = if center {
        (
            -size[0] / 2.0,
            -size[1] / 2.0,
            -size[2] / 2.0,
            size[0] / 2.0,
            size[1] / 2.0,
            size[2] / 2.0,
        )
    } else {
        (0.0, 0.0, 0.0, size[0], size[1], size[2])
    };
    b.face(&[[x1, y1, z2], [x2, y1, z2], [x2, y2, z2], [x1, y2, z2]]);
    b.face(&[[x1, y2, z1], [x2, y2, z1], [x2, y1, z1], [x1, y1, z1]]);
    b.face(&[[x1, y1, z1], [x2, y1, z1], [x2, y1, z2], [x1, y1, z2]]);
    b.face(&[[x2, y1, z1], [x2, y2, z1], [x2, y2, z2], [x2, y1, z2]]);
    b.face(&[[x2, y2, z1], [x1, y2, z1], [x1, y2, z2], [x2, y2, z2]]);
    b.face(&[[x1, y2, z1], [x1, y1, z1], [x1, y1, z2], [x1, y2, z2]]);
}

/// `OpenSCAD`'s `generate_circle`: `n` points of radius `r` at angles `360 i / n`.
pub fn circle_points(r: f64, n: u64) -> Vec<[f64; 2]> {
    (0..n)
        .map(|i| {
            let phi = (360.0 * i as f64) / n as f64;
            [r * cos_degrees(phi), r * sin_degrees(phi)]
        })
        .collect()
}

/// `sphere(r)` with `n` fragments: `(n + 1) / 2` rings at `phi = 180 (i + 0.5) / rings`, caps as polygons.
pub fn sphere(b: &mut MeshBuilder, r: f64, n: u64) {
    let rings = n.div_ceil(2).max(1) as usize;
    let n = n as usize;
    let ring: Vec<(Vec<[f64; 2]>, f64)> = (0..rings)
        .map(|i| {
            let phi = (180.0 * (i as f64 + 0.5)) / rings as f64;
            (
                circle_points(r * sin_degrees(phi), n as u64),
                r * cos_degrees(phi),
            )
        })
        .collect();
    let at = |k: usize, j: usize| [ring[k].0[j][0], ring[k].0[j][1], ring[k].1];
    b.face(&(0..n).map(|j| at(0, j)).collect::<Vec<_>>());
    for k in 0..rings - 1 {
        let (mut i1, mut i2) = (0usize, 0usize);
        while i1 < n || i2 < n {
            let take_r1 = if i1 >= n {
                false
            } else if i2 >= n {
                true
            } else {
                (i1 as f64 / n as f64) < (i2 as f64 / n as f64)
            };
            if take_r1 {
                // inserted in reverse order, as OpenSCAD's insert_vertex
                b.face(&[at(k + 1, i2 % n), at(k, (i1 + 1) % n), at(k, i1)]);
                i1 += 1;
            } else {
                b.face(&[at(k + 1, i2), at(k + 1, (i2 + 1) % n), at(k, i1 % n)]);
                i2 += 1;
            }
        }
    }
    b.face(&(0..n).rev().map(|j| at(rings - 1, j)).collect::<Vec<_>>());
}

/// `cylinder(h, r1, r2, center)` with `n` fragments; a zero radius collapses that end to one point.
pub fn cylinder(b: &mut MeshBuilder, h: f64, r1: f64, r2: f64, center: bool, n: u64) {
    let (z1, z2) = if center {
        (-h / 2.0, h / 2.0)
    } else {
        (0.0, h)
    };
    let c1 = circle_points(r1, n);
    let c2 = circle_points(r2, n);
    let n = n as usize;
    let p1 = |i: usize| [c1[i][0], c1[i][1], z1];
    let p2 = |i: usize| [c2[i][0], c2[i][1], z2];
    for i in 0..n {
        let j = (i + 1) % n;
        if r1 == r2 {
            b.face(&[p1(j), p2(j), p2(i), p1(i)]);
        } else {
            if r1 > 0.0 {
                b.face(&[p1(j), p2(i), p1(i)]);
            }
            if r2 > 0.0 {
                b.face(&[p1(j), p2(j), p2(i)]);
            }
        }
    }
    if r1 > 0.0 {
        b.face(&(0..n).rev().map(p1).collect::<Vec<_>>());
    }
    if r2 > 0.0 {
        b.face(&(0..n).map(p2).collect::<Vec<_>>());
    }
}

/// Twice the signed area of a closed polygon (positive when counter-clockwise).
pub fn signed_area2(o: &[[f64; 2]]) -> f64 {
    let n = o.len();
    (0..n)
        .map(|i| {
            let (a, b) = (o[i], o[(i + 1) % n]);
            a[0] * b[1] - a[1] * b[0]
        })
        .sum()
}

/// The parameters of `linear_extrude`.
#[derive(Clone, Copy, Debug)]
pub struct LinearExtrude {
    /// Bottom and top heights.
    pub h1: f64,
    /// The top height.
    pub h2: f64,
    /// Twist in degrees.
    pub twist: f64,
    /// Number of slices.
    pub slices: u64,
    /// Scale of the top.
    pub scale: [f64; 2],
}

fn rot_scale(p: [f64; 2], rot: f64, s: [f64; 2]) -> [f64; 2] {
    // Scaling(s) * rotate_degrees(-rot)
    let (sn, c) = (sin_degrees(-rot), cos_degrees(-rot));
    let m = [[s[0] * c, s[0] * -sn], [s[1] * sn, s[1] * c]];
    [
        m[0][0] * p[0] + m[0][1] * p[1],
        m[1][0] * p[0] + m[1][1] * p[1],
    ]
}

/// `OpenSCAD`'s `sgn_vdiff`: compares lengths with a 10 ppm tolerance (only chooses a diagonal).
fn sgn_vdiff(a: [f64; 2], b: [f64; 2]) -> i32 {
    let l1 = a[0].hypot(a[1]);
    let l2 = b[0].hypot(b[1]);
    if 2.0 * (l1 - l2).abs() * 1e5 > l1 + l2 {
        if l1 < l2 {
            -1
        } else {
            1
        }
    } else {
        0
    }
}

/// `linear_extrude` of one counter-clockwise outline (`OpenSCAD`'s `extrudePolygon` and `add_slice`); straight
/// slices keep their planar side quads whole, twisted or unevenly scaled ones are split into triangles along the
/// diagonal `OpenSCAD` chooses.
pub fn linear_extrude(b: &mut MeshBuilder, o: &[[f64; 2]], e: &LinearExtrude) {
    let n = o.len();
    b.face(
        &o.iter()
            .rev()
            .map(|p| [p[0], p[1], e.h1])
            .collect::<Vec<_>>(),
    );
    if e.scale[0] > 0.0 && e.scale[1] > 0.0 {
        let top: Vec<[f64; 3]> = o
            .iter()
            .map(|p| {
                let q = rot_scale(*p, e.twist, e.scale);
                [q[0], q[1], e.h2]
            })
            .collect();
        b.face(&top);
    }
    let slices = e.slices.max(1);
    for j in 0..slices {
        let (jf, sf) = (j as f64, slices as f64);
        let rot1 = e.twist * jf / sf;
        let rot2 = e.twist * (jf + 1.0) / sf;
        let z1 = e.h1 + (e.h2 - e.h1) * jf / sf;
        let z2 = e.h1 + (e.h2 - e.h1) * (jf + 1.0) / sf;
        let s1 = [
            1.0 - (1.0 - e.scale[0]) * jf / sf,
            1.0 - (1.0 - e.scale[1]) * jf / sf,
        ];
        let s2 = [
            1.0 - (1.0 - e.scale[0]) * (jf + 1.0) / sf,
            1.0 - (1.0 - e.scale[1]) * (jf + 1.0) / sf,
        ];
        let straight = rot1 == rot2 && s1[0] == s1[1] && s2[0] == s2[1];
        let any_zero = s2[0] == 0.0 || s2[1] == 0.0;
        let any_non_zero = s2[0] != 0.0 || s2[1] != 0.0;
        let flip = rot2 <= rot1; // outlines here are positive
        let mut prev1 = rot_scale(o[0], rot1, s1);
        let mut prev2 = rot_scale(o[0], rot2, s2);
        for i in 1..=n {
            let curr1 = rot_scale(o[i % n], rot1, s1);
            let curr2 = rot_scale(o[i % n], rot2, s2);
            let (a1, a2) = ([prev1[0], prev1[1], z1], [prev2[0], prev2[1], z2]);
            let (c1, c2) = ([curr1[0], curr1[1], z1], [curr2[0], curr2[1], z2]);
            if straight {
                b.face(&[c1, c2, a2, a1]);
            } else {
                let d = sgn_vdiff(
                    [prev1[0] - curr2[0], prev1[1] - curr2[1]],
                    [curr1[0] - prev2[0], curr1[1] - prev2[1]],
                );
                let split_first = d == -1 || (d == 0 && !flip);
                let second = !any_zero || (any_non_zero && prev2 != curr2);
                if split_first != any_zero {
                    b.face(&[c1, c2, a1]);
                    if second {
                        b.face(&[a2, a1, c2]);
                    }
                } else {
                    b.face(&[c1, a2, a1]);
                    if second {
                        b.face(&[c1, c2, a2]);
                    }
                }
            }
            prev1 = curr1;
            prev2 = curr2;
        }
    }
}

/// `rotate_extrude` of one outline (`OpenSCAD`'s `rotatePolygon`), `fragments` steps over `angle` degrees.
pub fn rotate_extrude(b: &mut MeshBuilder, o: &[[f64; 2]], angle: f64, fragments: u64, min_x: f64) {
    let full = angle == 360.0;
    let flip = (min_x >= 0.0 && angle > 0.0 && !full) || (min_x < 0.0 && (angle < 0.0 || full));
    let n = o.len();
    if !full {
        let start: Vec<[f64; 3]> = o.iter().map(|p| [p[0], 0.0, p[1]]).collect();
        let r = angle_axis_degrees(angle, [0.0, 0.0, 1.0]);
        let end: Vec<[f64; 3]> = start.iter().map(|p| Mat::linear(r).apply(*p)).collect();
        let (mut start, mut end) = (start, end);
        if flip {
            end.reverse();
        } else {
            start.reverse();
        }
        b.face(&start);
        b.face(&end);
    }
    let ring = |a: f64| -> Vec<[f64; 3]> {
        let (s, c) = (sin_degrees(a), cos_degrees(a));
        let pt = |p: &[f64; 2]| [p[0] * s, p[0] * c, p[1]];
        if flip {
            o.iter().rev().map(pt).collect()
        } else {
            o.iter().map(pt).collect()
        }
    };
    let mut prev = ring(if full { -90.0 } else { 90.0 });
    for j in 0..fragments {
        let a = if full {
            -90.0 + ((j + 1) % fragments) as f64 * 360.0 / fragments as f64
        } else {
            90.0 - (j + 1) as f64 * angle / fragments as f64
        };
        let next = ring(a);
        for i in 0..n {
            let k = (i + 1) % n;
            // OpenSCAD's two triangles (inserted in reverse) form this planar quad
            b.face(&[prev[k], next[k], next[i], prev[i]]);
        }
        prev = next;
    }
}

/// The convex hull of points in the plane, counter-clockwise (Andrew's monotone chain in doubles, as `OpenSCAD`
/// builds 2-D hulls in doubles); collinear points are dropped.
pub fn hull2(points: &[[f64; 2]]) -> Vec<[f64; 2]> {
    let mut p: Vec<[f64; 2]> = points.to_vec();
    p.sort_by(|a, b| a[0].total_cmp(&b[0]).then(a[1].total_cmp(&b[1])));
    p.dedup();
    if p.len() < 3 {
        return p;
    }
    let cross = |o: [f64; 2], a: [f64; 2], b: [f64; 2]| {
        (a[0] - o[0]) * (b[1] - o[1]) - (a[1] - o[1]) * (b[0] - o[0])
    };
    let mut h: Vec<[f64; 2]> = Vec::with_capacity(2 * p.len());
    for pass in 0..2 {
        let start = h.len();
        let it: Box<dyn Iterator<Item = &[f64; 2]>> = if pass == 0 {
            Box::new(p.iter())
        } else {
            Box::new(p.iter().rev())
        };
        for &q in it {
            while h.len() >= start + 2 && cross(h[h.len() - 2], h[h.len() - 1], q) <= 0.0 {
                h.pop();
            }
            h.push(q);
        }
        h.pop();
    }
    h
}

/// The part of a polygon on one side of the y axis (`x >= 0` when `positive`), by Sutherland–Hodgman clipping;
/// crossing points get `x = 0` exactly. A non-convex polygon may keep zero-width bridges along the axis, which
/// collapse to nothing when revolved.
pub fn clip_half_plane(o: &[[f64; 2]], positive: bool) -> Vec<[f64; 2]> {
    let inside = |p: &[f64; 2]| if positive { p[0] >= 0.0 } else { p[0] <= 0.0 };
    if o.iter().all(inside) {
        return o.to_vec();
    }
    let n = o.len();
    let mut out = Vec::with_capacity(n + 2);
    for i in 0..n {
        let (p, q) = (o[i], o[(i + 1) % n]);
        if inside(&p) {
            out.push(p);
        }
        if inside(&p) != inside(&q) && p[0] != q[0] {
            let t = p[0] / (p[0] - q[0]);
            out.push([0.0, p[1] + (q[1] - p[1]) * t]);
        }
    }
    out.dedup();
    out
}
