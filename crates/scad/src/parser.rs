//! The `OpenSCAD` parser: tokens to a [`Scope`], following the grammar and precedence of `OpenSCAD`'s `parser.y`.

use std::rc::Rc;

use crate::ast::{
    Arg, Assignment, BinOp, Expr, FunctionDef, Inst, Modifiers, ModuleDef, Param, Scope, UnOp,
};
use crate::lexer::{Tok, Token};
use crate::value::Value;
use crate::{ScadError, ScadWarning, Span};

/// Loads the tokens of an `include <path>` (without the final end token).
pub type IncludeFn<'a> = dyn FnMut(&str, Span) -> Result<Vec<Token>, ScadError> + 'a;

/// A parsed file: its top-level scope and its `use <...>` paths.
pub struct ParsedFile {
    /// The top-level scope.
    pub scope: Scope,
    /// The `use` statements: path as written, and where.
    pub uses: Vec<(String, Span)>,
}

struct Parser<'a, 'b> {
    toks: Vec<Token>,
    pos: usize,
    file_name: &'a dyn Fn(u32) -> String,
    include: &'a mut IncludeFn<'b>,
    uses: Vec<(String, Span)>,
    warnings: &'a mut Vec<ScadWarning>,
    depth: usize,
}

/// The deepest nesting of expressions and statements the parser accepts.
pub const MAX_NESTING: usize = 2000;

/// Parses the tokens of one file.
///
/// # Errors
/// [`ScadError`] for a syntax error, naming the file, line and column, or an include that fails.
pub fn parse(
    toks: Vec<Token>,
    file_name: &dyn Fn(u32) -> String,
    include: &mut IncludeFn<'_>,
    warnings: &mut Vec<ScadWarning>,
) -> Result<ParsedFile, ScadError> {
    let mut p = Parser {
        toks,
        pos: 0,
        file_name,
        include,
        uses: Vec::new(),
        warnings,
        depth: 0,
    };
    let mut scope = Scope::default();
    loop {
        p.expand_includes()?;
        if matches!(p.peek(), Tok::Eof) {
            break;
        }
        if let Tok::Use(path) = p.peek().clone() {
            let span = p.span();
            p.pos += 1;
            p.uses.push((path, span));
            continue;
        }
        p.statement(&mut scope)?;
    }
    Ok(ParsedFile {
        scope,
        uses: p.uses,
    })
}

fn describe(t: &Tok) -> String {
    match t {
        Tok::Number(n) => format!("number {n}"),
        Tok::Str(s) => format!("string \"{s}\""),
        Tok::Ident(s) => format!("identifier '{s}'"),
        Tok::Use(_) => "use".into(),
        Tok::Include(_) => "include".into(),
        Tok::Punct(p) => format!("'{p}'"),
        Tok::Eof => "end of input".into(),
    }
}

impl Parser<'_, '_> {
    fn peek(&self) -> &Tok {
        &self.toks[self.pos].tok
    }
    fn peek_at(&self, k: usize) -> &Tok {
        &self.toks[(self.pos + k).min(self.toks.len() - 1)].tok
    }
    fn span(&self) -> Span {
        self.toks[self.pos].span
    }
    fn is(&self, p: &str) -> bool {
        matches!(self.peek(), Tok::Punct(q) if *q == p)
    }
    fn is_kw(&self, k: &str) -> bool {
        matches!(self.peek(), Tok::Ident(q) if q == k)
    }
    fn error_here(&self, what: &str) -> ScadError {
        let s = self.span();
        ScadError::new(
            &(self.file_name)(s.file),
            s.line as usize,
            Some(s.col as usize),
            format!(
                "Parser error: syntax error, unexpected {}{what}",
                describe(self.peek())
            ),
        )
    }
    fn eat(&mut self, p: &str) -> bool {
        if self.is(p) {
            self.pos += 1;
            true
        } else {
            false
        }
    }
    fn expect(&mut self, p: &str) -> Result<(), ScadError> {
        if self.eat(p) {
            Ok(())
        } else {
            Err(self.error_here(&format!(", expecting '{p}'")))
        }
    }
    fn ident(&mut self) -> Result<String, ScadError> {
        if let Tok::Ident(s) = self.peek().clone() {
            self.pos += 1;
            Ok(s)
        } else {
            Err(self.error_here(", expecting an identifier"))
        }
    }

    /// Replaces an `include <...>` token at the current position by the included tokens.
    fn expand_includes(&mut self) -> Result<(), ScadError> {
        while let Tok::Include(path) = self.peek().clone() {
            let span = self.span();
            let toks = (self.include)(&path, span)?;
            self.toks.splice(self.pos..=self.pos, toks);
        }
        Ok(())
    }

    fn add_assignment(
        scope: &mut Scope,
        a: Assignment,
        warnings: &mut Vec<ScadWarning>,
        file: String,
    ) {
        if let Some(old) = scope.assignments.iter_mut().find(|o| o.name == a.name) {
            warnings.push(ScadWarning::new(
                &file,
                a.span.line as usize,
                Some(a.span.col as usize),
                format!(
                    "{} was assigned on line {} but was overwritten",
                    a.name, old.span.line
                ),
            ));
            old.expr = a.expr;
        } else {
            scope.assignments.push(a);
        }
    }

    fn statement(&mut self, scope: &mut Scope) -> Result<(), ScadError> {
        self.enter()?;
        let r = self.statement_inner(scope);
        self.depth -= 1;
        r
    }

    fn statement_inner(&mut self, scope: &mut Scope) -> Result<(), ScadError> {
        self.expand_includes()?;
        if self.eat(";") {
            return Ok(());
        }
        if self.eat("{") {
            loop {
                self.expand_includes()?;
                if self.eat("}") {
                    return Ok(());
                }
                if matches!(self.peek(), Tok::Eof) {
                    return Err(self.error_here(", expecting '}'"));
                }
                self.statement(scope)?;
            }
        }
        if self.is_kw("module") && matches!(self.peek_at(1), Tok::Ident(_)) {
            self.pos += 1;
            let name = self.ident()?;
            self.expect("(")?;
            let params = self.params()?;
            self.expect(")")?;
            let mut body = Scope::default();
            self.statement(&mut body)?;
            scope
                .modules
                .push(Rc::new(ModuleDef { name, params, body }));
            return Ok(());
        }
        if self.is_kw("function") && matches!(self.peek_at(1), Tok::Ident(_)) {
            self.pos += 1;
            let name = self.ident()?;
            self.expect("(")?;
            let params = self.params()?;
            self.expect(")")?;
            self.expect("=")?;
            let body = self.expr()?;
            self.expect(";")?;
            scope
                .functions
                .push(Rc::new(FunctionDef { name, params, body }));
            return Ok(());
        }
        if let (Tok::Ident(name), Tok::Punct("=")) = (self.peek().clone(), self.peek_at(1)) {
            let span = self.span();
            self.pos += 2;
            let expr = self.expr()?;
            self.expect(";")?;
            let file = (self.file_name)(span.file);
            Self::add_assignment(scope, Assignment { name, expr, span }, self.warnings, file);
            return Ok(());
        }
        if let Some(inst) = self.instantiation()? {
            scope.insts.push(inst);
        }
        Ok(())
    }

    /// A child statement: `;`, `{ ... }` (with assignments) or an instantiation, into `scope`.
    fn child_statement(&mut self, scope: &mut Scope) -> Result<(), ScadError> {
        self.expand_includes()?;
        if self.eat(";") {
            return Ok(());
        }
        if self.is("{") {
            return self.statement(scope);
        }
        if let Some(inst) = self.instantiation()? {
            scope.insts.push(inst);
        }
        Ok(())
    }

    fn instantiation(&mut self) -> Result<Option<Inst>, ScadError> {
        self.enter()?;
        let r = self.instantiation_inner();
        self.depth -= 1;
        r
    }

    fn instantiation_inner(&mut self) -> Result<Option<Inst>, ScadError> {
        self.expand_includes()?;
        for (p, which) in [("!", 0), ("#", 1), ("%", 2), ("*", 3)] {
            if self.eat(p) {
                let inner = self.instantiation()?;
                return Ok(inner
                    .map(|mut i| {
                        let m = match &mut i {
                            Inst::Call { modifiers, .. } | Inst::If { modifiers, .. } => modifiers,
                        };
                        match which {
                            0 => m.root = true,
                            1 => m.highlight = true,
                            2 => m.background = true,
                            _ => {}
                        }
                        i
                    })
                    .filter(|_| which != 3));
            }
        }
        let span = self.span();
        if self.is_kw("if") && matches!(self.peek_at(1), Tok::Punct("(")) {
            self.pos += 2;
            let cond = self.expr()?;
            self.expect(")")?;
            let mut then = Scope::default();
            self.child_statement(&mut then)?;
            let otherwise = if self.is_kw("else") {
                self.pos += 1;
                let mut e = Scope::default();
                self.child_statement(&mut e)?;
                Some(Rc::new(e))
            } else {
                None
            };
            return Ok(Some(Inst::If {
                cond,
                then: Rc::new(then),
                otherwise,
                modifiers: Modifiers::default(),
            }));
        }
        let Tok::Ident(name) = self.peek().clone() else {
            return Err(self.error_here(""));
        };
        if matches!(
            name.as_str(),
            "module" | "function" | "else" | "true" | "false" | "undef"
        ) {
            return Err(self.error_here(""));
        }
        self.pos += 1;
        self.expect("(")?;
        let args = self.args(")")?;
        self.expect(")")?;
        let mut children = Scope::default();
        self.child_statement(&mut children)?;
        Ok(Some(Inst::Call {
            name,
            args,
            children: Rc::new(children),
            modifiers: Modifiers::default(),
            span,
        }))
    }

    fn params(&mut self) -> Result<Vec<Param>, ScadError> {
        let mut out = Vec::new();
        loop {
            while self.eat(",") {}
            if self.is(")") {
                return Ok(out);
            }
            let name = self.ident()?;
            let default = if self.eat("=") {
                Some(self.expr()?)
            } else {
                None
            };
            out.push(Param { name, default });
            if !self.is(")") {
                self.expect(",")?;
            }
        }
    }

    fn args(&mut self, close: &str) -> Result<Vec<Arg>, ScadError> {
        let mut out = Vec::new();
        loop {
            while self.eat(",") {}
            if self.is(close) {
                return Ok(out);
            }
            let name = match (self.peek().clone(), self.peek_at(1)) {
                (Tok::Ident(n), Tok::Punct("=")) => {
                    self.pos += 2;
                    Some(n)
                }
                _ => None,
            };
            let expr = self.expr()?;
            out.push(Arg { name, expr });
            if !self.is(close) {
                self.expect(",")?;
            }
        }
    }

    /// `let`, `assert`, `echo` and function literals are expressions of the lowest precedence.
    fn expr(&mut self) -> Result<Expr, ScadError> {
        self.enter()?;
        let r = self.expr_inner();
        self.depth -= 1;
        r
    }

    fn enter(&mut self) -> Result<(), ScadError> {
        self.depth += 1;
        if self.depth > MAX_NESTING {
            let s = self.span();
            return Err(ScadError::new(
                &(self.file_name)(s.file),
                s.line as usize,
                Some(s.col as usize),
                format!("Parser error: nesting deeper than {MAX_NESTING} levels"),
            ));
        }
        Ok(())
    }

    fn expr_inner(&mut self) -> Result<Expr, ScadError> {
        let span = self.span();
        if self.is_kw("function") && matches!(self.peek_at(1), Tok::Punct("(")) {
            self.pos += 2;
            let params = self.params()?;
            self.expect(")")?;
            let body = self.expr()?;
            return Ok(Expr::FuncLit(Rc::new(FunctionDef {
                name: "function".into(),
                params,
                body,
            })));
        }
        for kw in ["let", "assert", "echo"] {
            if self.is_kw(kw) && matches!(self.peek_at(1), Tok::Punct("(")) {
                self.pos += 2;
                let args = self.args(")")?;
                self.expect(")")?;
                if kw == "let" {
                    return Ok(Expr::Let(args, Box::new(self.expr()?)));
                }
                let body = if self.at_expr_end() {
                    None
                } else {
                    Some(Box::new(self.expr()?))
                };
                return Ok(if kw == "assert" {
                    Expr::Assert(args, body, span)
                } else {
                    Expr::Echo(args, body)
                });
            }
        }
        let c = self.binary(0)?;
        if self.eat("?") {
            let a = self.expr()?;
            self.expect(":")?;
            let b = self.expr()?;
            return Ok(Expr::Ternary(Box::new(c), Box::new(a), Box::new(b)));
        }
        Ok(c)
    }

    fn at_expr_end(&self) -> bool {
        matches!(
            self.peek(),
            Tok::Punct(";" | ")" | "]" | "," | ":" | "}") | Tok::Eof
        )
    }

    /// Binary operators by precedence level: `||`, `&&`, equality, comparison, addition, multiplication.
    fn binary(&mut self, level: usize) -> Result<Expr, ScadError> {
        const LEVELS: [&[(&str, BinOp)]; 6] = [
            &[("||", BinOp::Or)],
            &[("&&", BinOp::And)],
            &[("==", BinOp::Eq), ("!=", BinOp::Ne)],
            &[
                ("<", BinOp::Lt),
                ("<=", BinOp::Le),
                (">", BinOp::Gt),
                (">=", BinOp::Ge),
            ],
            &[("+", BinOp::Add), ("-", BinOp::Sub)],
            &[("*", BinOp::Mul), ("/", BinOp::Div), ("%", BinOp::Mod)],
        ];
        if level == LEVELS.len() {
            return self.unary();
        }
        let mut lhs = self.binary(level + 1)?;
        'outer: loop {
            for (p, op) in LEVELS[level] {
                if self.is(p) {
                    let span = self.span();
                    self.pos += 1;
                    let rhs = self.binary(level + 1)?;
                    lhs = Expr::Binary(*op, Box::new(lhs), Box::new(rhs), span);
                    continue 'outer;
                }
            }
            return Ok(lhs);
        }
    }

    fn unary(&mut self) -> Result<Expr, ScadError> {
        self.enter()?;
        let r = self.unary_inner();
        self.depth -= 1;
        r
    }

    fn unary_inner(&mut self) -> Result<Expr, ScadError> {
        let span = self.span();
        if self.eat("+") {
            return self.unary();
        }
        if self.eat("-") {
            return Ok(Expr::Unary(UnOp::Neg, Box::new(self.unary()?), span));
        }
        if self.eat("!") {
            return Ok(Expr::Unary(UnOp::Not, Box::new(self.unary()?), span));
        }
        let base = self.postfix()?;
        if self.is("^") {
            let span = self.span();
            self.pos += 1;
            let e = self.unary()?;
            return Ok(Expr::Binary(BinOp::Pow, Box::new(base), Box::new(e), span));
        }
        Ok(base)
    }

    fn postfix(&mut self) -> Result<Expr, ScadError> {
        let mut e = self.primary()?;
        loop {
            let span = self.span();
            if self.eat("(") {
                let args = self.args(")")?;
                self.expect(")")?;
                e = Expr::Call(Box::new(e), args, span);
            } else if self.eat("[") {
                let i = self.expr()?;
                self.expect("]")?;
                e = Expr::Index(Box::new(e), Box::new(i));
            } else if self.eat(".") {
                let m = self.ident()?;
                e = Expr::Member(Box::new(e), m);
            } else {
                return Ok(e);
            }
        }
    }

    fn primary(&mut self) -> Result<Expr, ScadError> {
        let span = self.span();
        match self.peek().clone() {
            Tok::Number(n) => {
                self.pos += 1;
                Ok(Expr::Lit(Value::Num(n)))
            }
            Tok::Str(s) => {
                self.pos += 1;
                Ok(Expr::Lit(Value::Str(s.into())))
            }
            Tok::Ident(id) => {
                self.pos += 1;
                Ok(match id.as_str() {
                    "true" => Expr::Lit(Value::Bool(true)),
                    "false" => Expr::Lit(Value::Bool(false)),
                    "undef" => Expr::Lit(Value::Undef),
                    _ => Expr::Var(id, span),
                })
            }
            Tok::Punct("(") => {
                self.pos += 1;
                let e = self.expr()?;
                self.expect(")")?;
                Ok(e)
            }
            Tok::Punct("[") => {
                self.pos += 1;
                while self.eat(",") {}
                if self.eat("]") {
                    return Ok(Expr::Vector(Vec::new()));
                }
                let first = self.element()?;
                if self.eat(":") {
                    let second = self.expr()?;
                    if self.eat(":") {
                        let third = self.expr()?;
                        self.expect("]")?;
                        return Ok(Expr::Range(
                            Box::new(first),
                            Some(Box::new(second)),
                            Box::new(third),
                            span,
                        ));
                    }
                    self.expect("]")?;
                    return Ok(Expr::Range(Box::new(first), None, Box::new(second), span));
                }
                let mut items = vec![first];
                loop {
                    if self.eat("]") {
                        return Ok(Expr::Vector(items));
                    }
                    self.expect(",")?;
                    while self.eat(",") {}
                    if self.eat("]") {
                        return Ok(Expr::Vector(items));
                    }
                    items.push(self.element()?);
                }
            }
            _ => Err(self.error_here("")),
        }
    }

    /// A vector element: an expression or a list-comprehension element.
    fn element(&mut self) -> Result<Expr, ScadError> {
        self.enter()?;
        let r = self.element_inner();
        self.depth -= 1;
        r
    }

    fn element_inner(&mut self) -> Result<Expr, ScadError> {
        let span = self.span();
        let next_paren = matches!(self.peek_at(1), Tok::Punct("("));
        if self.is_kw("for") && next_paren {
            self.pos += 2;
            let args = self.args_until_semicolon_or_paren()?;
            if self.eat(";") {
                let cond = self.expr()?;
                self.expect(";")?;
                let update = self.args(")")?;
                self.expect(")")?;
                let body = self.element()?;
                return Ok(Expr::LcForC(
                    args,
                    Box::new(cond),
                    update,
                    Box::new(body),
                    span,
                ));
            }
            self.expect(")")?;
            let mut body = self.element()?;
            for a in args.into_iter().rev() {
                let Some(name) = a.name else {
                    return Err(ScadError::new(
                        &(self.file_name)(span.file),
                        span.line as usize,
                        Some(span.col as usize),
                        "Parser error: for() in a list comprehension needs 'name = list'".into(),
                    ));
                };
                body = Expr::LcFor(name, Box::new(a.expr), Box::new(body), span);
            }
            return Ok(body);
        }
        if self.is_kw("if") && next_paren {
            self.pos += 2;
            let c = self.expr()?;
            self.expect(")")?;
            let a = self.element()?;
            let b = if self.is_kw("else") {
                self.pos += 1;
                Some(Box::new(self.element()?))
            } else {
                None
            };
            return Ok(Expr::LcIf(Box::new(c), Box::new(a), b));
        }
        if self.is_kw("each") {
            self.pos += 1;
            return Ok(Expr::LcEach(Box::new(self.element()?), span));
        }
        if self.is_kw("let") && next_paren {
            // `let` as an element: its body may itself be a comprehension element
            self.pos += 2;
            let args = self.args(")")?;
            self.expect(")")?;
            let body = self.element()?;
            return Ok(Expr::LcLet(args, Box::new(body)));
        }
        if self.is("(") && self.paren_holds_element() {
            self.pos += 1;
            let e = self.element()?;
            self.expect(")")?;
            return Ok(e);
        }
        self.expr()
    }

    /// Whether `( ... )` at the current position starts with a comprehension keyword.
    fn paren_holds_element(&self) -> bool {
        matches!(self.peek_at(1), Tok::Ident(k) if matches!(k.as_str(), "for" | "if" | "each" | "let"))
            && (matches!(self.peek_at(1), Tok::Ident(k) if k == "each")
                || matches!(self.peek_at(2), Tok::Punct("(")))
    }

    fn args_until_semicolon_or_paren(&mut self) -> Result<Vec<Arg>, ScadError> {
        let mut out = Vec::new();
        loop {
            while self.eat(",") {}
            if self.is(")") || self.is(";") {
                return Ok(out);
            }
            let name = match (self.peek().clone(), self.peek_at(1)) {
                (Tok::Ident(n), Tok::Punct("=")) => {
                    self.pos += 2;
                    Some(n)
                }
                _ => None,
            };
            let expr = self.expr()?;
            out.push(Arg { name, expr });
            if !self.is(")") && !self.is(";") {
                self.expect(",")?;
            }
        }
    }
}

/// Parses one expression (a `-D name=value` value), from file `file_id`.
///
/// # Errors
/// [`ScadError`] for a syntax error or trailing tokens.
pub fn parse_expr(toks: Vec<Token>, file_name: &dyn Fn(u32) -> String) -> Result<Expr, ScadError> {
    let mut none = |_: &str, s: Span| -> Result<Vec<Token>, ScadError> {
        Err(ScadError::new(
            &file_name(s.file),
            s.line as usize,
            Some(s.col as usize),
            "include is not an expression".into(),
        ))
    };
    let mut warnings = Vec::new();
    let mut p = Parser {
        toks,
        pos: 0,
        file_name,
        include: &mut none,
        uses: Vec::new(),
        warnings: &mut warnings,
        depth: 0,
    };
    let e = p.expr()?;
    if !matches!(p.peek(), Tok::Eof) {
        return Err(p.error_here(", expecting end of input"));
    }
    Ok(e)
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::lexer::lex;

    fn expr(src: &str) -> String {
        let toks = lex(src, "t", 0).expect("lexes");
        parse_expr(toks, &|_| "t".to_string())
            .expect("parses")
            .to_string()
    }

    fn scope(src: &str) -> (Scope, Vec<ScadWarning>) {
        let toks = lex(src, "t", 0).expect("lexes");
        let mut none = |_: &str, _: Span| -> Result<Vec<Token>, ScadError> { Ok(Vec::new()) };
        let mut w = Vec::new();
        let f = parse(toks, &|_| "t".to_string(), &mut none, &mut w).expect("parses");
        (f.scope, w)
    }

    #[test]
    fn precedence_follows_openscad() {
        assert_eq!(expr("1 + 2 * 3 ^ 2"), "(1 + (2 * (3 ^ 2)))");
        assert_eq!(expr("-2 ^ 2"), "-(2 ^ 2)");
        assert_eq!(expr("2 ^ 3 ^ 2"), "(2 ^ (3 ^ 2))");
        assert_eq!(
            expr("a || b && c == d < e + f * g"),
            "(a || (b && (c == (d < (e + (f * g))))))"
        );
        assert_eq!(expr("1 - 2 - 3"), "((1 - 2) - 3)");
        assert_eq!(expr("a ? b : c ? d : e"), "(a ? b : (c ? d : e))");
        assert_eq!(expr("!a == b"), "(!a == b)");
        assert_eq!(expr("f(1, x = 2)[0].y"), "f(1, x = 2)[0].y");
        assert_eq!(expr("[1 : 2 : 5]"), "[1 : 2 : 5]");
        assert_eq!(
            expr("[for (i = [0 : 3], j = v) if (i > j) i else j]"),
            "[for(i = [0 : 3]) for(j = v) if((i > j)) i else j]"
        );
        assert_eq!(expr("let (a = 1) a + 1"), "let(a = 1) (a + 1)");
        assert_eq!(expr("function (x) x * 2"), "function(x) (x * 2)");
        assert_eq!(expr("[1, 2, ]"), "[1, 2]");
    }

    #[test]
    fn scopes_collect_assignments_first_place_last_value() {
        let (s, w) = scope("a = 1; cube(a); b = 2; a = 3; module m() {} function f() = 1;");
        let names: Vec<(&str, String)> = s
            .assignments
            .iter()
            .map(|a| (a.name.as_str(), a.expr.to_string()))
            .collect();
        assert_eq!(names, [("a", "3".to_string()), ("b", "2".to_string())]);
        assert_eq!(
            (s.insts.len(), s.modules.len(), s.functions.len()),
            (1, 1, 1)
        );
        assert_eq!(w.len(), 1);
    }

    #[test]
    fn modifiers_and_else_attach_to_instantiations() {
        let (s, _) =
            scope("!cube(1); #sphere(); %cylinder(); *cube(2); if (a) cube(); else { sphere(); }");
        assert_eq!(s.insts.len(), 4, "the disabled one is gone");
        let m = |i: usize| match &s.insts[i] {
            Inst::Call { modifiers, .. } | Inst::If { modifiers, .. } => *modifiers,
        };
        assert!(m(0).root && m(1).highlight && m(2).background);
        assert!(matches!(&s.insts[3], Inst::If { otherwise: Some(o), .. } if o.insts.len() == 1));
    }

    #[test]
    fn syntax_errors_name_line_and_column() {
        let toks = lex("cube(1);\n  sphere(;", "t.scad", 0).expect("lexes");
        let mut none = |_: &str, _: Span| -> Result<Vec<Token>, ScadError> { Ok(Vec::new()) };
        let e = parse(toks, &|_| "t.scad".to_string(), &mut none, &mut Vec::new())
            .err()
            .expect("an error");
        assert_eq!((e.line, e.column), (2, Some(10)));
        assert_eq!(e.message, "Parser error: syntax error, unexpected ';'");
    }
}
