//! The `OpenSCAD` lexer: source text to tokens with their line and column.

use crate::{ScadError, Span};

/// One token of `OpenSCAD` source.
#[derive(Clone, Debug, PartialEq)]
pub enum Tok {
    /// A number literal.
    Number(f64),
    /// A string literal, escapes resolved.
    Str(String),
    /// An identifier (possibly `$`-prefixed) or a keyword.
    Ident(String),
    /// `use <path>`: the path as written.
    Use(String),
    /// `include <path>`: the path as written.
    Include(String),
    /// An operator or punctuation: `<=`, `>=`, `==`, `!=`, `&&`, `||` or one character.
    Punct(&'static str),
    /// The end of the input.
    Eof,
}

/// A token and where it starts.
#[derive(Clone, Debug)]
pub struct Token {
    /// The token.
    pub tok: Tok,
    /// Where it starts.
    pub span: Span,
}

const PUNCT1: &[&str] = &[
    "+", "-", "*", "/", "%", "^", "!", "<", ">", "?", ":", ";", ",", ".", "=", "(", ")", "[", "]",
    "{", "}", "#",
];

/// Splits `src` (from file `file`, number `file_id` in the evaluator's file table) into tokens, ending with [`Tok::Eof`].
///
/// # Errors
/// [`ScadError`] for an unterminated string, comment, `use` or `include`, or a character `OpenSCAD` does not accept.
#[allow(clippy::too_many_lines)]
pub fn lex(src: &str, file: &str, file_id: u32) -> Result<Vec<Token>, ScadError> {
    let chars: Vec<char> = src.chars().collect();
    let mut out = Vec::new();
    let (mut i, mut line, mut col) = (0usize, 1usize, 1usize);
    let err = |line: u32, col: u32, msg: String| {
        ScadError::new(file, line as usize, Some(col as usize), msg)
    };
    macro_rules! bump {
        () => {{
            if chars[i] == '\n' {
                line += 1;
                col = 1;
            } else {
                col += 1;
            }
            i += 1;
        }};
    }
    while i < chars.len() {
        let c = chars[i];
        let span = Span::new(file_id, line, col);
        if c.is_whitespace() {
            bump!();
            continue;
        }
        if c == '/' && chars.get(i + 1) == Some(&'/') {
            while i < chars.len() && chars[i] != '\n' {
                bump!();
            }
            continue;
        }
        if c == '/' && chars.get(i + 1) == Some(&'*') {
            bump!();
            bump!();
            loop {
                if i >= chars.len() {
                    return Err(err(span.line, span.col, "Unterminated comment".into()));
                }
                if chars[i] == '*' && chars.get(i + 1) == Some(&'/') {
                    bump!();
                    bump!();
                    break;
                }
                bump!();
            }
            continue;
        }
        if c == '"' {
            bump!();
            let mut s = String::new();
            loop {
                if i >= chars.len() {
                    return Err(err(span.line, span.col, "Unterminated string".into()));
                }
                let d = chars[i];
                if d == '"' {
                    bump!();
                    break;
                }
                if d == '\\' && i + 1 < chars.len() {
                    let e = chars[i + 1];
                    let simple = match e {
                        'n' => Some('\n'),
                        't' => Some('\t'),
                        'r' => Some('\r'),
                        '\\' => Some('\\'),
                        '"' => Some('"'),
                        _ => None,
                    };
                    if let Some(ch) = simple {
                        s.push(ch);
                        bump!();
                        bump!();
                        continue;
                    }
                    let digits = match e {
                        'x' => 2,
                        'u' => 4,
                        'U' => 6,
                        _ => 0,
                    };
                    if digits > 0 && i + 1 + digits < chars.len() {
                        let hex: String = chars[i + 2..i + 2 + digits].iter().collect();
                        if let Ok(v) = u32::from_str_radix(&hex, 16) {
                            let v = if e == 'x' && v == 0 { 32 } else { v };
                            if e != 'x' || v < 0x80 {
                                s.push(char::from_u32(v).unwrap_or('\u{fffd}'));
                                for _ in 0..digits + 2 {
                                    bump!();
                                }
                                continue;
                            }
                        }
                    }
                    // an unknown escape is kept as written
                    s.push('\\');
                    bump!();
                    continue;
                }
                s.push(d);
                bump!();
            }
            out.push(Token {
                tok: Tok::Str(s),
                span,
            });
            continue;
        }
        if c.is_ascii_digit() || (c == '.' && chars.get(i + 1).is_some_and(char::is_ascii_digit)) {
            let start = i;
            while i < chars.len() && chars[i].is_ascii_digit() {
                bump!();
            }
            if i < chars.len() && chars[i] == '.' {
                bump!();
                while i < chars.len() && chars[i].is_ascii_digit() {
                    bump!();
                }
            }
            if i < chars.len() && (chars[i] == 'e' || chars[i] == 'E') {
                let mut j = i + 1;
                if j < chars.len() && (chars[j] == '+' || chars[j] == '-') {
                    j += 1;
                }
                if j < chars.len() && chars[j].is_ascii_digit() {
                    while i < j {
                        bump!();
                    }
                    while i < chars.len() && chars[i].is_ascii_digit() {
                        bump!();
                    }
                }
            }
            let text: String = chars[start..i].iter().collect();
            // OpenSCAD lets an identifier start with digits (`2d`): a number directly followed by a letter is one
            if i < chars.len()
                && (chars[i].is_ascii_alphanumeric() || chars[i] == '_')
                && !text.contains('.')
            {
                let mut id = text;
                while i < chars.len() && (chars[i].is_ascii_alphanumeric() || chars[i] == '_') {
                    id.push(chars[i]);
                    bump!();
                }
                out.push(Token {
                    tok: Tok::Ident(id),
                    span,
                });
                continue;
            }
            let v: f64 = text
                .parse()
                .map_err(|_| err(span.line, span.col, format!("bad number '{text}'")))?;
            out.push(Token {
                tok: Tok::Number(v),
                span,
            });
            continue;
        }
        if c == '$' || c.is_ascii_alphanumeric() || c == '_' {
            let mut id = String::new();
            id.push(c);
            bump!();
            while i < chars.len() && (chars[i].is_ascii_alphanumeric() || chars[i] == '_') {
                id.push(chars[i]);
                bump!();
            }
            if id == "use" || id == "include" {
                let mut j = i;
                while j < chars.len() && chars[j].is_whitespace() {
                    j += 1;
                }
                if chars.get(j) == Some(&'<') {
                    while i <= j {
                        bump!();
                    }
                    let mut path = String::new();
                    loop {
                        match chars.get(i) {
                            None | Some('\n' | '\r' | '\t') => {
                                return Err(err(
                                    span.line,
                                    span.col,
                                    format!("Unterminated {id} statement"),
                                ))
                            }
                            Some('>') => {
                                bump!();
                                break;
                            }
                            Some(&ch) => {
                                path.push(ch);
                                bump!();
                            }
                        }
                    }
                    let tok = if id == "use" {
                        Tok::Use(path)
                    } else {
                        Tok::Include(path)
                    };
                    out.push(Token { tok, span });
                    continue;
                }
            }
            out.push(Token {
                tok: Tok::Ident(id),
                span,
            });
            continue;
        }
        let two: String = chars[i..(i + 2).min(chars.len())].iter().collect();
        if let Some(p) = ["<=", ">=", "==", "!=", "&&", "||"]
            .iter()
            .find(|p| **p == two)
        {
            bump!();
            bump!();
            out.push(Token {
                tok: Tok::Punct(p),
                span,
            });
            continue;
        }
        let one = c.to_string();
        if let Some(p) = PUNCT1.iter().find(|p| **p == one) {
            bump!();
            out.push(Token {
                tok: Tok::Punct(p),
                span,
            });
            continue;
        }
        return Err(err(
            span.line,
            span.col,
            format!("syntax error: unexpected character '{c}'"),
        ));
    }
    out.push(Token {
        tok: Tok::Eof,
        span: Span::new(file_id, line, col),
    });
    Ok(out)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn tokens_numbers_strings_and_places() {
        let t = lex(
            "a1 = .5e1; // c\n/* d */ $fn=\"x\\ty\\u263A\"; use <l/m.scad>",
            "t",
            3,
        )
        .expect("lexes");
        let toks: Vec<&Tok> = t.iter().map(|t| &t.tok).collect();
        assert_eq!(
            toks,
            [
                &Tok::Ident("a1".into()),
                &Tok::Punct("="),
                &Tok::Number(5.0),
                &Tok::Punct(";"),
                &Tok::Ident("$fn".into()),
                &Tok::Punct("="),
                &Tok::Str("x\ty\u{263a}".into()),
                &Tok::Punct(";"),
                &Tok::Use("l/m.scad".into()),
                &Tok::Eof,
            ]
        );
        assert_eq!(t[4].span, Span::new(3, 2, 9));
    }

    #[test]
    fn operators_of_two_characters() {
        let t = lex("a<=b>=c==d!=e&&f||!g", "t", 0).expect("lexes");
        let p: Vec<&str> = t
            .iter()
            .filter_map(|t| match t.tok {
                Tok::Punct(p) => Some(p),
                _ => None,
            })
            .collect();
        assert_eq!(p, ["<=", ">=", "==", "!=", "&&", "||", "!"]);
    }
}
