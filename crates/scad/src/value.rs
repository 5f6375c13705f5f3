//! `OpenSCAD` values and their operators.

use std::fmt::Write;
use std::rc::Rc;

use crate::ast::FunctionDef;
use crate::eval::Env;

/// A value of the `OpenSCAD` language.
#[derive(Clone, Debug)]
pub enum Value {
    /// `undef`
    Undef,
    /// `true` / `false`
    Bool(bool),
    /// A number (a double).
    Num(f64),
    /// A string.
    Str(Rc<str>),
    /// A vector.
    Vector(Rc<Vec<Value>>),
    /// A range `[begin : step : end]`.
    Range(f64, f64, f64),
    /// A function literal and the scope it closes over.
    Function(Rc<FunctionDef>, Rc<Env>),
}

/// `OpenSCAD`'s number formatting: 6 significant digits, exponent form (`1e+6`, `1e-6`) below `1e-5` and from `1e6`.
pub fn fmt_num(x: f64) -> String {
    if x.is_nan() {
        return "nan".into();
    }
    if x.is_infinite() {
        return if x > 0.0 { "inf".into() } else { "-inf".into() };
    }
    if x == 0.0 {
        return "0".into();
    }
    let e = format!("{x:.5e}");
    let (mant, exp) = e.split_once('e').unwrap_or((&e, "0"));
    let exp: i32 = exp.parse().unwrap_or(0);
    if (-5..6).contains(&exp) {
        let decimals = (5 - exp).max(0) as usize;
        let s = format!("{x:.decimals$}");
        trim_zeros(&s)
    } else {
        let m = trim_zeros(mant);
        format!("{m}e{}{}", if exp < 0 { '-' } else { '+' }, exp.abs())
    }
}

fn trim_zeros(s: &str) -> String {
    if s.contains('.') {
        s.trim_end_matches('0').trim_end_matches('.').to_string()
    } else {
        s.to_string()
    }
}

impl Value {
    /// A vector value.
    pub fn vector(v: Vec<Value>) -> Value {
        Value::Vector(Rc::new(v))
    }

    /// `OpenSCAD`'s truth: `undef`, `false`, `0`, `""`, `[]` and NaN are false.
    pub fn truthy(&self) -> bool {
        match self {
            Value::Undef => false,
            Value::Bool(b) => *b,
            Value::Num(n) => *n != 0.0 && !n.is_nan(),
            Value::Str(s) => !s.is_empty(),
            Value::Vector(v) => !v.is_empty(),
            Value::Range(..) | Value::Function(..) => true,
        }
    }

    /// The number, if this is one.
    pub fn num(&self) -> Option<f64> {
        match self {
            Value::Num(n) => Some(*n),
            _ => None,
        }
    }

    /// The elements, if this is a vector.
    pub fn list(&self) -> Option<&[Value]> {
        match self {
            Value::Vector(v) => Some(v),
            _ => None,
        }
    }

    /// The first `n` elements as numbers, if this is a vector of at least `n` numbers (extra elements allowed when
    /// `exact` is false).
    pub fn nums(&self, n: usize, exact: bool) -> Option<Vec<f64>> {
        let l = self.list()?;
        if l.len() < n || (exact && l.len() != n) {
            return None;
        }
        l[..n].iter().map(Value::num).collect()
    }

    /// The type name `OpenSCAD` uses in messages.
    pub fn type_name(&self) -> &'static str {
        match self {
            Value::Undef => "undefined",
            Value::Bool(_) => "bool",
            Value::Num(_) => "number",
            Value::Str(_) => "string",
            Value::Vector(_) => "vector",
            Value::Range(..) => "range",
            Value::Function(..) => "function",
        }
    }

    /// The text `str()` gives: strings unquoted.
    pub fn to_str(&self) -> String {
        match self {
            Value::Str(s) => s.to_string(),
            _ => self.to_echo(),
        }
    }

    /// The text `echo()` gives: strings quoted.
    pub fn to_echo(&self) -> String {
        let mut s = String::new();
        self.write_echo(&mut s);
        s
    }

    fn write_echo(&self, out: &mut String) {
        match self {
            Value::Undef => out.push_str("undef"),
            Value::Bool(b) => out.push_str(if *b { "true" } else { "false" }),
            Value::Num(n) => out.push_str(&fmt_num(*n)),
            Value::Str(s) => {
                out.push('"');
                out.push_str(s);
                out.push('"');
            }
            Value::Vector(v) => {
                out.push('[');
                for (i, x) in v.iter().enumerate() {
                    if i > 0 {
                        out.push_str(", ");
                    }
                    x.write_echo(out);
                }
                out.push(']');
            }
            Value::Range(b, s, e) => {
                let _ = write!(out, "[{} : {} : {}]", fmt_num(*b), fmt_num(*s), fmt_num(*e));
            }
            Value::Function(f, _) => {
                out.push_str("function(");
                for (i, p) in f.params.iter().enumerate() {
                    if i > 0 {
                        out.push_str(", ");
                    }
                    out.push_str(&p.name);
                }
                out.push_str(") ...");
            }
        }
    }

    /// `OpenSCAD`'s `==`: same type and same value (vectors element by element); numbers by IEEE equality.
    pub fn equals(&self, other: &Value) -> bool {
        match (self, other) {
            (Value::Undef, Value::Undef) => true,
            (Value::Bool(a), Value::Bool(b)) => a == b,
            (Value::Num(a), Value::Num(b)) => a == b,
            (Value::Str(a), Value::Str(b)) => a == b,
            (Value::Vector(a), Value::Vector(b)) => {
                a.len() == b.len() && a.iter().zip(b.iter()).all(|(x, y)| x.equals(y))
            }
            (Value::Range(a, b, c), Value::Range(d, e, f)) => a == d && b == e && c == f,
            (Value::Function(a, _), Value::Function(b, _)) => Rc::ptr_eq(a, b),
            _ => false,
        }
    }
}
