//! The language: precedence, scoping, modules and children, control flow, comprehensions, built-in functions.
//! Expected echo lines are `OpenSCAD` 2021.01's own output for the same programs.

use steinitz_csg::Csg;
use steinitz_scad::{evaluate_str, Level, Program};

fn run(src: &str) -> Program {
    evaluate_str(src, "t.scad", &[]).unwrap_or_else(|e| panic!("{e}"))
}

fn echoes(src: &str) -> Vec<String> {
    run(src).echoes
}

fn shape(c: &Csg) -> String {
    let list = |k: &[Csg]| k.iter().map(shape).collect::<Vec<_>>().join(",");
    match c {
        Csg::Mesh(m) => format!("{}v", m.mesh.positions.len()),
        Csg::Union(k) => format!("U({})", list(k)),
        Csg::Intersection(k) => format!("I({})", list(k)),
        Csg::Difference(k) => format!("D({})", list(k)),
        Csg::Hull(k) => format!("H({})", list(k)),
        Csg::Solid(_) | Csg::Transform(..) => "?".into(),
    }
}

#[test]
fn precedence_and_operators() {
    assert_eq!(
        echoes(
            "echo(1 + 2 * 3 - 4 / 2, (1 + 2) * 3, 2 * 3 % 4, !true || true, 1 < 2 == true, -3 ^ 2, 2 ^ -1);\n\
             echo(true ? 1 : 0 ? 2 : 3, false ? 1 : false ? 2 : 3);\n\
             echo(2 ^ 3 ^ 2, -2 ^ 2);\n\
             echo(v = [1, 2, 3] * [4, 5, 6], m = [[1, 0], [0, 2]] * [[1, 2], [3, 4]], vm = [1, 2] * [[1, 2], [3, 4]]);\n\
             echo(-[1, 2], [2, 4] / 2, 6 / [2, 3], [[1, 2], [3, 4]] * [1, 1], [1, 2] + [1, 2, 3]);\n\
             echo(1 / 0 == 1 / 0, 0 / 0 == 0 / 0, \"abc\" == \"abc\", [1, [2]] == [1, [2]], undef == undef);\n\
             echo(5 % 3, -5 % 3, 2 < 3, \"a\" < \"b\", [1] == [1], 1 == true);"
        ),
        [
            "ECHO: 5, 9, 2, true, true, -9, 0.5",
            "ECHO: 1, 3",
            "ECHO: 512, -4",
            "ECHO: v = 32, m = [[1, 2], [6, 8]], vm = [7, 10]",
            "ECHO: [-1, -2], [1, 2], [3, 2], [3, 7], [2, 4]",
            "ECHO: true, false, true, true, true",
            "ECHO: 2, -2, true, true, true, false",
        ]
    );
}

#[test]
fn numbers_print_as_openscad_prints_them() {
    assert_eq!(
        echoes(
            "echo(1e-6, 1e-5, 1.5e-7, 0.000123456789, 1e5, 123456, 1234567, 1e21, 12345678901234567890, -1e-7, 2/3, 1e100, -1/0, 0/0, 99999.95, 999999.4, -0);\n\
             echo(str(1e-7), str(1e7), str(1.0), [0:2:5], \"a\\\"b\", undef, true);"
        ),
        [
            "ECHO: 1e-6, 0.00001, 1.5e-7, 0.000123457, 100000, 123456, 1.23457e+6, 1e+21, 1.23457e+19, -1e-7, 0.666667, 1e+100, -inf, nan, 99999.9, 999999, 0",
            "ECHO: \"1e-7\", \"1e+7\", \"1\", [0 : 2 : 5], \"a\"b\", undef, true",
        ]
    );
}

#[test]
fn scoping_last_assignment_wins_and_dynamic_specials() {
    let p = run("a = 1; b = a; a = 2; echo(a, b);\n\
         x = 10;\n\
         module m() { echo(x=x, fn=$fn); x = 5; echo(inner=x); }\n\
         m();\n\
         module p($fn=7) { children(); }\n\
         module q() { echo(qfn=$fn); }\n\
         p() q();\n\
         p($fn=9) q();\n\
         y = 3; module s() { y = y + 1; echo(y); } s();\n\
         $fn = 5; module t() echo($fn); t(); t($fn = 8);");
    assert_eq!(
        p.echoes,
        [
            "ECHO: 2, 2",
            // top-level assignments come first: `$fn = 5` below is already set
            "ECHO: x = 5, fn = 5",
            "ECHO: inner = 5",
            "ECHO: qfn = 7",
            "ECHO: qfn = 9",
            "ECHO: 4",
            "ECHO: 5",
            "ECHO: 8",
        ]
    );
    assert_eq!(p.warnings.len(), 1, "{:?}", p.warnings);
    assert_eq!(
        p.warnings[0].message,
        "a was assigned on line 1 but was overwritten"
    );
    assert_eq!(p.warnings[0].line, 1);
}

#[test]
fn modules_children_and_functions() {
    assert_eq!(
        echoes(
            "module kids() { echo(n=$children); children(1); children([0,2]); }\n\
             kids() { echo(\"c0\"); echo(\"c1\"); echo(\"c2\"); }\n\
             function fact(n) = n <= 1 ? 1 : n * fact(n - 1);\n\
             echo(fact(5));\n\
             function add(a, b=2) = a + b;\n\
             echo(add(1), add(1, 3), add(b=5, a=1));\n\
             module a() { echo(\"a\", $children); children(); }\n\
             module b() a() children();\n\
             b() { cube(1); sphere(1); }\n\
             f = function (x, y = 1) x * y; echo(f(3), f(3, 4));\n\
             function mk(k) = function (x) x + k; echo(mk(5)(1));\n\
             function r(n) = n == 0 ? 0 : 1 + r(n - 1); echo(r(3000));"
        ),
        [
            "ECHO: n = 3",
            "ECHO: \"c1\"",
            "ECHO: \"c0\"",
            "ECHO: \"c2\"",
            "ECHO: 120",
            "ECHO: 3, 4, 6",
            "ECHO: \"a\", 1",
            "ECHO: 3, 12",
            "ECHO: 6",
            "ECHO: 3000",
        ]
    );
}

#[test]
fn children_become_the_module_result() {
    let p = run(
        "module two() { children(0); translate([5, 0, 0]) children(1); }\n\
         two() { cube(1); sphere(1, $fn = 4); }",
    );
    assert_eq!(shape(&p.tree), "U(8v,8v)");
    let Csg::Union(k) = &p.tree else { panic!() };
    let Csg::Mesh(s) = &k[1] else { panic!() };
    assert!(
        s.mesh.positions.iter().all(|q| q[0] > 3.0),
        "the sphere was moved"
    );
}

#[test]
fn control_flow_and_comprehensions() {
    assert_eq!(
        echoes(
            "for (i = [0:2], j = [\"a\", \"b\"]) echo(i, j);\n\
             if (2 > 1) echo(\"yes\"); else echo(\"no\");\n\
             let (z = 3, w = z * 2) echo(z, w);\n\
             echo([for (a = [1, 2, 3]) let (b = a * a) if (b > 1) b else -b]);\n\
             echo([for (i = [1:3]) each [i, i * 10]]);\n\
             echo([for (s = \"ab\") s]);\n\
             echo([for (i = [0:2], j = [0:1]) [i, j]]);\n\
             echo([for (i = 0; i < 3; i = i + 1) i]);\n\
             echo([for (i = [0:0.1:0.3]) i], [0:0.5:2][2], [each [0:2]]);\n\
             echo(let(a = 2, b = a * 3) b);"
        ),
        [
            "ECHO: 0, \"a\"",
            "ECHO: 0, \"b\"",
            "ECHO: 1, \"a\"",
            "ECHO: 1, \"b\"",
            "ECHO: 2, \"a\"",
            "ECHO: 2, \"b\"",
            "ECHO: \"yes\"",
            "ECHO: 3, 6",
            "ECHO: [-1, 4, 9]",
            "ECHO: [1, 10, 2, 20, 3, 30]",
            "ECHO: [\"a\", \"b\"]",
            "ECHO: [[0, 0], [0, 1], [1, 0], [1, 1], [2, 0], [2, 1]]",
            "ECHO: [0, 1, 2]",
            "ECHO: [0, 0.1, 0.2, 0.3], 2, [0, 1, 2]",
            "ECHO: 6",
        ]
    );
}

#[test]
fn builtin_functions() {
    assert_eq!(
        echoes(
            "echo(sin(30), cos(60), tan(45), sin(90), cos(90), sin(180), atan(1), acos(-1));\n\
             echo(floor(-1.5), ceil(-1.5), abs(-2), pow(2, 10), sqrt(16), exp(0), ln(1), log(100), log(2, 8));\n\
             echo(max(1, 2, 3), min([4, 2, 8]), norm([1, 2, 2]), len(\"héllo\"));\n\
             echo(str(\"a\", 1, [2, \"b\"], true, undef), chr([72, 105]), ord(\"A\"), round(-2.5), sign(-3), atan2(1, 1), asin(0.5));\n\
             echo(lookup(-1, [[0, 1], [1, 2]]), lookup(5, [[0, 1], [1, 2]]), lookup(0.25, [[0, 0], [1, 4]]));\n\
             echo(search(\"a\", \"abca\"), search(3, [1, 2, 3]), cross([1, 0, 0], [0, 1, 0]), concat([1, 2], [[3]], \"s\"));\n\
             v = [1, 2, 3]; echo(v.x, v.z, v[5], \"abc\"[1], [[1, 2], [3, 4]][1][0], [1, 2, 3][-1], [1:3][1]);\n\
             echo(is_undef(nothing), is_num(1), is_list([]), is_string(\"\"), len([]));"
        ),
        [
            "ECHO: 0.5, 0.5, 1, 1, 0, 0, 45, 180",
            "ECHO: -2, -1, 2, 1024, 4, 1, 0, 2, 3",
            "ECHO: 3, 2, 3, 5",
            "ECHO: \"a1[2, \"b\"]trueundef\", \"Hi\", 65, -3, -1, 45, 30",
            "ECHO: 1, 2, 1",
            "ECHO: [0], [2], [0, 0, 1], [1, 2, [3], \"s\"]",
            "ECHO: 1, 3, undef, \"b\", 3, undef, 1",
            "ECHO: true, true, true, true, 0",
        ]
    );
}

#[test]
fn rands_are_seeded() {
    let a = echoes("echo(rands(0, 1, 3, 42));");
    let b = echoes("echo(rands(0, 1, 3, 42));");
    let c = echoes("echo(rands(0, 1, 3, 43));");
    assert_eq!(a, b);
    assert_ne!(a, c);
}

#[test]
fn operations_and_modifiers_shape_the_tree() {
    let p = run("difference() { cube(10); translate([1, 1, 1]) cube(2); %sphere(3); *cube(5); #cylinder(h = 1, r = 1, $fn = 6); }\n\
         intersection_for (i = [0:1]) translate([i, 0, 0]) cube(2);\n\
         hull() { cube(1); translate([3, 0, 0]) cube(1); }");
    assert_eq!(shape(&p.tree), "U(D(8v,8v,12v),I(8v,8v),H(8v,8v))");
    let root = run("cube(1); !translate([1, 0, 0]) sphere(1, $fn = 4); cube(3);");
    assert_eq!(shape(&root.tree), "8v");
}

#[test]
fn rotations_by_right_angles_are_exact() {
    fn leaves(c: &Csg, out: &mut Vec<[f64; 3]>) {
        match c {
            Csg::Mesh(m) => out.extend_from_slice(&m.mesh.positions),
            Csg::Union(k) => k.iter().for_each(|x| leaves(x, out)),
            _ => panic!(),
        }
    }
    let p = run("rotate([0, 0, 90]) cube([1, 2, 3]); rotate([90, 180, 270]) cube(1); rotate(a = 90, v = [1, 0, 0]) cube(1);");
    let mut all = Vec::new();
    leaves(&p.tree, &mut all);
    assert_eq!(all.len(), 24);
    for q in &all {
        for x in q {
            assert_eq!(*x, x.round(), "{q:?} is not on the integer grid");
        }
    }
}

#[test]
fn two_d_booleans_are_extruded_child_by_child() {
    let p = run("linear_extrude(2) difference() { square(10); translate([5, 5]) circle(2, $fn = 8); }\n\
         rotate_extrude($fn = 6) translate([4, 0]) union() { square(1); translate([0.5, 0]) square(1); }\n\
         linear_extrude(1) polygon([[0, 0], [10, 0], [10, 10], [0, 10], [2, 2], [4, 2], [4, 4]], paths = [[0, 1, 2, 3], [4, 5, 6]]);\n\
         linear_extrude(3, twist = 30) hull() { square(1); translate([3, 0]) circle(1, $fn = 4); }");
    assert_eq!(shape(&p.tree), "U(D(8v,16v),U(24v,24v),D(8v,6v),15v)");
}

#[test]
fn defines_override_top_level_assignments() {
    let p = evaluate_str(
        "size = 1; echo(size, extra);",
        "t.scad",
        &[
            ("size".into(), "[2, 3] * 2".into()),
            ("extra".into(), "\"x\"".into()),
        ],
    )
    .expect("evaluates");
    assert_eq!(p.echoes, ["ECHO: [4, 6], \"x\""]);
    let bad =
        evaluate_str("a = 1;", "t.scad", &[("a".into(), "1 +".into())]).expect_err("a bad define");
    assert!(bad.message.starts_with("Parser error"), "{bad}");
}

#[test]
fn include_and_use_resolve_relative_to_the_file() {
    let dir = steinitz_testkit::scratch("scad-include");
    std::fs::create_dir_all(dir.join("lib")).expect("folder");
    std::fs::write(
        dir.join("lib/shapes.scad"),
        "k = 7; module box() cube(k); function twice(x) = 2 * x; box();",
    )
    .expect("write");
    std::fs::write(dir.join("lib/defs.scad"), "w = 4; include <inner.scad>").expect("write");
    std::fs::write(dir.join("lib/inner.scad"), "h = w + 1;").expect("write");
    std::fs::write(
        dir.join("main.scad"),
        "use <lib/shapes.scad>\ninclude <lib/defs.scad>\necho(twice(w), h, k);\nbox();\n",
    )
    .expect("write");
    let p = steinitz_scad::evaluate_file(&dir.join("main.scad"), &[]).expect("evaluates");
    // `use` brings modules and functions, not variables, and does not instantiate the used file
    assert_eq!(p.echoes, ["ECHO: 8, 5, undef"]);
    assert_eq!(shape(&p.tree), "8v");
    let Csg::Mesh(m) = &p.tree else { panic!() };
    assert!(
        m.mesh.positions.contains(&[7.0, 7.0, 7.0]),
        "the used file's variable sizes the box"
    );
    assert_eq!(p.warnings.len(), 1, "{:?}", p.warnings);
    assert_eq!(p.warnings[0].message, "Ignoring unknown variable 'k'");
    assert_eq!(p.warnings[0].line, 3);
    let _ = std::fs::remove_dir_all(&dir);
}

#[test]
fn warnings_name_the_file_and_line() {
    let p = run("cube([1,2]);\n\
         translate(\"a\") cube(1);\n\
         foo();\n\
         polyhedron(points=[[0,0,0],[1,0,0],[0,1,0],[0,0,1]], faces=[[0,1,2],[0,1,7],[0,2,3],[1,2,3],[0,3,1]]);\n\
         union() { cube(1); square(2); }\n\
         cylinder(r=1, r1=2, h=1);\n\
         sphere(r=1, d=4);\n\
         linear_extrude(1) cube(1);\n\
         rotate_extrude() translate([-1,0]) square(2);\n\
         echo(y = undefined + 1);\n\
         sphere(1, $fs=0);\n\
         cube(1) sphere(1);\n\
         echo([5:1]);");
    let got: Vec<String> = p.warnings.iter().map(ToString::to_string).collect();
    assert_eq!(
        got,
        [
            "WARNING: Unable to convert cube(size=[1, 2], ...) parameter to a number or a vec3 of numbers in file t.scad, line 1",
            "WARNING: Unable to convert translate(\"a\") parameter to a vec3 or vec2 of numbers in file t.scad, line 2",
            "WARNING: Ignoring unknown module 'foo' in file t.scad, line 3",
            "WARNING: Point index 7 is out of bounds (from faces[1][2]) in file t.scad, line 4",
            "WARNING: Mixing 2D and 3D objects is not supported in file t.scad, line 5",
            "WARNING: Ignoring 2D child object for 3D operation in file t.scad, line 5",
            "WARNING: Cylinder parameters ambiguous in file t.scad, line 6",
            "WARNING: Ignoring radius variable 'r' as diameter 'd' is defined too. in file t.scad, line 7",
            "WARNING: Ignoring 3D child object for 2D operation (linear_extrude) in file t.scad, line 8",
            "ERROR: all points for rotate_extrude() must have the same X coordinate sign (range is -1.00 -> 1.00) in file t.scad, line 9",
            "WARNING: Ignoring unknown variable 'undefined' in file t.scad, line 10",
            "WARNING: undefined operation (undefined + number) in file t.scad, line 10",
            "WARNING: $fs too small - clamping to 0.010000 in file t.scad, line 11",
            "WARNING: module cube() does not support child modules in file t.scad, line 12",
            "DEPRECATED: Using ranges of the form [begin:end] with begin value greater than the end value is deprecated in file t.scad, line 13",
        ]
    );
    assert_eq!(p.warnings[9].level, Level::Error);
    // the face with the bad index keeps its other vertices, as in OpenSCAD: a triangle left with two is dropped
    let Csg::Union(k) = &p.tree else { panic!() };
    // unconvertible sizes and vectors fall back to OpenSCAD's defaults: two unit cubes come first
    assert_eq!(shape(&k[0]), "8v");
    let Csg::Mesh(poly) = &k[2] else { panic!() };
    assert_eq!(poly.mesh.faces.len(), 4);
    assert_eq!(poly.origin, "t.scad:4: polyhedron");
}

#[test]
fn errors_stop_with_file_line_and_column() {
    let cases: &[(&str, &str, usize, usize)] = &[
        (
            "a = 1;\ncube(1)\nb = ;\n",
            "Parser error: syntax error, unexpected '=', expecting '('",
            3,
            3,
        ),
        ("x = \"open;\n", "Unterminated string", 1, 5),
        ("/* never closed\ncube(1);", "Unterminated comment", 1, 1),
        ("a = 1 @ 2;", "syntax error: unexpected character '@'", 1, 7),
        (
            "assert(1 > 2, \"too small\");",
            "Assertion '(1 > 2)' failed: \"too small\"",
            1,
            1,
        ),
        (
            "function f(x) = f(x) + 1;\necho(f(1));",
            "Recursion detected calling function 'f'",
            1,
            18,
        ),
        (
            "module m() m();\nm();",
            "Recursion detected calling module 'm'",
            1,
            12,
        ),
        (
            "echo([for (i = [0:1e9]) i]);",
            "a range of more than 10000000 elements",
            1,
            7,
        ),
        (
            "sphere(1, $fn = 1e5);",
            "sphere would have 5000000000 vertices, more than the limit of 10000000",
            1,
            1,
        ),
    ];
    for (src, msg, line, col) in cases {
        let e = evaluate_str(src, "t.scad", &[]).expect_err(src);
        assert_eq!(
            (e.message.as_str(), e.line, e.column),
            (*msg, *line, Some(*col)),
            "{src}"
        );
        assert_eq!(e.file, "t.scad");
    }
    let deep = format!("x = {}1{};", "(".repeat(5000), ")".repeat(5000));
    let e = evaluate_str(&deep, "t.scad", &[]).expect_err("too deep");
    assert!(e.message.contains("nesting deeper than"), "{e}");
}

#[test]
fn missing_include_and_library_warn_and_go_on() {
    let p = run("include <nothere.scad>\nuse <gone.scad>\ncube(1);\n");
    let got: Vec<String> = p.warnings.iter().map(ToString::to_string).collect();
    assert_eq!(
        got,
        [
            "WARNING: Can't open include file 'nothere.scad'. in file t.scad, line 1",
            "WARNING: Can't open library 'gone.scad'. in file t.scad, line 2",
        ]
    );
    assert_eq!(shape(&p.tree), "8v");
}

#[test]
fn rotate_extrude_clips_operands_reaching_over_the_axis() {
    // the circle crosses the axis, the intersection does not: OpenSCAD accepts it, and so must the operands here
    let p = run("rotate_extrude($fn = 8) intersection() { square([2, 2]); translate([0, 1]) circle(1.5, $fn = 12); }");
    assert!(p.warnings.is_empty(), "{:?}", p.warnings);
    // 8 fragments from the x range [0, 1.5]; the square keeps 2 points off the axis, the clipped 12-gon 5
    assert_eq!(shape(&p.tree), "I(18v,42v)");
    let Csg::Intersection(k) = &p.tree else {
        panic!()
    };
    let Csg::Mesh(c) = &k[1] else { panic!() };
    // the clipped circle meets the axis: its revolution has vertices on it, none beyond the circle's reach
    assert!(c.mesh.positions.iter().any(|q| q[0] == 0.0 && q[1] == 0.0));
    assert!(c
        .mesh
        .positions
        .iter()
        .all(|q| q[0].hypot(q[1]) <= 1.5 + 1e-12));
    let e = run("rotate_extrude() translate([-1, 0]) square(2);");
    assert_eq!(e.warnings.len(), 1);
    assert_eq!(e.warnings[0].level, Level::Error);
}

#[test]
fn viewport_specials_are_defined_and_missing_files_are_errors() {
    let p = run("echo($vpr, $vpt, $vpd, $preview, $t, PI);");
    assert!(p.warnings.is_empty(), "{:?}", p.warnings);
    // what `openscad -o model.off` gives (a render, no viewport)
    assert_eq!(
        p.echoes,
        ["ECHO: [0, 0, 0], [0, 0, 0], 500, false, 0, 3.14159"]
    );
    let e = steinitz_scad::evaluate_file(std::path::Path::new("/nonexistent/model.scad"), &[])
        .expect_err("no file");
    assert!(
        e.message
            .starts_with("Can't open input file '/nonexistent/model.scad'"),
        "{e}"
    );
}
