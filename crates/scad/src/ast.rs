//! The syntax tree of an `OpenSCAD` program.

use std::rc::Rc;

use crate::Span;

/// A unary operator.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum UnOp {
    /// `-x`
    Neg,
    /// `!x`
    Not,
}

/// A binary operator.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum BinOp {
    /// `||`
    Or,
    /// `&&`
    And,
    /// `==`
    Eq,
    /// `!=`
    Ne,
    /// `<`
    Lt,
    /// `<=`
    Le,
    /// `>`
    Gt,
    /// `>=`
    Ge,
    /// `+`
    Add,
    /// `-`
    Sub,
    /// `*`
    Mul,
    /// `/`
    Div,
    /// `%`
    Mod,
    /// `^`
    Pow,
}

/// An argument of a call: `name = expr` or `expr`.
#[derive(Clone, Debug)]
pub struct Arg {
    /// The name, for a named argument.
    pub name: Option<String>,
    /// The value.
    pub expr: Expr,
}

/// A parameter of a definition, with its default.
#[derive(Clone, Debug)]
pub struct Param {
    /// The name.
    pub name: String,
    /// The default value, evaluated in the definition's scope at call time.
    pub default: Option<Expr>,
}

/// An expression (list-comprehension elements included: they only occur inside `[ ]`).
#[derive(Clone, Debug)]
pub enum Expr {
    /// A constant.
    Lit(crate::value::Value),
    /// A variable.
    Var(String, Span),
    /// `[begin : end]` or `[begin : step : end]`.
    Range(Box<Expr>, Option<Box<Expr>>, Box<Expr>, Span),
    /// `[a, b, ...]`; elements may be comprehension elements.
    Vector(Vec<Expr>),
    /// A unary operation.
    Unary(UnOp, Box<Expr>, Span),
    /// A binary operation.
    Binary(BinOp, Box<Expr>, Box<Expr>, Span),
    /// `c ? a : b`
    Ternary(Box<Expr>, Box<Expr>, Box<Expr>),
    /// `f(args)`
    Call(Box<Expr>, Vec<Arg>, Span),
    /// `a[i]`
    Index(Box<Expr>, Box<Expr>),
    /// `a.x`
    Member(Box<Expr>, String),
    /// `let(args) body`
    Let(Vec<Arg>, Box<Expr>),
    /// `assert(args) body`
    Assert(Vec<Arg>, Option<Box<Expr>>, Span),
    /// `echo(args) body`
    Echo(Vec<Arg>, Option<Box<Expr>>),
    /// `function(params) body`
    FuncLit(Rc<FunctionDef>),
    /// `for (v = list) element`, one variable (several are nested).
    LcFor(String, Box<Expr>, Box<Expr>, Span),
    /// `for (init; cond; update) element`
    LcForC(Vec<Arg>, Box<Expr>, Vec<Arg>, Box<Expr>, Span),
    /// `if (c) element [else element]`
    LcIf(Box<Expr>, Box<Expr>, Option<Box<Expr>>),
    /// `let (args) element`
    LcLet(Vec<Arg>, Box<Expr>),
    /// `each element`
    LcEach(Box<Expr>, Span),
}

/// `function name(params) = body;`
#[derive(Debug)]
pub struct FunctionDef {
    /// The name (`"function"` for a literal).
    pub name: String,
    /// The parameters.
    pub params: Vec<Param>,
    /// The body.
    pub body: Expr,
}

/// `module name(params) body`
#[derive(Debug)]
pub struct ModuleDef {
    /// The name.
    pub name: String,
    /// The parameters.
    pub params: Vec<Param>,
    /// The body.
    pub body: Scope,
}

/// How a module instantiation is marked.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq)]
pub struct Modifiers {
    /// `!`: only this subtree is the result.
    pub root: bool,
    /// `#`: highlighted; kept.
    pub highlight: bool,
    /// `%`: background; not part of the result.
    pub background: bool,
}

/// A module instantiation or an `if`.
#[derive(Debug)]
pub enum Inst {
    /// `name(args) children`
    Call {
        /// The module name.
        name: String,
        /// The arguments.
        args: Vec<Arg>,
        /// The child scope.
        children: Rc<Scope>,
        /// The modifiers.
        modifiers: Modifiers,
        /// Where it is.
        span: Span,
    },
    /// `if (cond) then else`
    If {
        /// The condition.
        cond: Expr,
        /// The scope taken when true.
        then: Rc<Scope>,
        /// The scope taken when false.
        otherwise: Option<Rc<Scope>>,
        /// The modifiers.
        modifiers: Modifiers,
    },
}

/// An assignment `name = expr;`.
#[derive(Debug)]
pub struct Assignment {
    /// The variable.
    pub name: String,
    /// The value.
    pub expr: Expr,
    /// Where it is.
    pub span: Span,
}

/// What a block of statements declares: `OpenSCAD` evaluates every assignment of a scope first (a name assigned twice
/// keeps its first place and takes its last value), then instantiates the modules in order.
#[derive(Debug, Default)]
pub struct Scope {
    /// The assignments in order.
    pub assignments: Vec<Assignment>,
    /// The functions defined here.
    pub functions: Vec<Rc<FunctionDef>>,
    /// The modules defined here.
    pub modules: Vec<Rc<ModuleDef>>,
    /// The instantiations in order.
    pub insts: Vec<Inst>,
}

impl Scope {
    /// Whether the scope instantiates nothing.
    pub fn is_empty(&self) -> bool {
        self.insts.is_empty()
    }
}

fn list<T: std::fmt::Display>(f: &mut std::fmt::Formatter<'_>, items: &[T]) -> std::fmt::Result {
    for (i, x) in items.iter().enumerate() {
        if i > 0 {
            f.write_str(", ")?;
        }
        write!(f, "{x}")?;
    }
    Ok(())
}

impl std::fmt::Display for Arg {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        match &self.name {
            Some(n) => write!(f, "{n} = {}", self.expr),
            None => write!(f, "{}", self.expr),
        }
    }
}

/// Expressions print as `OpenSCAD` prints them in messages: binary operations and conditionals parenthesized.
impl std::fmt::Display for Expr {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        match self {
            Expr::Lit(v) => write!(f, "{}", v.to_echo()),
            Expr::Var(n, _) => f.write_str(n),
            Expr::Range(b, s, e, _) => match s {
                Some(s) => write!(f, "[{b} : {s} : {e}]"),
                None => write!(f, "[{b} : {e}]"),
            },
            Expr::Vector(v) => {
                f.write_str("[")?;
                list(f, v)?;
                f.write_str("]")
            }
            Expr::Unary(op, x, _) => write!(f, "{}{x}", if *op == UnOp::Neg { "-" } else { "!" }),
            Expr::Binary(op, a, b, _) => {
                let s = match op {
                    BinOp::Or => "||",
                    BinOp::And => "&&",
                    BinOp::Eq => "==",
                    BinOp::Ne => "!=",
                    BinOp::Lt => "<",
                    BinOp::Le => "<=",
                    BinOp::Gt => ">",
                    BinOp::Ge => ">=",
                    BinOp::Add => "+",
                    BinOp::Sub => "-",
                    BinOp::Mul => "*",
                    BinOp::Div => "/",
                    BinOp::Mod => "%",
                    BinOp::Pow => "^",
                };
                write!(f, "({a} {s} {b})")
            }
            Expr::Ternary(c, a, b) => write!(f, "({c} ? {a} : {b})"),
            Expr::Call(c, args, _) => {
                write!(f, "{c}(")?;
                list(f, args)?;
                f.write_str(")")
            }
            Expr::Index(a, i) => write!(f, "{a}[{i}]"),
            Expr::Member(a, m) => write!(f, "{a}.{m}"),
            Expr::Let(args, b) | Expr::LcLet(args, b) => {
                f.write_str("let(")?;
                list(f, args)?;
                write!(f, ") {b}")
            }
            Expr::Assert(args, b, _) | Expr::Echo(args, b) => {
                f.write_str(if matches!(self, Expr::Assert(..)) {
                    "assert("
                } else {
                    "echo("
                })?;
                list(f, args)?;
                f.write_str(")")?;
                match b {
                    Some(b) => write!(f, " {b}"),
                    None => Ok(()),
                }
            }
            Expr::FuncLit(d) => {
                f.write_str("function(")?;
                for (i, p) in d.params.iter().enumerate() {
                    if i > 0 {
                        f.write_str(", ")?;
                    }
                    f.write_str(&p.name)?;
                }
                write!(f, ") {}", d.body)
            }
            Expr::LcFor(n, l, b, _) => write!(f, "for({n} = {l}) {b}"),
            Expr::LcForC(i, c, u, b, _) => {
                f.write_str("for(")?;
                list(f, i)?;
                write!(f, "; {c}; ")?;
                list(f, u)?;
                write!(f, ") {b}")
            }
            Expr::LcIf(c, a, b) => match b {
                Some(b) => write!(f, "if({c}) {a} else {b}"),
                None => write!(f, "if({c}) {a}"),
            },
            Expr::LcEach(x, _) => write!(f, "each {x}"),
        }
    }
}
