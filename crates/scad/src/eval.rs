//! The evaluator: scopes, expressions, built-in functions and modules, and the geometry tree they build.

use std::cell::RefCell;
use std::collections::HashMap;
use std::fmt;
use std::path::{Path, PathBuf};
use std::rc::Rc;

use steinitz_csg::{Csg, MeshLeaf};

use crate::ast::{Arg, BinOp, Expr, FunctionDef, Inst, ModuleDef, Param, Scope, UnOp};
use crate::geom::{self, Mat, MeshBuilder};
use crate::lexer::{lex, Token};
use crate::parser::{parse, parse_expr};
use crate::value::Value;
use crate::{
    Level, Program, ScadError, ScadWarning, Span, MAX_CALL_DEPTH, MAX_ELEMENTS, MAX_LEAF_VERTICES,
};

/// A scope of variables, functions and modules at evaluation time.
pub struct Env {
    vars: RefCell<Vec<(String, Value)>>,
    funcs: RefCell<Vec<Rc<FunctionDef>>>,
    mods: RefCell<Vec<Rc<ModuleDef>>>,
    /// The enclosing scope (lexical).
    parent: Option<Rc<Env>>,
    /// Where `$` variables are looked up next: the caller (dynamic scope); the parent when `None`.
    dynamic: Option<Rc<Env>>,
    /// For a module's scope: its children and the scope they are instantiated in.
    children: Option<(Rc<Scope>, Rc<Env>)>,
    /// The top-level scopes of `use`d files (their functions and modules only).
    uses: RefCell<Vec<Rc<Env>>>,
}

impl fmt::Debug for Env {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        f.write_str("Env")
    }
}

impl Env {
    fn new(parent: Option<Rc<Env>>, dynamic: Option<Rc<Env>>) -> Rc<Env> {
        Rc::new(Env {
            vars: RefCell::new(Vec::new()),
            funcs: RefCell::new(Vec::new()),
            mods: RefCell::new(Vec::new()),
            parent,
            dynamic,
            children: None,
            uses: RefCell::new(Vec::new()),
        })
    }

    fn set(&self, name: &str, v: Value) {
        let mut vars = self.vars.borrow_mut();
        if let Some(slot) = vars.iter_mut().find(|(n, _)| n == name) {
            slot.1 = v;
        } else {
            vars.push((name.to_string(), v));
        }
    }

    fn local(&self, name: &str) -> Option<Value> {
        self.vars
            .borrow()
            .iter()
            .rev()
            .find(|(n, _)| n == name)
            .map(|(_, v)| v.clone())
    }
}

fn lookup_var(env: &Rc<Env>, name: &str) -> Option<Value> {
    let special = name.starts_with('$');
    let mut e = Some(env.clone());
    while let Some(cur) = e {
        if let Some(v) = cur.local(name) {
            return Some(v);
        }
        e = if special {
            cur.dynamic.clone().or_else(|| cur.parent.clone())
        } else {
            cur.parent.clone()
        };
    }
    None
}

fn lookup_fn(env: &Rc<Env>, name: &str) -> Option<(Rc<FunctionDef>, Rc<Env>)> {
    let mut e = Some(env.clone());
    while let Some(cur) = e {
        if let Some(f) = cur.funcs.borrow().iter().rev().find(|f| f.name == name) {
            return Some((f.clone(), cur.clone()));
        }
        for u in cur.uses.borrow().iter() {
            if let Some(f) = u.funcs.borrow().iter().rev().find(|f| f.name == name) {
                return Some((f.clone(), u.clone()));
            }
        }
        e = cur.parent.clone();
    }
    None
}

fn lookup_mod(env: &Rc<Env>, name: &str) -> Option<(Rc<ModuleDef>, Rc<Env>)> {
    let mut e = Some(env.clone());
    while let Some(cur) = e {
        if let Some(m) = cur.mods.borrow().iter().rev().find(|m| m.name == name) {
            return Some((m.clone(), cur.clone()));
        }
        for u in cur.uses.borrow().iter() {
            if let Some(m) = u.mods.borrow().iter().rev().find(|m| m.name == name) {
                return Some((m.clone(), u.clone()));
            }
        }
        e = cur.parent.clone();
    }
    None
}

fn find_children(env: &Rc<Env>) -> Option<(Rc<Scope>, Rc<Env>)> {
    let mut e = Some(env.clone());
    while let Some(cur) = e {
        if let Some(c) = &cur.children {
            return Some(c.clone());
        }
        e = cur.parent.clone();
    }
    None
}

/// Which operation combines the children of a node.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Op {
    /// Union.
    Union,
    /// Intersection.
    Intersection,
    /// The first child minus the others.
    Difference,
    /// Convex hull.
    Hull,
}

/// A 3-D leaf: a polyhedron in doubles.
#[derive(Clone, Debug)]
pub struct Leaf3 {
    positions: Vec<[f64; 3]>,
    faces: Vec<Vec<u32>>,
    origin: String,
    line: usize,
}

/// A 2-D leaf: a simple polygon (counter-clockwise) in doubles.
#[derive(Clone, Debug)]
pub struct Leaf2 {
    outline: Vec<[f64; 2]>,
    origin: String,
    line: usize,
}

/// The geometry an instantiation gives.
#[derive(Clone, Debug)]
pub enum Node {
    /// A polyhedron.
    Solid(Leaf3),
    /// A polygon.
    Shape(Leaf2),
    /// An operation on children; no children is the empty set, of no dimension.
    Op(Op, Vec<Node>),
}

impl Node {
    fn empty() -> Node {
        Node::Op(Op::Union, Vec::new())
    }

    fn is_empty_group(&self) -> bool {
        matches!(self, Node::Op(_, c) if c.is_empty())
    }

    fn dim(&self) -> Option<u8> {
        match self {
            Node::Solid(_) => Some(3),
            Node::Shape(_) => Some(2),
            Node::Op(_, c) => c.iter().find_map(Node::dim),
        }
    }

    fn transform(&mut self, m: &Mat) {
        match self {
            Node::Solid(l) => {
                for p in &mut l.positions {
                    *p = m.apply(*p);
                }
                let det = m.0[0][0] * (m.0[1][1] * m.0[2][2] - m.0[1][2] * m.0[2][1])
                    - m.0[0][1] * (m.0[1][0] * m.0[2][2] - m.0[1][2] * m.0[2][0])
                    + m.0[0][2] * (m.0[1][0] * m.0[2][1] - m.0[1][1] * m.0[2][0]);
                if det < 0.0 {
                    // a mirror keeps the faces outward-oriented (the import rule accepts either)
                    for f in &mut l.faces {
                        f.reverse();
                    }
                }
            }
            Node::Shape(l) => {
                for p in &mut l.outline {
                    *p = m.apply2(*p);
                }
                if geom::signed_area2(&l.outline) < 0.0 {
                    l.outline.reverse();
                }
            }
            Node::Op(_, c) => {
                for n in c {
                    n.transform(m);
                }
            }
        }
    }

    /// The x range of the 2-D result: the union of the children's for unions and hulls, the first operand's for
    /// a difference, the overlap for an intersection (an upper bound where operands cut into each other).
    fn x_extent(&self) -> Option<[f64; 2]> {
        match self {
            Node::Solid(_) => None,
            Node::Shape(l) => l.outline.iter().fold(None, |r: Option<[f64; 2]>, p| {
                Some(r.map_or([p[0], p[0]], |[a, b]| [a.min(p[0]), b.max(p[0])]))
            }),
            Node::Op(Op::Difference, c) => c.first().and_then(Node::x_extent),
            Node::Op(Op::Intersection, c) => {
                let mut r: Option<[f64; 2]> = None;
                for k in c {
                    let e = k.x_extent()?;
                    r = Some(r.map_or(e, |[a, b]| [a.max(e[0]), b.min(e[1])]));
                }
                r.filter(|[a, b]| a <= b)
            }
            Node::Op(_, c) => c.iter().filter_map(Node::x_extent).fold(None, |r, e| {
                Some(r.map_or(e, |[a, b]: [f64; 2]| [a.min(e[0]), b.max(e[1])]))
            }),
        }
    }

    fn points2(&self, out: &mut Vec<[f64; 2]>) {
        match self {
            Node::Solid(_) => {}
            Node::Shape(l) => out.extend_from_slice(&l.outline),
            Node::Op(_, c) => {
                for n in c {
                    n.points2(out);
                }
            }
        }
    }

    /// The bounding box, as `[min, max]`; for a difference the first child's, for an intersection the overlap of
    /// the children's.
    fn bbox(&self) -> Option<[[f64; 3]; 2]> {
        let of = |ps: &mut dyn Iterator<Item = [f64; 3]>| {
            let mut b: Option<[[f64; 3]; 2]> = None;
            for p in ps {
                let bb = b.get_or_insert([p, p]);
                for i in 0..3 {
                    bb[0][i] = bb[0][i].min(p[i]);
                    bb[1][i] = bb[1][i].max(p[i]);
                }
            }
            b
        };
        match self {
            Node::Solid(l) => of(&mut l.positions.iter().copied()),
            Node::Shape(l) => of(&mut l.outline.iter().map(|p| [p[0], p[1], 0.0])),
            Node::Op(Op::Difference, c) => c.first().and_then(Node::bbox),
            Node::Op(Op::Intersection, c) => {
                let mut b: Option<[[f64; 3]; 2]> = None;
                for n in c {
                    let nb = n.bbox()?;
                    b = Some(match b {
                        None => nb,
                        Some(o) => [
                            [0, 1, 2].map(|i| o[0][i].max(nb[0][i])),
                            [0, 1, 2].map(|i| o[1][i].min(nb[1][i])),
                        ],
                    });
                }
                b
            }
            Node::Op(_, c) => {
                let bs: Vec<[[f64; 3]; 2]> = c.iter().filter_map(Node::bbox).collect();
                of(&mut bs.iter().flat_map(|b| [b[0], b[1]]))
            }
        }
    }
}

fn union_of(mut nodes: Vec<Node>) -> Node {
    nodes.retain(|n| !n.is_empty_group());
    if nodes.len() == 1 {
        nodes.pop().unwrap_or_else(Node::empty)
    } else {
        Node::Op(Op::Union, nodes)
    }
}

/// Evaluated arguments: positional and named.
type Args = Vec<(Option<String>, Value)>;

/// Arguments bound to a built-in's parameter names (and any `$` names given).
struct Bound(HashMap<String, Value>);

impl Bound {
    fn get(&self, k: &str) -> Value {
        self.0.get(k).cloned().unwrap_or(Value::Undef)
    }
    fn num(&self, k: &str) -> Option<f64> {
        self.0.get(k).and_then(Value::num)
    }
    fn has(&self, k: &str) -> bool {
        self.0.get(k).is_some_and(|v| !matches!(v, Value::Undef))
    }
}

pub(crate) struct Ev {
    /// Display name and folder of every file read.
    files: RefCell<Vec<(String, PathBuf)>>,
    warnings: Vec<ScadWarning>,
    echoes: Vec<String>,
    depth: usize,
    root: Option<Node>,
    includes: usize,
    /// Whether the top-level 2-D object has been warned about.
    warned_2d: bool,
    pub(crate) rng: u64,
}

/// Evaluates a program in a thread with a deep stack, so that the call-depth limit, not the stack, bounds recursion.
pub fn run(
    source: String,
    name: String,
    dir: PathBuf,
    defines: Vec<(String, String)>,
) -> Result<Program, ScadError> {
    let worker = std::thread::Builder::new()
        .name("scad-eval".into())
        .stack_size(1 << 30)
        .spawn(move || run_here(&source, &name, dir, &defines));
    match worker {
        Ok(h) => h.join().unwrap_or_else(|_| {
            Err(ScadError::new(
                "",
                0,
                None,
                "internal error: the evaluator stopped".into(),
            ))
        }),
        Err(e) => Err(ScadError::new(
            "",
            0,
            None,
            format!("cannot start the evaluator: {e}"),
        )),
    }
}

fn run_here(
    source: &str,
    name: &str,
    dir: PathBuf,
    defines: &[(String, String)],
) -> Result<Program, ScadError> {
    let mut ev = Ev {
        files: RefCell::new(vec![(name.to_string(), dir)]),
        warnings: Vec::new(),
        echoes: Vec::new(),
        depth: 0,
        root: None,
        includes: 0,
        warned_2d: false,
        rng: 0x853c_49e6_748f_ea9b,
    };
    let toks = lex(source, name, 0)?;
    let mut parsed = ev.parse_tokens(toks)?;
    for (k, v) in defines {
        let id = ev.add_file("-D", PathBuf::from("."));
        let toks = lex(v, &format!("-D {k}"), id)?;
        let files = &ev.files;
        let e = parse_expr(toks, &|i| files.borrow()[i as usize].0.clone())?;
        let scope = &mut parsed.scope;
        if let Some(a) = scope.assignments.iter_mut().find(|a| a.name == *k) {
            a.expr = e;
        } else {
            scope.assignments.push(crate::ast::Assignment {
                name: k.clone(),
                expr: e,
                span: Span::new(id, 0, 0),
            });
        }
    }
    let builtin = Env::new(None, None);
    for (k, v) in [
        ("$fn", Value::Num(0.0)),
        ("$fa", Value::Num(12.0)),
        ("$fs", Value::Num(2.0)),
        ("$t", Value::Num(0.0)),
        ("$preview", Value::Bool(false)),
        ("$vpr", Value::vector(vec![Value::Num(0.0); 3])),
        ("$vpt", Value::vector(vec![Value::Num(0.0); 3])),
        ("$vpd", Value::Num(500.0)),
        ("$parent_modules", Value::Num(0.0)),
        ("$children", Value::Num(0.0)),
        ("PI", Value::Num(std::f64::consts::PI)),
    ] {
        builtin.set(k, v);
    }
    let top = Env::new(Some(builtin.clone()), None);
    ev.load_uses(&parsed.uses, &top, &builtin, 0)?;
    let scope = Rc::new(parsed.scope);
    let nodes = ev.eval_scope(&scope, &top)?;
    let node = ev.root.take().unwrap_or_else(|| union_of(nodes));
    let tree = ev.csg_of(node, true);
    Ok(Program {
        tree,
        warnings: ev.warnings,
        echoes: ev.echoes,
    })
}

fn n(x: f64) -> Value {
    Value::Num(x)
}

impl Ev {
    fn add_file(&self, name: &str, dir: PathBuf) -> u32 {
        let mut f = self.files.borrow_mut();
        f.push((name.to_string(), dir));
        (f.len() - 1) as u32
    }

    fn file_name(&self, id: u32) -> String {
        self.files.borrow()[id as usize].0.clone()
    }

    pub(crate) fn warn(&mut self, span: Span, msg: String) {
        let file = self.file_name(span.file);
        self.warnings
            .push(ScadWarning::new(&file, span.line as usize, None, msg));
    }

    fn error_msg(&mut self, span: Span, msg: String) {
        let file = self.file_name(span.file);
        let mut w = ScadWarning::new(&file, span.line as usize, None, msg);
        w.level = Level::Error;
        self.warnings.push(w);
    }

    fn deprecated(&mut self, span: Span, msg: String) {
        let file = self.file_name(span.file);
        let mut w = ScadWarning::new(&file, span.line as usize, None, msg);
        w.level = Level::Deprecated;
        self.warnings.push(w);
    }

    pub(crate) fn fatal(&self, span: Span, msg: String) -> ScadError {
        ScadError::new(
            &self.file_name(span.file),
            span.line as usize,
            Some(span.col as usize),
            msg,
        )
    }

    /// Finds `path` relative to the folder of file `from`, then along `OPENSCADPATH`.
    fn resolve(&self, path: &str, from: u32) -> Option<PathBuf> {
        let base = self.files.borrow()[from as usize].1.clone();
        let mut cands = vec![base.join(path)];
        if let Some(p) = std::env::var_os("OPENSCADPATH") {
            cands.extend(std::env::split_paths(&p).map(|d| d.join(path)));
        }
        cands.into_iter().find(|c| c.is_file())
    }

    fn parse_tokens(&mut self, toks: Vec<Token>) -> Result<crate::parser::ParsedFile, ScadError> {
        let files = &self.files;
        let includes = &mut self.includes;
        let mut warnings = Vec::new();
        let mut include_warnings = Vec::new();
        let resolve = |path: &str, from: u32| -> Option<PathBuf> {
            let base = files.borrow()[from as usize].1.clone();
            let mut cands = vec![base.join(path)];
            if let Some(p) = std::env::var_os("OPENSCADPATH") {
                cands.extend(std::env::split_paths(&p).map(|d| d.join(path)));
            }
            cands.into_iter().find(|c| c.is_file())
        };
        let mut include = |path: &str, span: Span| -> Result<Vec<Token>, ScadError> {
            let here = files.borrow()[span.file as usize].0.clone();
            *includes += 1;
            if *includes > 10_000 {
                return Err(ScadError::new(
                    &here,
                    span.line as usize,
                    Some(span.col as usize),
                    "more than 10000 include statements (does a file include itself?)".into(),
                ));
            }
            let Some(full) = resolve(path, span.file) else {
                include_warnings.push(ScadWarning::new(
                    &here,
                    span.line as usize,
                    Some(span.col as usize),
                    format!("Can't open include file '{path}'."),
                ));
                return Ok(Vec::new());
            };
            let text = crate::read_source(&full).map_err(|e| {
                ScadError::new(
                    &here,
                    span.line as usize,
                    Some(span.col as usize),
                    format!("Can't open include file '{path}': {e}"),
                )
            })?;
            let name = full.display().to_string();
            let id = {
                let mut f = files.borrow_mut();
                f.push((
                    name.clone(),
                    full.parent().map(Path::to_path_buf).unwrap_or_default(),
                ));
                (f.len() - 1) as u32
            };
            let mut toks = lex(&text, &name, id)?;
            toks.pop(); // the end token
            Ok(toks)
        };
        let parsed = parse(
            toks,
            &|i| files.borrow()[i as usize].0.clone(),
            &mut include,
            &mut warnings,
        )?;
        self.warnings.extend(include_warnings);
        self.warnings.extend(warnings);
        Ok(parsed)
    }

    fn load_uses(
        &mut self,
        uses: &[(String, Span)],
        into: &Rc<Env>,
        builtin: &Rc<Env>,
        level: usize,
    ) -> Result<(), ScadError> {
        if level > 64 {
            return Ok(());
        }
        for (path, span) in uses {
            let Some(full) = self.resolve(path, span.file) else {
                self.warn(*span, format!("Can't open library '{path}'."));
                continue;
            };
            let text = crate::read_source(&full)
                .map_err(|e| self.fatal(*span, format!("Can't open library '{path}': {e}")))?;
            let name = full.display().to_string();
            let id = self.add_file(
                &name,
                full.parent().map(Path::to_path_buf).unwrap_or_default(),
            );
            let toks = lex(&text, &name, id)?;
            let parsed = self.parse_tokens(toks)?;
            let env = Env::new(Some(builtin.clone()), None);
            self.load_uses(&parsed.uses, &env, builtin, level + 1)?;
            let scope = Rc::new(parsed.scope);
            self.declare(&scope, &env);
            self.assign(&scope, &env)?;
            into.uses.borrow_mut().push(env);
        }
        Ok(())
    }

    fn declare(&mut self, scope: &Scope, env: &Rc<Env>) {
        env.funcs
            .borrow_mut()
            .extend(scope.functions.iter().cloned());
        env.mods.borrow_mut().extend(scope.modules.iter().cloned());
    }

    fn assign(&mut self, scope: &Scope, env: &Rc<Env>) -> Result<(), ScadError> {
        for a in &scope.assignments {
            let v = self.eval(&a.expr, env)?;
            env.set(&a.name, v);
        }
        Ok(())
    }

    /// Declares, assigns, then instantiates everything in `scope`, in `env`.
    fn eval_scope(&mut self, scope: &Rc<Scope>, env: &Rc<Env>) -> Result<Vec<Node>, ScadError> {
        self.declare(scope, env);
        self.assign(scope, env)?;
        let mut out = Vec::new();
        for inst in &scope.insts {
            out.push(self.eval_inst(inst, env)?);
        }
        Ok(out)
    }

    fn child_env(env: &Rc<Env>) -> Rc<Env> {
        Env::new(Some(env.clone()), None)
    }

    fn eval_args(&mut self, args: &[Arg], env: &Rc<Env>) -> Result<Args, ScadError> {
        args.iter()
            .map(|a| Ok((a.name.clone(), self.eval(&a.expr, env)?)))
            .collect()
    }

    fn bind(&mut self, params: &[&str], args: &Args, span: Span, what: &str) -> Bound {
        self.bind_limited(params, params.len(), args, span, what)
    }

    /// Binds arguments to `params`, of which only the first `positional` can be given by position.
    fn bind_limited(
        &mut self,
        params: &[&str],
        positional: usize,
        args: &Args,
        span: Span,
        what: &str,
    ) -> Bound {
        let mut m = HashMap::new();
        let mut pos = 0;
        for (name, v) in args {
            if let Some(k) = name {
                if !k.starts_with('$') && !params.contains(&k.as_str()) {
                    self.warn(
                        span,
                        format!("{what}: variable {k} not specified as parameter"),
                    );
                }
                m.insert(k.clone(), v.clone());
            } else {
                if let Some(p) = params[..positional].get(pos) {
                    m.entry((*p).to_string()).or_insert_with(|| v.clone());
                } else {
                    self.warn(span, format!("{what}: too many unnamed arguments supplied"));
                }
                pos += 1;
            }
        }
        Bound(m)
    }

    /// `assert(condition, message)`: stops with `OpenSCAD`'s message when the condition is false.
    fn check_assert(&mut self, args: &[Arg], env: &Rc<Env>, span: Span) -> Result<(), ScadError> {
        let a = self.eval_args(args, env)?;
        let b = self.bind(&["condition", "message"], &a, span, "assert");
        if b.get("condition").truthy() {
            return Ok(());
        }
        let cond = args
            .iter()
            .find(|x| x.name.as_deref() == Some("condition"))
            .or_else(|| args.iter().find(|x| x.name.is_none()))
            .map_or_else(|| "undef".to_string(), |x| x.expr.to_string());
        let msg = match b.get("message") {
            Value::Undef => String::new(),
            m => format!(": {}", m.to_echo()),
        };
        Err(self.fatal(span, format!("Assertion '{cond}' failed{msg}")))
    }

    fn depth_in(&mut self, span: Span, what: &str) -> Result<(), ScadError> {
        self.depth += 1;
        if self.depth > MAX_CALL_DEPTH {
            return Err(self.fatal(span, format!("Recursion detected calling {what}")));
        }
        Ok(())
    }

    #[allow(clippy::too_many_lines)]
    fn eval_inst(&mut self, inst: &Inst, env: &Rc<Env>) -> Result<Node, ScadError> {
        let (node, modifiers) = match inst {
            Inst::If {
                cond,
                then,
                otherwise,
                modifiers,
                ..
            } => {
                let c = self.eval(cond, env)?;
                let node = if c.truthy() {
                    union_of(self.eval_scope(then, &Self::child_env(env))?)
                } else if let Some(o) = otherwise {
                    union_of(self.eval_scope(o, &Self::child_env(env))?)
                } else {
                    Node::empty()
                };
                (node, *modifiers)
            }
            Inst::Call {
                name,
                args,
                children,
                modifiers,
                span,
            } => {
                self.depth_in(*span, &format!("module '{name}'"))?;
                let node = self.call_module(name, args, children, *span, env);
                self.depth -= 1;
                (node?, *modifiers)
            }
        };
        if modifiers.background {
            return Ok(Node::empty());
        }
        if modifiers.root && self.root.is_none() {
            self.root = Some(node.clone());
        }
        Ok(node)
    }

    #[allow(clippy::too_many_lines)]
    fn call_module(
        &mut self,
        name: &str,
        args: &[Arg],
        children: &Rc<Scope>,
        span: Span,
        env: &Rc<Env>,
    ) -> Result<Node, ScadError> {
        if let Some((def, def_env)) = lookup_mod(env, name) {
            return self.call_user_module(&def, &def_env, args, children, span, env);
        }
        // control structures bind their own variables
        match name {
            "for" | "intersection_for" => {
                let mut items = Vec::new();
                self.for_loop(args, 0, &Self::child_env(env), children, span, &mut items)?;
                return Ok(if name == "for" {
                    union_of(items)
                } else if items.is_empty() {
                    Node::empty()
                } else {
                    self.combine(Op::Intersection, items, span)
                });
            }
            "let" => {
                let e = Self::child_env(env);
                for a in args {
                    let v = self.eval(&a.expr, &e)?;
                    if let Some(k) = &a.name {
                        e.set(k, v);
                    }
                }
                return Ok(union_of(self.eval_scope(children, &e)?));
            }
            "assert" => {
                self.check_assert(args, env, span)?;
                return Ok(union_of(self.eval_scope(children, &Self::child_env(env))?));
            }
            "echo" => {
                let a = self.eval_args(args, env)?;
                self.echo(&a);
                return Ok(union_of(self.eval_scope(children, &Self::child_env(env))?));
            }
            "children" => {
                let a = self.eval_args(args, env)?;
                return self.children(&a, span, env);
            }
            _ => {}
        }
        let a = self.eval_args(args, env)?;
        // the children see the `$` variables given to the module
        let cenv = Self::child_env(env);
        for (k, v) in &a {
            if let Some(k) = k.as_ref().filter(|k| k.starts_with('$')) {
                cenv.set(k, v.clone());
            }
        }
        let primitive = matches!(
            name,
            "cube"
                | "sphere"
                | "cylinder"
                | "polyhedron"
                | "square"
                | "circle"
                | "polygon"
                | "import"
        );
        if primitive {
            if !children.is_empty() {
                self.warn(
                    span,
                    format!("module {name}() does not support child modules"),
                );
            }
            return self.primitive(name, &a, span, &cenv);
        }
        let known = matches!(
            name,
            "union"
                | "difference"
                | "intersection"
                | "hull"
                | "group"
                | "render"
                | "color"
                | "translate"
                | "rotate"
                | "scale"
                | "mirror"
                | "multmatrix"
                | "resize"
                | "linear_extrude"
                | "rotate_extrude"
                | "minkowski"
                | "offset"
                | "projection"
                | "surface"
                | "text"
        );
        if !known {
            self.warn(span, format!("Ignoring unknown module '{name}'"));
            return Ok(Node::empty());
        }
        let kids = self.eval_scope(children, &cenv)?;
        Ok(match name {
            "union" | "group" | "render" | "color" => self.combine(Op::Union, kids, span),
            "difference" => self.combine(Op::Difference, kids, span),
            "intersection" => self.combine(Op::Intersection, kids, span),
            "hull" => self.combine(Op::Hull, kids, span),
            "translate" | "rotate" | "scale" | "mirror" | "multmatrix" => {
                let m = self.transform_matrix(name, &a, span);
                let mut node = self.combine(Op::Union, kids, span);
                if let Some(m) = m {
                    node.transform(&m);
                }
                node
            }
            "resize" => self.resize(&a, kids, span),
            "linear_extrude" => self.linear_extrude(&a, kids, span, &cenv),
            "rotate_extrude" => self.rotate_extrude(&a, kids, span, &cenv),
            _ => {
                self.warn(
                    span,
                    format!("{name}() is not supported; its result is left out"),
                );
                Node::empty()
            }
        })
    }

    fn call_user_module(
        &mut self,
        def: &Rc<ModuleDef>,
        def_env: &Rc<Env>,
        args: &[Arg],
        children: &Rc<Scope>,
        span: Span,
        env: &Rc<Env>,
    ) -> Result<Node, ScadError> {
        let a = self.eval_args(args, env)?;
        let menv = Rc::new(Env {
            vars: RefCell::new(Vec::new()),
            funcs: RefCell::new(Vec::new()),
            mods: RefCell::new(Vec::new()),
            parent: Some(def_env.clone()),
            dynamic: Some(env.clone()),
            children: Some((children.clone(), env.clone())),
            uses: RefCell::new(Vec::new()),
        });
        menv.set("$children", n(children.insts.len() as f64));
        self.bind_params(
            &def.params,
            &a,
            &menv,
            span,
            &format!("module {}", def.name),
        )?;
        let nodes = self.eval_scope_ref(&def.body, &menv)?;
        Ok(union_of(nodes))
    }

    fn eval_scope_ref(&mut self, scope: &Scope, env: &Rc<Env>) -> Result<Vec<Node>, ScadError> {
        self.declare(scope, env);
        self.assign(scope, env)?;
        let mut out = Vec::new();
        for inst in &scope.insts {
            out.push(self.eval_inst(inst, env)?);
        }
        Ok(out)
    }

    /// Binds call arguments to declared parameters in `env`: positional in order, named by name, defaults
    /// evaluated in `env` for the rest.
    fn bind_params(
        &mut self,
        params: &[Param],
        args: &Args,
        env: &Rc<Env>,
        span: Span,
        what: &str,
    ) -> Result<(), ScadError> {
        let mut given: Vec<Option<Value>> = vec![None; params.len()];
        let mut pos = 0;
        for (name, v) in args {
            if let Some(k) = name {
                if let Some(i) = params.iter().position(|p| p.name == *k) {
                    given[i] = Some(v.clone());
                } else if k.starts_with('$') {
                    env.set(k, v.clone());
                } else {
                    self.warn(
                        span,
                        format!("{what}: variable {k} not specified as parameter"),
                    );
                }
            } else {
                if pos < params.len() {
                    if given[pos].is_none() {
                        given[pos] = Some(v.clone());
                    }
                } else {
                    self.warn(span, format!("{what}: too many unnamed arguments supplied"));
                }
                pos += 1;
            }
        }
        for (p, g) in params.iter().zip(given) {
            let v = match (g, &p.default) {
                (Some(v), _) => v,
                (None, Some(d)) => self.eval(d, env)?,
                (None, None) => Value::Undef,
            };
            env.set(&p.name, v);
        }
        Ok(())
    }

    fn children(&mut self, a: &Args, span: Span, env: &Rc<Env>) -> Result<Node, ScadError> {
        let Some((scope, cenv)) = find_children(env) else {
            return Ok(Node::empty());
        };
        let count = scope.insts.len();
        let which: Vec<usize> = match a.first().map(|(_, v)| v.clone()) {
            None => (0..count).collect(),
            Some(Value::Num(i)) => {
                if i >= 0.0 && (i as usize) < count {
                    vec![i as usize]
                } else {
                    self.warn(
                        span,
                        format!(
                            "Children index ({}) out of bounds ({count} children)",
                            crate::value::fmt_num(i)
                        ),
                    );
                    Vec::new()
                }
            }
            Some(Value::Vector(v)) => v
                .iter()
                .filter_map(Value::num)
                .filter(|&i| i >= 0.0 && (i as usize) < count)
                .map(|i| i as usize)
                .collect(),
            Some(Value::Range(b, s, e)) => range_iter(b, s, e)
                .filter(|&i| i >= 0.0 && (i as usize) < count)
                .map(|i| i as usize)
                .collect(),
            Some(v) => {
                self.warn(
                    span,
                    format!(
                        "children() argument {} is not a number, vector or range",
                        v.to_echo()
                    ),
                );
                Vec::new()
            }
        };
        // the children are evaluated where they were written, seeing this module's `$` variables
        let e = Env::new(Some(cenv), Some(env.clone()));
        self.declare(&scope, &e);
        self.assign(&scope, &e)?;
        let mut out = Vec::new();
        for i in which {
            out.push(self.eval_inst(&scope.insts[i], &e)?);
        }
        Ok(union_of(out))
    }

    fn for_loop(
        &mut self,
        args: &[Arg],
        k: usize,
        env: &Rc<Env>,
        children: &Rc<Scope>,
        span: Span,
        out: &mut Vec<Node>,
    ) -> Result<(), ScadError> {
        if k == args.len() {
            let e = Self::child_env(env);
            out.push(union_of(self.eval_scope(children, &e)?));
            return Ok(());
        }
        let v = self.eval(&args[k].expr, env)?;
        let name = args[k].name.clone().unwrap_or_default();
        let values: Vec<Value> = match v {
            Value::Range(b, s, e) => {
                let count = range_count(b, s, e);
                if count >= 10_000 {
                    self.warn(
                        span,
                        format!(
                            "Bad range parameter in for statement: too many elements ({count})"
                        ),
                    );
                    return Ok(());
                }
                range_iter(b, s, e).map(n).collect()
            }
            Value::Vector(v) => v.as_ref().clone(),
            Value::Str(s) => s
                .chars()
                .map(|c| Value::Str(c.to_string().into()))
                .collect(),
            Value::Undef => Vec::new(),
            other => vec![other],
        };
        for v in values {
            let e = Self::child_env(env);
            e.set(&name, v);
            self.for_loop(args, k + 1, &e, children, span, out)?;
        }
        Ok(())
    }

    fn echo(&mut self, a: &Args) {
        let parts: Vec<String> = a
            .iter()
            .map(|(k, v)| match k {
                Some(k) => format!("{k} = {}", v.to_echo()),
                None => v.to_echo(),
            })
            .collect();
        self.echoes.push(format!("ECHO: {}", parts.join(", ")));
    }

    /// Combines children of one dimension (the first child's); children of the other are dropped with a warning.
    fn combine(&mut self, op: Op, kids: Vec<Node>, span: Span) -> Node {
        let dim = kids.iter().find_map(Node::dim);
        let mut keep = Vec::with_capacity(kids.len());
        for (i, k) in kids.into_iter().enumerate() {
            match k.dim() {
                Some(d) if Some(d) != dim => {
                    self.warn(span, "Mixing 2D and 3D objects is not supported".into());
                    let (child, parent) = if d == 2 { ("2D", "3D") } else { ("3D", "2D") };
                    self.warn(
                        span,
                        format!("Ignoring {child} child object for {parent} operation"),
                    );
                }
                None if op != Op::Difference || i > 0 => {
                    if op == Op::Intersection {
                        keep.push(k);
                    }
                }
                _ => keep.push(k),
            }
        }
        match op {
            Op::Union => union_of(keep),
            Op::Difference if keep.first().is_none_or(Node::is_empty_group) => Node::empty(),
            _ if keep.len() == 1 => keep.pop().unwrap_or_else(Node::empty),
            _ => Node::Op(op, keep),
        }
    }

    fn special(&self, env: &Rc<Env>, name: &str) -> f64 {
        lookup_var(env, name)
            .and_then(|v| v.num())
            .unwrap_or(match name {
                "$fa" => 12.0,
                "$fs" => 2.0,
                _ => 0.0,
            })
    }

    /// `$fn`, `$fs`, `$fa` as `OpenSCAD` reads them for a primitive, clamping `$fs` and `$fa` to 0.01.
    fn fn_fs_fa(&mut self, env: &Rc<Env>, span: Span) -> (f64, f64, f64) {
        let fn_ = self.special(env, "$fn");
        let mut fs = self.special(env, "$fs");
        let mut fa = self.special(env, "$fa");
        if fs < 0.01 {
            self.warn(span, "$fs too small - clamping to 0.010000".into());
            fs = 0.01;
        }
        if fa < 0.01 {
            self.warn(span, "$fa too small - clamping to 0.010000".into());
            fa = 0.01;
        }
        (fn_, fs, fa)
    }

    fn origin(&self, span: Span, what: &str) -> String {
        format!("{}:{}: {what}", self.file_name(span.file), span.line)
    }

    fn solid(&self, b: MeshBuilder, span: Span, what: &str) -> Node {
        if b.faces.is_empty() {
            return Node::empty();
        }
        Node::Solid(Leaf3 {
            positions: b.positions,
            faces: b.faces,
            origin: self.origin(span, what),
            line: span.line as usize,
        })
    }

    fn shape(&self, mut outline: Vec<[f64; 2]>, span: Span, what: &str) -> Node {
        if outline.len() < 3 {
            return Node::empty();
        }
        if geom::signed_area2(&outline) < 0.0 {
            outline.reverse();
        }
        Node::Shape(Leaf2 {
            outline,
            origin: self.origin(span, what),
            line: span.line as usize,
        })
    }

    fn check_fragments(&self, count: u64, span: Span, what: &str) -> Result<(), ScadError> {
        if count > MAX_LEAF_VERTICES {
            return Err(self.fatal(
                span,
                format!("{what} would have {count} vertices, more than the limit of {MAX_LEAF_VERTICES}"),
            ));
        }
        Ok(())
    }

    /// `OpenSCAD`'s `lookup_radius`: the diameter wins over the radius, with a warning when both are given.
    fn radius(&mut self, b: &Bound, d: &str, r: &str, span: Span) -> Option<f64> {
        let rv = b.num(r);
        if let Some(dv) = b.num(d) {
            if rv.is_some() {
                self.warn(
                    span,
                    format!("Ignoring radius variable '{r}' as diameter '{d}' is defined too."),
                );
            }
            return Some(dv / 2.0);
        }
        rv
    }

    #[allow(clippy::too_many_lines)]
    fn primitive(
        &mut self,
        name: &str,
        a: &Args,
        span: Span,
        env: &Rc<Env>,
    ) -> Result<Node, ScadError> {
        let params: &[&str] = match name {
            "cube" | "square" => &["size", "center"],
            "sphere" | "circle" => &["r", "d"],
            "cylinder" => &["h", "r1", "r2", "center", "r", "d", "d1", "d2"],
            "polyhedron" => &["points", "faces", "convexity", "triangles"],
            "polygon" => &["points", "paths", "convexity"],
            _ => &["file", "convexity", "layer", "origin", "scale"],
        };
        // `sphere(d=...)` and the like: only the first parameters are positional
        let positional = match name {
            "sphere" | "circle" => 1,
            "cylinder" => 4,
            _ => params.len(),
        };
        let b = self.bind_limited(params, positional, a, span, name);
        let (fn_, fs, fa) = self.fn_fs_fa(env, span);
        let center = matches!(b.get("center"), Value::Bool(true));
        let mut mb = MeshBuilder::default();
        match name {
            "cube" | "square" => {
                let dims = if name == "cube" { 3 } else { 2 };
                let size = b.get("size");
                let s: Vec<f64> = match &size {
                    Value::Undef => vec![1.0; dims],
                    Value::Num(x) => vec![*x; dims],
                    v => {
                        if let Some(s) = v.nums(dims, true) {
                            s
                        } else {
                            let kind = if dims == 3 { "vec3" } else { "vec2" };
                            self.warn(span, format!("Unable to convert {name}(size={}, ...) parameter to a number or a {kind} of numbers", size.to_echo()));
                            vec![1.0; dims]
                        }
                    }
                };
                // unchecked ranges, as OpenSCAD by default: an empty object, silently
                if s.iter().any(|x| !(x.is_finite() && *x > 0.0)) {
                    return Ok(Node::empty());
                }
                if dims == 3 {
                    geom::cube(&mut mb, [s[0], s[1], s[2]], center);
                    return Ok(self.solid(mb, span, "cube"));
                }
                let (x1, y1) = if center {
                    (-s[0] / 2.0, -s[1] / 2.0)
                } else {
                    (0.0, 0.0)
                };
                let (x2, y2) = if center {
                    (s[0] / 2.0, s[1] / 2.0)
                } else {
                    (s[0], s[1])
                };
                Ok(self.shape(vec![[x1, y1], [x2, y1], [x2, y2], [x1, y2]], span, "square"))
            }
            "sphere" | "circle" => {
                let r = self.radius(&b, "d", "r", span).unwrap_or(1.0);
                if !(r.is_finite() && r > 0.0) {
                    return Ok(Node::empty());
                }
                let f = geom::fragments(r, fn_, fs, fa);
                if name == "circle" {
                    self.check_fragments(f, span, "circle")?;
                    return Ok(self.shape(geom::circle_points(r, f), span, "circle"));
                }
                self.check_fragments(f.saturating_mul(f.div_ceil(2)), span, "sphere")?;
                geom::sphere(&mut mb, r, f);
                Ok(self.solid(mb, span, "sphere"))
            }
            "cylinder" => {
                let h = b.num("h").unwrap_or(1.0);
                let r = self.radius(&b, "d", "r", span);
                let r1v = self.radius(&b, "d1", "r1", span);
                let r2v = self.radius(&b, "d2", "r2", span);
                if r.is_some() && (r1v.is_some() || r2v.is_some()) {
                    self.warn(span, "Cylinder parameters ambiguous".into());
                }
                let r1 = r1v.or(r).unwrap_or(1.0);
                let r2 = r2v.or(r).unwrap_or(1.0);
                // OpenSCAD checks ranges only when asked (--check-parameter-ranges): an empty object, silently
                if !(h.is_finite() && h > 0.0)
                    || r1 < 0.0
                    || r2 < 0.0
                    || (r1 == 0.0 && r2 == 0.0)
                    || !r1.is_finite()
                    || !r2.is_finite()
                {
                    return Ok(Node::empty());
                }
                let f = geom::fragments(r1.max(r2), fn_, fs, fa);
                self.check_fragments(f.saturating_mul(2), span, "cylinder")?;
                geom::cylinder(&mut mb, h, r1, r2, center, f);
                Ok(self.solid(mb, span, "cylinder"))
            }
            "polyhedron" => self.polyhedron(&b, span),
            "polygon" => self.polygon(&b, span),
            _ => Ok(self.import(&b, span)),
        }
    }

    fn polyhedron(&mut self, b: &Bound, span: Span) -> Result<Node, ScadError> {
        let mut faces = b.get("faces");
        if matches!(faces, Value::Undef) {
            faces = b.get("triangles");
            if !matches!(faces, Value::Undef) {
                self.deprecated(span, "polyhedron(triangles=[]) will be removed in future releases. Use polyhedron(faces=[]) instead.".into());
            }
        }
        let points = b.get("points");
        let pts = points.list().unwrap_or(&[]);
        let mut mb = MeshBuilder::default();
        for (fi, face) in faces.list().unwrap_or(&[]).iter().enumerate() {
            let mut poly = Vec::new();
            for (pi, idx) in face.list().unwrap_or(&[]).iter().enumerate() {
                let i = idx.num().unwrap_or(-1.0);
                if i >= 0.0 && (i as usize) < pts.len() {
                    let i = i as usize;
                    let Some(p) = point3(&pts[i]) else {
                        self.error_msg(
                            span,
                            format!(
                                "Unable to convert points[{i}] = {} to a vec3 of numbers",
                                pts[i].to_echo()
                            ),
                        );
                        return Ok(Node::empty());
                    };
                    poly.push(p);
                } else {
                    self.warn(
                        span,
                        format!(
                            "Point index {} is out of bounds (from faces[{fi}][{pi}])",
                            idx.to_echo()
                        ),
                    );
                }
            }
            // OpenSCAD lists faces clockwise seen from outside; stored counter-clockwise as its PolySet does
            poly.reverse();
            mb.face(&poly);
        }
        Ok(self.solid(mb, span, "polyhedron"))
    }

    fn polygon(&mut self, b: &Bound, span: Span) -> Result<Node, ScadError> {
        let points = b.get("points");
        let mut pts = Vec::new();
        for (i, v) in points.list().unwrap_or(&[]).iter().enumerate() {
            match v.nums(2, false) {
                Some(p) if p[0].is_finite() && p[1].is_finite() => pts.push([p[0], p[1]]),
                _ => {
                    self.error_msg(
                        span,
                        format!(
                            "Unable to convert points[{i}] = {} to a vec2 of numbers",
                            v.to_echo()
                        ),
                    );
                    return Ok(Node::empty());
                }
            }
        }
        let paths = b.get("paths");
        let path_list = paths.list().unwrap_or(&[]);
        if path_list.is_empty() {
            return Ok(self.shape(pts, span, "polygon"));
        }
        let mut outlines = Vec::new();
        for (pi, path) in path_list.iter().enumerate() {
            let mut o = Vec::new();
            for (k, idx) in path.list().unwrap_or(&[]).iter().enumerate() {
                let i = idx.num().unwrap_or(-1.0);
                if i >= 0.0 && (i as usize) < pts.len() {
                    o.push(pts[i as usize]);
                } else {
                    self.warn(
                        span,
                        format!(
                            "Point index {} is out of bounds (from paths[{pi}][{k}])",
                            idx.to_echo()
                        ),
                    );
                }
            }
            outlines.push(self.shape(o, span, "polygon"));
        }
        // the first path is the outline, the others holes in it
        let mut it = outlines.into_iter();
        let first = it.next().unwrap_or_else(Node::empty);
        let holes: Vec<Node> = it.filter(|n| !n.is_empty_group()).collect();
        if holes.is_empty() {
            return Ok(first);
        }
        let mut all = vec![first];
        all.extend(holes);
        Ok(Node::Op(Op::Difference, all))
    }

    fn import(&mut self, b: &Bound, span: Span) -> Node {
        let Some(file) = b.0.get("file").and_then(|v| match v {
            Value::Str(s) => Some(s.to_string()),
            _ => None,
        }) else {
            self.warn(span, "import() needs a file name".into());
            return Node::empty();
        };
        let Some(path) = self.resolve(&file, span.file) else {
            self.warn(span, format!("Can't open import file '{file}'."));
            return Node::empty();
        };
        match steinitz_io::read_mesh(&path) {
            Ok(m) => Node::Solid(Leaf3 {
                positions: m.positions,
                faces: m.faces,
                origin: path.display().to_string(),
                line: span.line as usize,
            }),
            Err(e) => {
                self.error_msg(span, format!("import(\"{file}\"): {e}"));
                Node::empty()
            }
        }
    }

    #[allow(clippy::too_many_lines)]
    fn transform_matrix(&mut self, name: &str, a: &Args, span: Span) -> Option<Mat> {
        let params: &[&str] = match name {
            "rotate" => &["a", "v"],
            "multmatrix" => &["m"],
            _ => &["v"],
        };
        let b = self.bind(params, a, span, name);
        match name {
            "translate" => {
                let v = b.get("v");
                match vec3(&v, 0.0) {
                    Some(t) if t.iter().all(|x| x.is_finite()) => Some(Mat::translation(t)),
                    _ => {
                        self.warn(span, format!("Unable to convert translate({}) parameter to a vec3 or vec2 of numbers", v.to_echo()));
                        None
                    }
                }
            }
            "scale" => {
                let v = b.get("v");
                let s = vec3(&v, 1.0).or_else(|| v.num().map(|x| [x, x, x]));
                let s = s.unwrap_or_else(|| {
                    self.warn(span, format!("Unable to convert scale({}) parameter to a number, a vec3 or vec2 of numbers or a number", v.to_echo()));
                    [1.0; 3]
                });
                Some(Mat::linear([
                    [s[0], 0.0, 0.0],
                    [0.0, s[1], 0.0],
                    [0.0, 0.0, s[2]],
                ]))
            }
            "mirror" => {
                let v = b.get("v");
                let [x, y, z] = vec3(&v, 0.0).unwrap_or_else(|| {
                    self.warn(
                        span,
                        format!(
                            "Unable to convert mirror({}) parameter to a vec3 or vec2 of numbers",
                            v.to_echo()
                        ),
                    );
                    [1.0, 0.0, 0.0]
                });
                if x == 0.0 && y == 0.0 && z == 0.0 {
                    return None;
                }
                let a = x * x + y * y + z * z;
                Some(Mat::linear([
                    [1.0 - 2.0 * x * x / a, -2.0 * y * x / a, -2.0 * z * x / a],
                    [-2.0 * x * y / a, 1.0 - 2.0 * y * y / a, -2.0 * z * y / a],
                    [-2.0 * x * z / a, -2.0 * y * z / a, 1.0 - 2.0 * z * z / a],
                ]))
            }
            "rotate" => {
                let av = b.get("a");
                let vv = b.get("v");
                if let Value::Vector(angles) = &av {
                    let get =
                        |i: usize| angles.get(i).and_then(Value::num).filter(|x| x.is_finite());
                    let ok = angles.len() <= 3 && (0..angles.len()).all(|i| get(i).is_some());
                    if !ok {
                        self.warn(
                            span,
                            format!("Problem converting rotate(a={}) parameter", av.to_echo()),
                        );
                    } else if !matches!(vv, Value::Undef) {
                        self.warn(span, format!("When parameter a is supplied as vector, v is ignored rotate(a={}, v={})", av.to_echo(), vv.to_echo()));
                    }
                    let ang = |i: usize| {
                        if i < angles.len().min(3) {
                            get(i).unwrap_or(0.0)
                        } else {
                            0.0
                        }
                    };
                    return Some(Mat::linear(geom::euler_degrees(ang(0), ang(1), ang(2))));
                }
                let angle = av.num().filter(|x| x.is_finite());
                if angle.is_none() {
                    self.warn(
                        span,
                        format!("Problem converting rotate(a={}) parameter", av.to_echo()),
                    );
                }
                let axis = match &vv {
                    Value::Undef => [0.0, 0.0, 1.0],
                    v => vec3(v, 0.0).unwrap_or_else(|| {
                        self.warn(
                            span,
                            format!(
                                "Problem converting rotate(..., v={}) parameter",
                                v.to_echo()
                            ),
                        );
                        [0.0, 0.0, 1.0]
                    }),
                };
                Some(Mat::linear(geom::angle_axis_degrees(
                    angle.unwrap_or(0.0),
                    axis,
                )))
            }
            _ => {
                let m = b.get("m");
                let rows = m.list()?;
                let mut raw = [
                    [1.0, 0.0, 0.0, 0.0],
                    [0.0, 1.0, 0.0, 0.0],
                    [0.0, 0.0, 1.0, 0.0],
                    [0.0, 0.0, 0.0, 1.0],
                ];
                for (i, row) in rows.iter().take(4).enumerate() {
                    for (j, x) in row.list().unwrap_or(&[]).iter().take(4).enumerate() {
                        if let Some(x) = x.num() {
                            raw[i][j] = x;
                        }
                    }
                }
                let w = raw[3][3];
                if w != 1.0 {
                    for row in &mut raw {
                        for x in row.iter_mut() {
                            *x /= w;
                        }
                    }
                }
                Some(Mat([raw[0], raw[1], raw[2]]))
            }
        }
    }

    fn resize(&mut self, a: &Args, kids: Vec<Node>, span: Span) -> Node {
        let b = self.bind(&["newsize", "auto"], a, span, "resize");
        let mut node = self.combine(Op::Union, kids, span);
        let newsize = match b.get("newsize") {
            Value::Num(x) => [x, x, x],
            v => vec3(&v, 0.0).unwrap_or([0.0; 3]),
        };
        let auto = match b.get("auto") {
            Value::Bool(x) => [x; 3],
            Value::Vector(v) => [0, 1, 2].map(|i| v.get(i).is_some_and(Value::truthy)),
            _ => [false; 3],
        };
        let Some(bb) = node.bbox() else {
            return node;
        };
        let dims = if node.dim() == Some(2) { 2 } else { 3 };
        let size = [0, 1, 2].map(|i| bb[1][i] - bb[0][i]);
        let mut scale = [1.0; 3];
        let mut max_i = 0;
        for i in 0..dims {
            if newsize[i] != 0.0 {
                if size[i] == 0.0 {
                    self.warn(
                        span,
                        "Resize in direction normal to flat object is not implemented".into(),
                    );
                    return node;
                }
                scale[i] = newsize[i] / size[i];
                if newsize[i] > newsize[max_i] {
                    max_i = i;
                }
            }
        }
        let autoscale = if newsize[max_i] == 0.0 {
            1.0
        } else {
            newsize[max_i] / size[max_i]
        };
        for i in 0..dims {
            if auto[i] && newsize[i] == 0.0 {
                scale[i] = autoscale;
            }
        }
        node.transform(&Mat::linear([
            [scale[0], 0.0, 0.0],
            [0.0, scale[1], 0.0],
            [0.0, 0.0, scale[2]],
        ]));
        node
    }

    /// The 2-D children of an extrusion, unioned; 3-D children are dropped with a warning.
    fn shapes_of(&mut self, kids: Vec<Node>, span: Span, what: &str) -> Node {
        let mut keep = Vec::new();
        for k in kids {
            if k.dim() == Some(3) {
                self.warn(
                    span,
                    format!("Ignoring 3D child object for 2D operation ({what})"),
                );
            } else {
                keep.push(k);
            }
        }
        union_of(keep)
    }

    fn linear_extrude(&mut self, a: &Args, kids: Vec<Node>, span: Span, env: &Rc<Env>) -> Node {
        let mut b = self.bind(
            &["height", "center", "convexity", "twist", "slices", "scale"],
            a,
            span,
            "linear_extrude",
        );
        if !b.has("height") {
            if let Some(h) = b.get("v").nums(3, false) {
                b.0.insert("height".into(), n(h[2]));
            }
        }
        let (fn_, fs, fa) = self.fn_fs_fa(env, span);
        let height = b.num("height").unwrap_or(100.0);
        let center = matches!(b.get("center"), Value::Bool(true));
        let twist = b.num("twist").filter(|x| x.is_finite()).unwrap_or(0.0);
        let scale = match b.get("scale") {
            Value::Num(s) => [s, s],
            v => v.nums(2, false).map_or([1.0, 1.0], |s| [s[0], s[1]]),
        };
        let scale = scale.map(|s| if s.is_finite() && s >= 0.0 { s } else { 1.0 });
        let shape = self.shapes_of(kids, span, "linear_extrude");
        if !(height.is_finite() && height > 0.0) {
            return Node::empty();
        }
        let (h1, h2) = if center {
            (-height / 2.0, height / 2.0)
        } else {
            (0.0, height)
        };
        let mut pts = Vec::new();
        shape.points2(&mut pts);
        let slices = if let Some(s) = b.num("slices") {
            s.max(1.0) as u64
        } else if twist != 0.0 {
            let r2 = pts
                .iter()
                .map(|p| p[0] * p[0] + p[1] * p[1])
                .fold(0.0, f64::max);
            if (scale[0] == 1.0 && scale[1] == 1.0) || scale[0] != scale[1] {
                helix_slices(r2, height, twist, fn_, fs, fa)
            } else {
                conical_helix_slices(r2, height, twist, scale[0], fn_, fs, fa)
            }
        } else if scale[0] != scale[1] {
            let d2 = pts
                .iter()
                .map(|p| (p[0] - p[0] * scale[0]).powi(2) + (p[1] - p[1] * scale[1]).powi(2))
                .fold(0.0, f64::max);
            diagonal_slices(d2, height, fn_, fs)
        } else {
            1
        };
        if slices.saturating_mul(pts.len() as u64) > MAX_LEAF_VERTICES {
            self.error_msg(
                span,
                format!("linear_extrude() with {slices} slices: too many vertices"),
            );
            return Node::empty();
        }
        let e = geom::LinearExtrude {
            h1,
            h2,
            twist,
            slices,
            scale,
        };
        // twist and scale do not commute with 2-D Booleans of the faceted result: hulls are taken in 2-D there
        let exact_map = twist == 0.0;
        self.map_2d(
            shape,
            span,
            exact_map,
            &mut |b, o| geom::linear_extrude(b, o, &e),
            "linear_extrude",
        )
    }

    fn rotate_extrude(&mut self, a: &Args, kids: Vec<Node>, span: Span, env: &Rc<Env>) -> Node {
        let b = self.bind(&["angle", "convexity"], a, span, "rotate_extrude");
        let (fn_, fs, fa) = self.fn_fs_fa(env, span);
        let mut angle = b.num("angle").filter(|x| x.is_finite()).unwrap_or(360.0);
        if !(-360.0..=360.0).contains(&angle) {
            angle = 360.0;
        }
        let shape = self.shapes_of(kids, span, "rotate_extrude");
        if angle == 0.0 {
            return Node::empty();
        }
        let mut pts = Vec::new();
        shape.points2(&mut pts);
        // the x range of the 2-D result: a difference's first operand, the overlap of an intersection's
        let Some([lo, hi]) = shape.x_extent() else {
            return Node::empty();
        };
        let (min_x, max_x) = (lo.min(0.0), hi.max(0.0));
        if (max_x - min_x) > max_x && (max_x - min_x) > min_x.abs() {
            self.error_msg(span, format!("all points for rotate_extrude() must have the same X coordinate sign (range is {min_x:.2} -> {max_x:.2})"));
            return Node::empty();
        }
        // operands reaching over the axis (cut away by the 2-D Boolean) are clipped to the result's side
        let positive = max_x > 0.0;
        let f = geom::fragments(max_x - min_x, fn_, fs, fa) as f64 * angle.abs() / 360.0;
        let frags = f.max(1.0) as u64;
        if frags.saturating_mul(pts.len() as u64) > MAX_LEAF_VERTICES {
            self.error_msg(
                span,
                format!("rotate_extrude() with {frags} fragments: too many vertices"),
            );
            return Node::empty();
        }
        self.map_2d(
            shape,
            span,
            false,
            &mut |b, o| {
                let o = geom::clip_half_plane(o, positive);
                if o.len() >= 3 {
                    geom::rotate_extrude(b, &o, angle, frags, min_x);
                }
            },
            "rotate_extrude",
        )
    }

    /// Extrudes every 2-D leaf and keeps the 2-D operations as 3-D ones: exact for maps that are bijections of the
    /// slab or solid of revolution. A 2-D hull is taken as a 3-D hull when `hull_commutes`, else in 2-D.
    fn map_2d(
        &mut self,
        node: Node,
        span: Span,
        hull_commutes: bool,
        f: &mut dyn FnMut(&mut MeshBuilder, &[[f64; 2]]),
        what: &str,
    ) -> Node {
        match node {
            Node::Shape(l) => {
                let mut b = MeshBuilder::default();
                f(&mut b, &l.outline);
                if b.faces.is_empty() {
                    return Node::empty();
                }
                Node::Solid(Leaf3 {
                    positions: b.positions,
                    faces: b.faces,
                    origin: format!("{} ({what}: {})", self.origin(span, what), l.origin),
                    line: l.line,
                })
            }
            Node::Op(Op::Hull, c) if !hull_commutes => {
                let mut pts = Vec::new();
                for k in &c {
                    k.points2(&mut pts);
                }
                let h = geom::hull2(&pts);
                let leaf = self.shape(h, span, "hull");
                self.map_2d(leaf, span, hull_commutes, f, what)
            }
            Node::Op(op, c) => Node::Op(
                op,
                c.into_iter()
                    .map(|k| self.map_2d(k, span, hull_commutes, f, what))
                    .collect(),
            ),
            Node::Solid(_) => Node::empty(),
        }
    }

    fn csg_of(&mut self, node: Node, top: bool) -> Csg {
        match node {
            Node::Solid(l) => {
                let nf = l.faces.len();
                let nv = l.positions.len();
                Csg::Mesh(Box::new(MeshLeaf {
                    mesh: steinitz_io::RawMesh {
                        positions: l.positions,
                        faces: l.faces,
                        face_lines: vec![l.line; nf],
                        vertex_lines: vec![l.line; nv],
                        face_offsets: Vec::new(),
                        normals: Vec::new(),
                        precision: steinitz_io::Precision::F64,
                        format: steinitz_io::Format::Off,
                        warnings: Vec::new(),
                    },
                    origin: l.origin,
                }))
            }
            Node::Shape(l) => {
                if top && !self.warned_2d {
                    self.warned_2d = true;
                    let file = l.origin.split(':').next().unwrap_or("").to_string();
                    self.warnings.push(ScadWarning::new(
                        &file,
                        l.line,
                        None,
                        "Current top level object is not a 3D object: the 2D object is left out"
                            .into(),
                    ));
                }
                Csg::empty()
            }
            Node::Op(op, c) => {
                let kids: Vec<Csg> = c.into_iter().map(|k| self.csg_of(k, top)).collect();
                match op {
                    Op::Union => Csg::Union(kids),
                    Op::Intersection => Csg::Intersection(kids),
                    Op::Difference => Csg::Difference(kids),
                    Op::Hull => Csg::Hull(kids),
                }
            }
        }
    }
}

fn vec3(v: &Value, default_z: f64) -> Option<[f64; 3]> {
    let l = v.list()?;
    let nums: Option<Vec<f64>> = l.iter().map(Value::num).collect();
    let nums = nums?;
    match nums.len() {
        2 => Some([nums[0], nums[1], default_z]),
        3 => Some([nums[0], nums[1], nums[2]]),
        _ => None,
    }
}

fn point3(v: &Value) -> Option<[f64; 3]> {
    vec3(v, 0.0).filter(|p| p.iter().all(|x| x.is_finite()))
}

/// `OpenSCAD`'s `RangeType::numValues`.
pub fn range_count(b: f64, s: f64, e: f64) -> u64 {
    if b.is_nan() || s.is_nan() || e.is_nan() {
        return 0;
    }
    if (s < 0.0 && b < e) || (s >= 0.0 && b > e) {
        return 0;
    }
    if b == e || s.is_infinite() {
        return 1;
    }
    if b.is_infinite() || e.is_infinite() || s == 0.0 {
        return u64::from(u32::MAX);
    }
    let q = (e - b) / s;
    let steps = q.next_up();
    if steps >= f64::from(u32::MAX) {
        return u64::from(u32::MAX);
    }
    steps as u64 + 1
}

/// The values of a range, `begin + i * step`.
pub fn range_iter(b: f64, s: f64, e: f64) -> impl Iterator<Item = f64> {
    let count = range_count(b, s, e).min(MAX_ELEMENTS as u64 + 1);
    (0..count).map(move |i| if i == 0 { b } else { b + s * i as f64 })
}

fn helix_slices(r2: f64, h: f64, twist: f64, fn_: f64, fs: f64, fa: f64) -> u64 {
    let twist = twist.abs();
    let min = ((twist / 120.0).ceil() as u64).max(1);
    if r2.sqrt() < 0.000_000_953_674_316_406_25 || !fn_.is_finite() {
        return min;
    }
    if fn_ > 0.0 {
        return ((twist / 360.0 * fn_).ceil() as u64).max(min);
    }
    let t = twist.to_radians();
    let c = h / t;
    let len = t * (r2 + c * c).sqrt();
    let fa_s = (twist / fa).ceil() as u64;
    let fs_s = (len / fs).ceil() as u64;
    fa_s.min(fs_s).max(min)
}

fn conical_helix_slices(
    r2: f64,
    h: f64,
    twist: f64,
    scale: f64,
    fn_: f64,
    fs: f64,
    fa: f64,
) -> u64 {
    let twist = twist.abs();
    let r = r2.sqrt();
    let min = ((twist / 120.0).ceil() as u64).max(1);
    if r < 0.000_000_953_674_316_406_25 || !fn_.is_finite() {
        return min;
    }
    if fn_ > 0.0 {
        return ((twist * fn_ / 360.0).ceil() as u64).max(min);
    }
    let rads = twist.to_radians();
    let end = if scale > 1.0 {
        rads * scale / (scale - 1.0)
    } else {
        rads / (1.0 - scale)
    };
    let start = end - rads;
    let a = r / end;
    let arch = |t: f64| 0.5 * a * (t * (1.0 + t * t).sqrt() + t.asinh());
    let spiral = arch(end) - arch(start);
    let total = (spiral * spiral + h * h).sqrt();
    let fs_s = (total / fs).ceil() as u64;
    let fa_s = (twist / fa).ceil() as u64;
    fa_s.min(fs_s).max(min)
}

fn diagonal_slices(d2: f64, h: f64, fn_: f64, fs: f64) -> u64 {
    if d2.sqrt() < 0.000_000_953_674_316_406_25 || !fn_.is_finite() {
        return 1;
    }
    if fn_ > 0.0 {
        return (fn_ as u64).max(1);
    }
    (((d2 + h * h).sqrt() / fs).ceil() as u64).max(1)
}

impl Ev {
    fn unknown_var(&mut self, name: &str, span: Span) -> Value {
        self.warn(span, format!("Ignoring unknown variable '{name}'"));
        Value::Undef
    }

    #[allow(clippy::too_many_lines)]
    fn eval(&mut self, e: &Expr, env: &Rc<Env>) -> Result<Value, ScadError> {
        Ok(match e {
            Expr::Lit(v) => v.clone(),
            Expr::Var(name, span) => match lookup_var(env, name) {
                Some(v) => v,
                None => self.unknown_var(name, *span),
            },
            Expr::Range(b_expr, s_expr, e_expr, span) => {
                let bv = self.eval(b_expr, env)?;
                let ev = self.eval(e_expr, env)?;
                let sv = match s_expr {
                    Some(s) => Some(self.eval(s, env)?),
                    None => None,
                };
                match (bv, sv, ev) {
                    (Value::Num(b), None, Value::Num(e)) => {
                        if e < b {
                            self.deprecated(*span, "Using ranges of the form [begin:end] with begin value greater than the end value is deprecated".into());
                            Value::Range(e, 1.0, b)
                        } else {
                            Value::Range(b, 1.0, e)
                        }
                    }
                    (Value::Num(b), Some(Value::Num(s)), Value::Num(e)) => {
                        let literal = [Some(&**b_expr), s_expr.as_deref(), Some(&**e_expr)]
                            .iter()
                            .all(|x| {
                                matches!(x, Some(Expr::Lit(_)) | Some(Expr::Unary(UnOp::Neg, ..)))
                            });
                        if !literal {
                        } else if s > 0.0 && e < b {
                            self.warn(
                                *span,
                                "begin is greater than the end, but step is positive".into(),
                            );
                        } else if s < 0.0 && e > b {
                            self.warn(
                                *span,
                                "begin is smaller than the end, but step is negative".into(),
                            );
                        }
                        Value::Range(b, s, e)
                    }
                    _ => Value::Undef,
                }
            }
            Expr::Vector(items) => {
                let mut out = Vec::with_capacity(items.len());
                for it in items {
                    self.element(it, env, &mut out)?;
                }
                Value::vector(out)
            }
            Expr::Unary(op, x, span) => {
                let v = self.eval(x, env)?;
                match op {
                    UnOp::Not => Value::Bool(!v.truthy()),
                    UnOp::Neg => {
                        if let Some(r) = neg(&v) {
                            r
                        } else {
                            self.warn(*span, format!("undefined operation (-{})", v.type_name()));
                            Value::Undef
                        }
                    }
                }
            }
            Expr::Binary(op, a, b, span) => {
                let av = self.eval(a, env)?;
                match op {
                    BinOp::And => {
                        return Ok(Value::Bool(av.truthy() && self.eval(b, env)?.truthy()));
                    }
                    BinOp::Or => {
                        return Ok(Value::Bool(av.truthy() || self.eval(b, env)?.truthy()));
                    }
                    _ => {}
                }
                let bv = self.eval(b, env)?;
                if let Some(v) = binary(*op, &av, &bv) {
                    v
                } else {
                    {
                        let sym = match op {
                            BinOp::Add => "+",
                            BinOp::Sub => "-",
                            BinOp::Mul => "*",
                            BinOp::Div => "/",
                            BinOp::Mod => "%",
                            BinOp::Pow => "^",
                            BinOp::Lt => "<",
                            BinOp::Le => "<=",
                            BinOp::Gt => ">",
                            BinOp::Ge => ">=",
                            _ => "?",
                        };
                        self.warn(
                            *span,
                            format!(
                                "undefined operation ({} {sym} {})",
                                av.type_name(),
                                bv.type_name()
                            ),
                        );
                        Value::Undef
                    }
                }
            }
            Expr::Ternary(c, a, b) => {
                if self.eval(c, env)?.truthy() {
                    self.eval(a, env)?
                } else {
                    self.eval(b, env)?
                }
            }
            Expr::Call(callee, args, span) => self.call(callee, args, *span, env)?,
            Expr::Index(a, i) => {
                let av = self.eval(a, env)?;
                let iv = self.eval(i, env)?;
                index(&av, &iv)
            }
            Expr::Member(a, m) => {
                let av = self.eval(a, env)?;
                let i = match m.as_str() {
                    "x" => 0.0,
                    "y" => 1.0,
                    "z" => 2.0,
                    _ => return Ok(Value::Undef),
                };
                index(&av, &n(i))
            }
            Expr::Let(args, body) => {
                let e = Self::child_env(env);
                for a in args {
                    let v = self.eval(&a.expr, &e)?;
                    if let Some(k) = &a.name {
                        e.set(k, v);
                    }
                }
                self.eval(body, &e)?
            }
            Expr::Assert(args, body, span) => {
                self.check_assert(args, env, *span)?;
                match body {
                    Some(b) => self.eval(b, env)?,
                    None => Value::Undef,
                }
            }
            Expr::Echo(args, body) => {
                let a = self.eval_args(args, env)?;
                self.echo(&a);
                match body {
                    Some(b) => self.eval(b, env)?,
                    None => Value::Undef,
                }
            }
            Expr::FuncLit(def) => Value::Function(def.clone(), env.clone()),
            Expr::LcFor(..)
            | Expr::LcForC(..)
            | Expr::LcIf(..)
            | Expr::LcLet(..)
            | Expr::LcEach(..) => {
                let mut out = Vec::new();
                self.element(e, env, &mut out)?;
                Value::vector(out)
            }
        })
    }

    fn push_checked(&self, out: &mut Vec<Value>, v: Value, span: Span) -> Result<(), ScadError> {
        if out.len() >= MAX_ELEMENTS {
            return Err(self.fatal(span, format!("a list of more than {MAX_ELEMENTS} elements")));
        }
        out.push(v);
        Ok(())
    }

    /// Evaluates a vector element, pushing its values (none, one, or many for comprehensions) onto `out`.
    #[allow(clippy::too_many_lines)]
    fn element(&mut self, e: &Expr, env: &Rc<Env>, out: &mut Vec<Value>) -> Result<(), ScadError> {
        match e {
            Expr::LcFor(name, list, body, span) => {
                let l = self.eval(list, env)?;
                let each = |ev: &mut Ev, v: Value, out: &mut Vec<Value>| -> Result<(), ScadError> {
                    let c = Self::child_env(env);
                    c.set(name, v);
                    ev.element(body, &c, out)
                };
                match l {
                    Value::Range(b, s, en) => {
                        if range_count(b, s, en) > MAX_ELEMENTS as u64 {
                            return Err(self.fatal(
                                *span,
                                format!("a range of more than {MAX_ELEMENTS} elements"),
                            ));
                        }
                        for x in range_iter(b, s, en) {
                            each(self, n(x), out)?;
                        }
                    }
                    Value::Vector(v) => {
                        for x in v.iter() {
                            each(self, x.clone(), out)?;
                        }
                    }
                    Value::Str(s) => {
                        for c in s.chars() {
                            each(self, Value::Str(c.to_string().into()), out)?;
                        }
                    }
                    Value::Undef => {}
                    other => each(self, other, out)?,
                }
                Ok(())
            }
            Expr::LcForC(init, cond, update, body, span) => {
                let mut c = Self::child_env(env);
                for a in init {
                    let v = self.eval(&a.expr, &c)?;
                    if let Some(k) = &a.name {
                        c.set(k, v);
                    }
                }
                let mut steps = 0usize;
                while self.eval(cond, &c)?.truthy() {
                    steps += 1;
                    if steps > MAX_ELEMENTS {
                        return Err(self.fatal(
                            *span,
                            format!("a for loop of more than {MAX_ELEMENTS} steps"),
                        ));
                    }
                    self.element(body, &c, out)?;
                    let next = Self::child_env(&c);
                    for a in update {
                        let v = self.eval(&a.expr, &c)?;
                        if let Some(k) = &a.name {
                            next.set(k, v);
                        }
                    }
                    c = next;
                }
                Ok(())
            }
            Expr::LcIf(c, a, b) => {
                if self.eval(c, env)?.truthy() {
                    self.element(a, env, out)
                } else if let Some(b) = b {
                    self.element(b, env, out)
                } else {
                    Ok(())
                }
            }
            Expr::LcLet(args, body) => {
                let c = Self::child_env(env);
                for a in args {
                    let v = self.eval(&a.expr, &c)?;
                    if let Some(k) = &a.name {
                        c.set(k, v);
                    }
                }
                self.element(body, &c, out)
            }
            Expr::LcEach(x, span) => {
                let v = self.eval_element_value(x, env)?;
                match v {
                    Value::Vector(v) => {
                        for x in v.iter() {
                            self.push_checked(out, x.clone(), *span)?;
                        }
                    }
                    Value::Range(b, s, e) => {
                        if range_count(b, s, e) > MAX_ELEMENTS as u64 {
                            return Err(self.fatal(
                                *span,
                                format!("a range of more than {MAX_ELEMENTS} elements"),
                            ));
                        }
                        for x in range_iter(b, s, e) {
                            self.push_checked(out, n(x), *span)?;
                        }
                    }
                    Value::Str(s) => {
                        for c in s.chars() {
                            self.push_checked(out, Value::Str(c.to_string().into()), *span)?;
                        }
                    }
                    other => self.push_checked(out, other, *span)?,
                }
                Ok(())
            }
            other => {
                let v = self.eval(other, env)?;
                self.push_checked(out, v, Span::default())
            }
        }
    }

    /// The value of an `each` operand: a comprehension element's values as one vector, or an expression's value.
    fn eval_element_value(&mut self, e: &Expr, env: &Rc<Env>) -> Result<Value, ScadError> {
        match e {
            Expr::LcFor(..)
            | Expr::LcForC(..)
            | Expr::LcIf(..)
            | Expr::LcLet(..)
            | Expr::LcEach(..) => {
                let mut out = Vec::new();
                self.element(e, env, &mut out)?;
                Ok(Value::vector(out))
            }
            _ => self.eval(e, env),
        }
    }

    fn call(
        &mut self,
        callee: &Expr,
        args: &[Arg],
        span: Span,
        env: &Rc<Env>,
    ) -> Result<Value, ScadError> {
        let target = if let Expr::Var(name, _) = callee {
            if let Some((def, denv)) = lookup_fn(env, name) {
                Some((def, denv))
            } else if let Some(Value::Function(def, denv)) = lookup_var(env, name) {
                Some((def, denv))
            } else {
                if name == "is_undef" {
                    // OpenSCAD's is_undef looks a variable up without warning
                    if let [Arg {
                        name: None,
                        expr: Expr::Var(v, _),
                    }] = args
                    {
                        return Ok(Value::Bool(
                            lookup_var(env, v).is_none_or(|x| matches!(x, Value::Undef)),
                        ));
                    }
                }
                let a = self.eval_args(args, env)?;
                return self.builtin_fn(name, &a, span);
            }
        } else {
            match self.eval(callee, env)? {
                Value::Function(def, denv) => Some((def, denv)),
                _ => None,
            }
        };
        let Some((def, denv)) = target else {
            self.warn(
                span,
                "Ignoring call of a value that is not a function".into(),
            );
            return Ok(Value::Undef);
        };
        let a = self.eval_args(args, env)?;
        self.depth_in(span, &format!("function '{}'", def.name))?;
        let fenv = Env::new(Some(denv), Some(env.clone()));
        let r = self
            .bind_params(
                &def.params,
                &a,
                &fenv,
                span,
                &format!("function {}", def.name),
            )
            .and_then(|()| self.eval(&def.body, &fenv));
        self.depth -= 1;
        r
    }
}

fn neg(v: &Value) -> Option<Value> {
    match v {
        Value::Num(x) => Some(n(-x)),
        Value::Vector(l) => l
            .iter()
            .map(neg)
            .collect::<Option<Vec<_>>>()
            .map(Value::vector),
        _ => None,
    }
}

fn elementwise(
    a: &[Value],
    b: &[Value],
    f: &dyn Fn(&Value, &Value) -> Option<Value>,
) -> Option<Value> {
    a.iter()
        .zip(b.iter())
        .map(|(x, y)| f(x, y))
        .collect::<Option<Vec<_>>>()
        .map(Value::vector)
}

fn add(a: &Value, b: &Value) -> Option<Value> {
    match (a, b) {
        (Value::Num(x), Value::Num(y)) => Some(n(x + y)),
        (Value::Vector(x), Value::Vector(y)) => elementwise(x, y, &add),
        _ => None,
    }
}

fn sub(a: &Value, b: &Value) -> Option<Value> {
    match (a, b) {
        (Value::Num(x), Value::Num(y)) => Some(n(x - y)),
        (Value::Vector(x), Value::Vector(y)) => elementwise(x, y, &sub),
        _ => None,
    }
}

fn scale_vec(v: &[Value], s: f64) -> Option<Value> {
    v.iter()
        .map(|x| mul(x, &n(s)))
        .collect::<Option<Vec<_>>>()
        .map(Value::vector)
}

fn dot(a: &[Value], b: &[Value]) -> Option<f64> {
    if a.len() != b.len() {
        return None;
    }
    let mut s = 0.0;
    for (x, y) in a.iter().zip(b.iter()) {
        s += x.num()? * y.num()?;
    }
    Some(s)
}

fn is_matrix(v: &[Value]) -> bool {
    !v.is_empty() && v.iter().all(|r| matches!(r, Value::Vector(_)))
}

fn mul(a: &Value, b: &Value) -> Option<Value> {
    match (a, b) {
        (Value::Num(x), Value::Num(y)) => Some(n(x * y)),
        (Value::Num(s), Value::Vector(v)) | (Value::Vector(v), Value::Num(s)) => scale_vec(v, *s),
        (Value::Vector(x), Value::Vector(y)) => {
            if !is_matrix(x) && !is_matrix(y) {
                return dot(x, y).map(n);
            }
            if is_matrix(x) && !is_matrix(y) {
                // matrix × vector
                return x
                    .iter()
                    .map(|r| dot(r.list()?, y).map(n))
                    .collect::<Option<Vec<_>>>()
                    .map(Value::vector);
            }
            let cols = y.first()?.list()?.len();
            let column = |j: usize| -> Option<Vec<Value>> {
                y.iter()
                    .map(|r| r.list().and_then(|r| r.get(j).cloned()))
                    .collect()
            };
            if !is_matrix(x) {
                // vector × matrix
                return (0..cols)
                    .map(|j| dot(x, &column(j)?).map(n))
                    .collect::<Option<Vec<_>>>()
                    .map(Value::vector);
            }
            x.iter()
                .map(|r| {
                    let r = r.list()?;
                    (0..cols)
                        .map(|j| dot(r, &column(j)?).map(n))
                        .collect::<Option<Vec<_>>>()
                        .map(Value::vector)
                })
                .collect::<Option<Vec<_>>>()
                .map(Value::vector)
        }
        _ => None,
    }
}

fn binary(op: BinOp, a: &Value, b: &Value) -> Option<Value> {
    use std::cmp::Ordering;
    let cmp = |a: &Value, b: &Value| -> Option<Ordering> {
        match (a, b) {
            (Value::Num(x), Value::Num(y)) => x.partial_cmp(y),
            (Value::Str(x), Value::Str(y)) => Some(x.cmp(y)),
            (Value::Bool(x), Value::Bool(y)) => Some(x.cmp(y)),
            _ => None,
        }
    };
    Some(match op {
        BinOp::Eq => Value::Bool(a.equals(b)),
        BinOp::Ne => Value::Bool(!a.equals(b)),
        BinOp::Lt => Value::Bool(cmp(a, b).is_some_and(Ordering::is_lt)),
        BinOp::Le => Value::Bool(cmp(a, b).is_some_and(Ordering::is_le)),
        BinOp::Gt => Value::Bool(cmp(a, b).is_some_and(Ordering::is_gt)),
        BinOp::Ge => Value::Bool(cmp(a, b).is_some_and(Ordering::is_ge)),
        BinOp::Add => return add(a, b),
        BinOp::Sub => return sub(a, b),
        BinOp::Mul => return mul(a, b),
        BinOp::Div => match (a, b) {
            (Value::Num(x), Value::Num(y)) => n(x / y),
            (Value::Vector(v), Value::Num(y)) => {
                return v
                    .iter()
                    .map(|x| binary(BinOp::Div, x, &n(*y)))
                    .collect::<Option<Vec<_>>>()
                    .map(Value::vector)
            }
            (Value::Num(x), Value::Vector(v)) => {
                return v
                    .iter()
                    .map(|y| binary(BinOp::Div, &n(*x), y))
                    .collect::<Option<Vec<_>>>()
                    .map(Value::vector)
            }
            _ => return None,
        },
        BinOp::Mod => n(a.num()? % b.num()?),
        BinOp::Pow => n(a.num()?.powf(b.num()?)),
        BinOp::And | BinOp::Or => Value::Bool(a.truthy() && b.truthy()),
    })
}

fn index(a: &Value, i: &Value) -> Value {
    let Some(i) = i.num() else {
        return Value::Undef;
    };
    if i.is_nan() || i < 0.0 {
        return Value::Undef;
    }
    let i = i as usize;
    match a {
        Value::Vector(v) => v.get(i).cloned().unwrap_or(Value::Undef),
        Value::Str(s) => s
            .chars()
            .nth(i)
            .map_or(Value::Undef, |c| Value::Str(c.to_string().into())),
        Value::Range(b, s, e) => {
            if i < 3 {
                n([*b, *s, *e][i])
            } else {
                Value::Undef
            }
        }
        _ => Value::Undef,
    }
}
