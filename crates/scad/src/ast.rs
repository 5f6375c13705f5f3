//! The syntax tree of an OpenSCAD program.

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

/// What a block of statements declares: OpenSCAD evaluates every assignment of a scope first (a name assigned twice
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
