//! An `OpenSCAD` front end: `.scad` programs evaluated into a [`steinitz_csg::Csg`] tree.
//!
//! The language is `OpenSCAD` 2021.01's (lexer, grammar, precedence, scoping, built-in functions and modules); the
//! primitives place their vertices as `OpenSCAD` does, in doubles, and every affine map is applied in doubles to
//! the leaves below it, innermost first, as `OpenSCAD` applies it to their meshes. The leaves become exact through
//! the mesh import rule of the CSG evaluator. `docs/openscad.md` lists what is covered and where results differ
//! from `OpenSCAD`'s.

use std::fmt;
use std::path::Path;

mod ast;
mod builtins;
mod eval;
mod geom;
mod lexer;
mod parser;
mod value;

pub use geom::{cos_degrees, fragments, sin_degrees, tan_degrees};

/// The deepest nesting of module and function calls before evaluation stops with an error.
pub const MAX_CALL_DEPTH: usize = 10_000;

/// The most elements a vector, range or string built by a program may have.
pub const MAX_ELEMENTS: usize = 10_000_000;

/// The most vertices one primitive may have.
pub const MAX_LEAF_VERTICES: u64 = 10_000_000;

/// A place in a source file: its number in the evaluator's file table, line and column (1-based).
#[derive(Clone, Copy, Debug, PartialEq, Eq, Default)]
pub struct Span {
    /// The file's number.
    pub file: u32,
    /// The line, from 1.
    pub line: u32,
    /// The column, from 1, in characters.
    pub col: u32,
}

impl Span {
    /// The place `line`:`col` of file `file`.
    pub fn new(file: u32, line: usize, col: usize) -> Span {
        Span {
            file,
            line: line as u32,
            col: col as u32,
        }
    }
}

/// Why a program could not be evaluated: a syntax error, a missing include, a failed assertion, recursion too
/// deep or a size limit. `OpenSCAD` stops on these too.
#[derive(Clone, Debug, PartialEq, Eq)]
pub struct ScadError {
    /// The file, as given or as found on the include path.
    pub file: String,
    /// The line, from 1 (0 when no line applies).
    pub line: usize,
    /// The column, from 1, where known.
    pub column: Option<usize>,
    /// The message, worded like `OpenSCAD`'s, without the `ERROR: ` prefix.
    pub message: String,
}

impl ScadError {
    /// An error at `file`:`line`(:`column`).
    pub fn new(file: &str, line: usize, column: Option<usize>, message: String) -> ScadError {
        ScadError {
            file: file.to_string(),
            line,
            column,
            message,
        }
    }
}

impl fmt::Display for ScadError {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        write!(
            f,
            "ERROR: {} in file {}, line {}",
            self.message, self.file, self.line
        )?;
        if let Some(c) = self.column {
            write!(f, ", column {c}")?;
        }
        Ok(())
    }
}

impl std::error::Error for ScadError {}

/// Something `OpenSCAD` reports and goes on after: an unknown variable, a bad parameter, a dropped face.
#[derive(Clone, Debug, PartialEq, Eq)]
pub struct ScadWarning {
    /// The file.
    pub file: String,
    /// The line, from 1 (0 when no line applies).
    pub line: usize,
    /// The column, from 1, where known.
    pub column: Option<usize>,
    /// The message, worded like `OpenSCAD`'s, without the `WARNING: ` prefix.
    pub message: String,
    /// How `OpenSCAD` labels it.
    pub level: Level,
}

/// The label `OpenSCAD` prints before a message it goes on after.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Level {
    /// `WARNING:`
    Warning,
    /// `DEPRECATED:` (still works, will not in a later release).
    Deprecated,
    /// `ERROR:` (the object concerned is left out; evaluation goes on).
    Error,
}

impl ScadWarning {
    /// A warning at `file`:`line`(:`column`).
    pub fn new(file: &str, line: usize, column: Option<usize>, message: String) -> ScadWarning {
        ScadWarning {
            file: file.to_string(),
            line,
            column,
            message,
            level: Level::Warning,
        }
    }
}

impl fmt::Display for ScadWarning {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        let level = match self.level {
            Level::Warning => "WARNING",
            Level::Deprecated => "DEPRECATED",
            Level::Error => "ERROR",
        };
        write!(f, "{level}: {}", self.message)?;
        if self.line > 0 {
            write!(f, " in file {}, line {}", self.file, self.line)?;
        }
        Ok(())
    }
}

/// An evaluated program.
#[derive(Clone, Debug)]
pub struct Program {
    /// The solid: the implicit union of the top-level objects (or the `!` subtree).
    pub tree: steinitz_csg::Csg,
    /// What `OpenSCAD` would warn about, in order.
    pub warnings: Vec<ScadWarning>,
    /// The `echo` lines, each as `OpenSCAD` prints it (`ECHO: ...`).
    pub echoes: Vec<String>,
}

/// The text of a source file, refused past the input size limit like every
/// other input ([`steinitz_base::input::read_bounded`]) and when it is not
/// UTF-8 (naming the line).
pub(crate) fn read_source(path: &Path) -> Result<String, String> {
    let bytes = steinitz_base::input::read_bounded(path).map_err(|e| e.to_string())?;
    steinitz_base::input::utf8_text(bytes).map_err(|e| format!("the file is not UTF-8 text: {e}"))
}

/// Evaluates the `OpenSCAD` file at `path`; `defines` are `-D name=value` pairs whose values are `OpenSCAD` expressions
/// that override top-level assignments. `include` and `use` are resolved relative to the including file, then
/// along `OPENSCADPATH`.
///
/// # Errors
/// [`ScadError`] when the file cannot be read, has a syntax error, or evaluation stops (see [`ScadError`]).
pub fn evaluate_file(path: &Path, defines: &[(String, String)]) -> Result<Program, ScadError> {
    let name = path.display().to_string();
    let source = read_source(path).map_err(|e| {
        ScadError::new(
            &name,
            0,
            None,
            format!("Can't open input file '{name}': {e}"),
        )
    })?;
    let dir = path.parent().map(Path::to_path_buf).unwrap_or_default();
    eval::run(source, name, dir, defines.to_vec())
}

/// Evaluates `OpenSCAD` `source` named `name` in messages; `include` and `use` are resolved relative to the current
/// directory, then along `OPENSCADPATH`. See [`evaluate_file`].
///
/// # Errors
/// As [`evaluate_file`].
pub fn evaluate_str(
    source: &str,
    name: &str,
    defines: &[(String, String)],
) -> Result<Program, ScadError> {
    eval::run(
        source.to_string(),
        name.to_string(),
        std::path::PathBuf::from("."),
        defines.to_vec(),
    )
}
