//! Indexes one solid file and prints the phases' times and the poses (a
//! development aid).

use std::time::Instant;
use steinitz_exact::Point;

fn main() {
    let path = std::env::args().nth(1).expect("a solid file");
    let t = Instant::now();
    let solid = steinitz_files::load(path.as_ref(), &Default::default())
        .unwrap()
        .solid;
    eprintln!("load {:?}", t.elapsed());
    let t = Instant::now();
    let mass = steinitz_pose::mass_properties(&solid, &1.into()).unwrap();
    eprintln!("mass {:?}", t.elapsed());
    let t = Instant::now();
    let _ = steinitz_solid::hull::convex_hull(solid.vertices()).unwrap();
    eprintln!("hull {:?}", t.elapsed());
    let t = Instant::now();
    let g = Point::from_rationals(&mass.centroid);
    eprintln!(
        "centroid bits {} vertex bits {}",
        g.max_bits(),
        solid.vertices()[0].max_bits()
    );
    let rest = steinitz_pose::rest(&solid, &g).unwrap();
    eprintln!("rest {:?} ({} hull faces)", t.elapsed(), rest.faces.len());
    let t = Instant::now();
    let sym = steinitz_pose::symmetry::SymmetryIndex::new(&solid);
    for f in rest.faces.iter().filter(|f| f.tip.is_none()).take(3) {
        let axis = f.plane.normal().map(Clone::clone);
        eprintln!("symmetry {}", sym.order(&solid, &g, &axis));
    }
    eprintln!("symmetry x3 {:?}", t.elapsed());
    let t = Instant::now();
    let m = steinitz_pose::index_solid("x", "x", &solid, &Default::default()).unwrap();
    eprintln!("index {:?}", t.elapsed());
    for p in &m.poses {
        println!(
            "face {} h {} margin {} p {} sym {} {:?} area {} polys {}",
            p.hull_face,
            p.height,
            p.margin,
            p.probability,
            p.symmetry,
            p.footprint.contact,
            p.footprint.area,
            p.footprint.polygons.len()
        );
    }
}
