//! `OpenSCAD`'s built-in functions.

use crate::eval::{range_count, range_iter, Ev};
use crate::geom::{cos_degrees, sin_degrees, tan_degrees};
use crate::value::Value;
use crate::{ScadError, Span, MAX_ELEMENTS};

fn n(x: f64) -> Value {
    Value::Num(x)
}

/// `OpenSCAD`'s inverse trigonometry: a whole number of degrees when the forward function gives `x` back exactly.
fn snap(degs: f64, back: impl Fn(f64) -> f64, x: f64) -> f64 {
    let whole = degs.round();
    if back(whole) == x {
        whole
    } else {
        degs
    }
}

fn nums_of(args: &[(Option<String>, Value)]) -> Vec<Option<f64>> {
    args.iter().map(|(_, v)| v.num()).collect()
}

impl Ev {
    /// Calls the built-in function `name`; an unknown name warns and gives `undef`.
    #[allow(clippy::too_many_lines)]
    pub(crate) fn builtin_fn(
        &mut self,
        name: &str,
        args: &[(Option<String>, Value)],
        span: Span,
    ) -> Result<Value, ScadError> {
        let a = |i: usize| args.get(i).map_or(Value::Undef, |(_, v)| v.clone());
        let x = nums_of(args);
        let one = |f: &dyn Fn(f64) -> f64| -> Value {
            match (args.len(), x.first()) {
                (1, Some(Some(v))) => n(f(*v)),
                _ => Value::Undef,
            }
        };
        let v = match name {
            "sin" => one(&sin_degrees),
            "cos" => one(&cos_degrees),
            "tan" => one(&tan_degrees),
            "asin" => one(&|v| snap(v.asin().to_degrees(), sin_degrees, v)),
            "acos" => one(&|v| snap(v.acos().to_degrees(), cos_degrees, v)),
            "atan" => one(&|v| snap(v.atan().to_degrees(), tan_degrees, v)),
            "atan2" => match (x.first(), x.get(1)) {
                (Some(Some(y)), Some(Some(xx))) => {
                    let d = y.atan2(*xx).to_degrees();
                    let w = d.round();
                    n(if (d - w).abs() < 3.0e-14 { w } else { d })
                }
                _ => Value::Undef,
            },
            "abs" => one(&f64::abs),
            "ceil" => one(&f64::ceil),
            "floor" => one(&f64::floor),
            "round" => one(&f64::round),
            "sqrt" => one(&f64::sqrt),
            "exp" => one(&f64::exp),
            "ln" => one(&f64::ln),
            "sign" => one(&|v| {
                if v < 0.0 {
                    -1.0
                } else if v > 0.0 {
                    1.0
                } else {
                    0.0
                }
            }),
            "log" => match (args.len(), x.first(), x.get(1)) {
                (1, Some(Some(v)), _) => n(v.log10()),
                (2, Some(Some(b)), Some(Some(v))) => n(v.ln() / b.ln()),
                _ => Value::Undef,
            },
            "pow" => match (x.first(), x.get(1)) {
                (Some(Some(b)), Some(Some(e))) => n(b.powf(*e)),
                _ => Value::Undef,
            },
            "min" | "max" => {
                let list: Vec<Option<f64>> = if args.len() == 1 {
                    match a(0) {
                        Value::Vector(v) => v.iter().map(Value::num).collect(),
                        Value::Num(v) => vec![Some(v)],
                        _ => vec![None],
                    }
                } else {
                    x.clone()
                };
                let list: Option<Vec<f64>> = list.into_iter().collect();
                match list {
                    Some(l) if !l.is_empty() => {
                        let mut r = l[0];
                        for v in &l[1..] {
                            if (name == "min" && *v < r) || (name == "max" && *v > r) {
                                r = *v;
                            }
                        }
                        n(r)
                    }
                    _ => Value::Undef,
                }
            }
            "norm" => match a(0).list() {
                Some(l) => l
                    .iter()
                    .map(Value::num)
                    .collect::<Option<Vec<f64>>>()
                    .map_or(Value::Undef, |v| {
                        n(v.iter().map(|x| x * x).sum::<f64>().sqrt())
                    }),
                None => Value::Undef,
            },
            "cross" => match (
                a(0).nums(3, true),
                a(1).nums(3, true),
                a(0).nums(2, true),
                a(1).nums(2, true),
            ) {
                (Some(p), Some(q), _, _) => Value::vector(vec![
                    n(p[1] * q[2] - p[2] * q[1]),
                    n(p[2] * q[0] - p[0] * q[2]),
                    n(p[0] * q[1] - p[1] * q[0]),
                ]),
                (_, _, Some(p), Some(q)) => n(p[0] * q[1] - p[1] * q[0]),
                _ => {
                    self.warn(span, "Invalid arguments to cross()".into());
                    Value::Undef
                }
            },
            "len" => match a(0) {
                Value::Vector(v) => n(v.len() as f64),
                Value::Str(s) => n(s.chars().count() as f64),
                _ => {
                    self.warn(span, "len() parameter could not be converted".into());
                    Value::Undef
                }
            },
            "concat" => {
                let mut out = Vec::new();
                for (_, v) in args {
                    match v {
                        Value::Vector(l) => out.extend(l.iter().cloned()),
                        other => out.push(other.clone()),
                    }
                    if out.len() > MAX_ELEMENTS {
                        return Err(self
                            .fatal(span, format!("a list of more than {MAX_ELEMENTS} elements")));
                    }
                }
                Value::vector(out)
            }
            "lookup" => lookup(&a(0), &a(1)),
            "str" => {
                let s: String = args.iter().map(|(_, v)| v.to_str()).collect();
                if s.len() > MAX_ELEMENTS {
                    return Err(self.fatal(
                        span,
                        format!("a string of more than {MAX_ELEMENTS} characters"),
                    ));
                }
                Value::Str(s.into())
            }
            "chr" => {
                let mut s = String::new();
                for (_, v) in args {
                    chr_into(v, &mut s);
                }
                Value::Str(s.into())
            }
            "ord" => match a(0) {
                Value::Str(s) if s.chars().count() == 1 => {
                    n(f64::from(s.chars().next().map_or(0, |c| c as u32)))
                }
                _ => Value::Undef,
            },
            "is_undef" => Value::Bool(matches!(a(0), Value::Undef)),
            "is_num" => Value::Bool(matches!(a(0), Value::Num(v) if !v.is_nan())),
            "is_bool" => Value::Bool(matches!(a(0), Value::Bool(_))),
            "is_string" => Value::Bool(matches!(a(0), Value::Str(_))),
            "is_list" => Value::Bool(matches!(a(0), Value::Vector(_))),
            "is_function" => Value::Bool(matches!(a(0), Value::Function(..))),
            "version" => Value::vector(vec![n(2021.0), n(1.0), n(0.0)]),
            "version_num" => n(20_210_100.0),
            "rands" => self.rands(&x, span)?,
            "search" => search(&a(0), &a(1), x.get(2).copied().flatten()),
            _ => {
                self.warn(span, format!("Ignoring unknown function '{name}'"));
                Value::Undef
            }
        };
        Ok(v)
    }

    /// `rands(min, max, count, seed)`: uniform numbers from a fixed generator (splitmix64), the same for the same
    /// seed; not `OpenSCAD`'s sequence.
    fn rands(&mut self, x: &[Option<f64>], span: Span) -> Result<Value, ScadError> {
        let (Some(Some(lo)), Some(Some(hi)), Some(Some(count))) = (x.first(), x.get(1), x.get(2))
        else {
            self.warn(span, "rands() needs min, max and count numbers".into());
            return Ok(Value::Undef);
        };
        if *count > MAX_ELEMENTS as f64 {
            return Err(self.fatal(span, format!("rands() of more than {MAX_ELEMENTS} numbers")));
        }
        if let Some(Some(seed)) = x.get(3) {
            self.rng = seed.to_bits() ^ 0x9e37_79b9_7f4a_7c15;
        }
        let mut out = Vec::new();
        for _ in 0..(count.max(0.0) as usize) {
            self.rng = self.rng.wrapping_add(0x9e37_79b9_7f4a_7c15);
            let mut z = self.rng;
            z = (z ^ (z >> 30)).wrapping_mul(0xbf58_476d_1ce4_e5b9);
            z = (z ^ (z >> 27)).wrapping_mul(0x94d0_49bb_1331_11eb);
            z ^= z >> 31;
            let u = (z >> 11) as f64 / (1u64 << 53) as f64;
            out.push(n(lo + (hi - lo) * u));
        }
        Ok(Value::vector(out))
    }
}

fn chr_into(v: &Value, s: &mut String) {
    match v {
        Value::Num(c) => {
            if let Some(ch) = char::from_u32(*c as u32).filter(|_| *c >= 1.0) {
                s.push(ch);
            }
        }
        Value::Vector(l) => {
            for x in l.iter() {
                chr_into(x, s);
            }
        }
        Value::Range(b, st, e) if range_count(*b, *st, *e) <= 10_000 => {
            for x in range_iter(*b, *st, *e) {
                chr_into(&Value::Num(x), s);
            }
        }
        _ => {}
    }
}

/// `lookup(key, [[k, v], ...])`: linear interpolation, clamped at the ends.
fn lookup(key: &Value, table: &Value) -> Value {
    let (Some(k), Some(t)) = (key.num(), table.list()) else {
        return Value::Undef;
    };
    let rows: Vec<(f64, f64)> = t
        .iter()
        .filter_map(|r| r.nums(2, false).map(|p| (p[0], p[1])))
        .collect();
    if rows.is_empty() {
        return Value::Undef;
    }
    let mut rows = rows;
    rows.sort_by(|a, b| a.0.total_cmp(&b.0));
    let (first, last) = (rows[0], rows[rows.len() - 1]);
    if k <= first.0 {
        return n(first.1);
    }
    if k >= last.0 {
        return n(last.1);
    }
    for w in rows.windows(2) {
        let (lo, hi) = (w[0], w[1]);
        if k >= lo.0 && k <= hi.0 && hi.0 > lo.0 {
            let f = (k - lo.0) / (hi.0 - lo.0);
            return n(lo.1 + f * (hi.1 - lo.1));
        }
    }
    n(last.1)
}

/// `search(match, in, num_returns)` for numbers, strings and lists of them, column 0 of rows.
fn search(what: &Value, table: &Value, num: Option<f64>) -> Value {
    let items: Vec<Value> = match table {
        Value::Vector(v) => v.as_ref().clone(),
        Value::Str(s) => s
            .chars()
            .map(|c| Value::Str(c.to_string().into()))
            .collect(),
        _ => return Value::Undef,
    };
    let key = |v: &Value| match v {
        Value::Vector(r) => r.first().cloned().unwrap_or(Value::Undef),
        other => other.clone(),
    };
    let find = |needle: &Value, limit: usize| -> Vec<Value> {
        items
            .iter()
            .enumerate()
            .filter(|(_, it)| key(it).equals(needle))
            .take(if limit == 0 { usize::MAX } else { limit })
            .map(|(i, _)| Value::Num(i as f64))
            .collect()
    };
    let limit = num.map_or(1, |x| x.max(0.0) as usize);
    match what {
        Value::Num(_) => {
            let r = find(what, limit);
            if limit == 1 {
                Value::vector(r)
            } else {
                Value::vector(vec![Value::vector(r)])
            }
        }
        Value::Str(s) => Value::vector(
            s.chars()
                .map(|c| {
                    let r = find(&Value::Str(c.to_string().into()), limit);
                    if limit == 1 {
                        r.into_iter()
                            .next()
                            .unwrap_or_else(|| Value::vector(Vec::new()))
                    } else {
                        Value::vector(r)
                    }
                })
                .collect(),
        ),
        Value::Vector(l) => Value::vector(
            l.iter()
                .map(|needle| {
                    let r = find(needle, limit);
                    if limit == 1 {
                        r.into_iter()
                            .next()
                            .unwrap_or_else(|| Value::vector(Vec::new()))
                    } else {
                        Value::vector(r)
                    }
                })
                .collect(),
        ),
        _ => Value::Undef,
    }
}
