//! The pipeline in one place, one function a stage, each taking the previous stage's result:
//!
//! `parse` (text -> AST) -> `load` (a file or class name -> the class to run) ->
//! `instantiate` (-> [`FlatModel`]) -> `analyse` (-> [`Analysis`]) -> `compile` (->
//! [`CompiledModel`]) -> `solve` (integrates, streaming rows to `write`'s CSV sink).
//! [`flatten`] is load then instantiate, [`simulate`] everything after it; `check` runs
//! [`load_models`] then instantiate on each.
//!
//! Reads files and texts; writes only to the writer it is given. Errors are plain data
//! ([`Error`]), collected in the order found; `diagnostics` words them (its `Report` runs
//! these functions for the command line and the tests).
//!
//! [`Analysis`]: crate::structure::Analysis
//! [`CompiledModel`]: crate::runtime::CompiledModel

use std::path::Path;

use crate::flat::FlatModel;
use crate::instantiate::{self, InstError, InstErrorKind};
use crate::library::{ClassId, Library, LibraryError, LibraryPath};
use crate::structure::StructureError;
use crate::symbolic::TapeError;
use crate::syntax::{self, SourceMap, SyntaxError, ast::FileId, ast::StoredDefinition};

mod args;
mod failure;
#[cfg(test)]
mod loader_tests;
mod simulate;
mod tunable;
pub use args::{MethodArg, RunArgs};
pub use failure::{Changed, Culprits, Domain, DomainCall, EquationRef, RunFailure, RunFailureKind};
pub use simulate::{
    SimulateOptions, SimulationOutcome, analyse, compile, method_name, set_parameters, simulate,
    solve, solver_options,
};
pub use tunable::{TunableModel, compile_tunable, simulate_compiled};

/// A file could not be read at all: a usage error, not a model error.
#[derive(Debug)]
pub struct ReadError {
    pub path: String,
    pub reason: String,
}

/// An error of some stage, plain data; `diagnostics::pipeline_diagnostic` words it.
#[derive(Debug)]
pub enum Error {
    Syntax(SyntaxError),
    /// The file is not UTF-8; `at` is the offset of the first bad byte (E0001).
    NotUtf8 {
        file: FileId,
        at: usize,
    },
    Library(LibraryError),
    Instantiate(Box<InstError>),
    /// A file defines several classes and none was chosen (E0401).
    SeveralClasses {
        target: String,
        classes: Vec<String>,
    },
    Structure(StructureError),
    /// The sorted system could not be compiled to tapes (E0520).
    Compile(TapeError),
    /// The output grid asks for more rows than `limit` (E0524).
    TooManyRows {
        interval: f64,
        start: f64,
        stop: f64,
        rows: f64,
        limit: f64,
    },
    /// `--vars` patterns that match no variable (E0521).
    UnmatchedVars {
        patterns: Vec<String>,
    },
    /// The results cannot be written; the operating system's text (E0522).
    CannotWrite {
        error: String,
    },
    /// `--set` of a name that is no parameter of the model, with close names (E0523).
    UnknownParameter {
        name: String,
        suggestions: Vec<String>,
    },
    /// `--set` of a variable that is not a parameter (E0523).
    NotParameter {
        name: String,
    },
    /// `--set` of a parameter whose value fixed the structure, and what it fixed (E0523).
    StructuralParameter {
        name: String,
        fixed: String,
    },
}

impl Error {
    /// A warning: shown, but the model is accepted (`InstError::is_warning`).
    pub fn is_warning(&self) -> bool {
        matches!(self, Error::Instantiate(e) if e.is_warning())
    }
}

/// Where models come from: `--lib` roots and `MODELICAPATH`, before the embedded library.
#[derive(Clone, Debug, Default)]
pub struct LibraryOptions {
    pub lib_dirs: Vec<std::path::PathBuf>,
    pub modelicapath: Option<std::ffi::OsString>,
}

/// Stage 1: parses one text, kept in `sources`.
pub fn parse(
    sources: &mut SourceMap,
    name: &str,
    text: &str,
) -> Result<StoredDefinition, Vec<Error>> {
    let id = sources.add(name, text);
    syntax::parse(sources.text(id), id)
        .map_err(|errors| errors.into_iter().map(Error::Syntax).collect())
}

/// Reads and parses one file. Text that is not UTF-8 is a model error located at the first
/// bad byte; a file that cannot be read is a [`ReadError`].
pub fn parse_file(
    sources: &mut SourceMap,
    path: &Path,
) -> Result<Result<StoredDefinition, Vec<Error>>, ReadError> {
    let bytes = std::fs::read(path).map_err(|e| ReadError {
        path: path.display().to_string(),
        reason: e.to_string(),
    })?;
    let name = path.display().to_string();
    Ok(match String::from_utf8(bytes) {
        Ok(text) => parse(sources, &name, &text),
        Err(e) => {
            let bad = e.utf8_error().valid_up_to();
            let text = String::from_utf8_lossy(e.as_bytes()).into_owned();
            let at = text[..bad].len();
            let file = sources.add(name, text);
            Err(vec![Error::NotUtf8 { file, at }])
        }
    })
}

/// The library on the path of `options`, nothing loaded yet.
pub fn library(options: &LibraryOptions) -> Library {
    Library::new(LibraryPath::new(
        &options.lib_dirs,
        options.modelicapath.as_deref(),
    ))
}

/// Loads `target` (a `.mo` file, or a class name on the library path), picks the model
/// (`model` chooses among several classes of a file) and instantiates it.
pub fn flatten(
    sources: &mut SourceMap,
    errors: &mut Vec<Error>,
    target: &str,
    model: Option<&str>,
    options: &LibraryOptions,
) -> Option<FlatModel> {
    let mut library = library(options);
    let class = load(&mut library, sources, errors, target, model);
    library_errors(&mut library, errors);
    instantiate(&mut library, sources, errors, class?)
}

/// Stage 2: the class `target` names, loaded with the files it needs.
pub fn load(
    library: &mut Library,
    sources: &mut SourceMap,
    errors: &mut Vec<Error>,
    target: &str,
    model: Option<&str>,
) -> Option<ClassId> {
    let path = Path::new(target);
    let classes = if path.extension().is_some_and(|e| e == "mo") || path.is_file() {
        match library.load_file(path, sources) {
            Ok(classes) => classes,
            Err(e) => {
                errors.push(Error::Library(e));
                return None;
            }
        }
    } else {
        Vec::new()
    };
    let wanted = model.or(if classes.is_empty() {
        Some(target)
    } else {
        None
    });
    match wanted {
        Some(name) => class_named(library, sources, errors, &classes, name),
        None if classes.len() == 1 => Some(classes[0]),
        None => {
            let classes = classes.iter().map(|&c| library.full_name(c)).collect();
            let target = target.to_string();
            errors.push(Error::SeveralClasses { target, classes });
            None
        }
    }
}

/// The class `name` among the file's `classes` or on the library path; else an unknown
/// class with the names closest to it.
fn class_named(
    library: &mut Library,
    sources: &mut SourceMap,
    errors: &mut Vec<Error>,
    classes: &[ClassId],
    name: &str,
) -> Option<ClassId> {
    let in_file = classes
        .iter()
        .copied()
        .find(|&c| library.full_name(c) == name || library.class(c).name == name);
    if let Some(c) = in_file.or_else(|| library.resolve(name, sources)) {
        return Some(c);
    }
    let mut known: Vec<String> = classes.iter().map(|&c| library.full_name(c)).collect();
    known.extend(library.top_level_names().map(str::to_string));
    // `P.Q.Typo`: the members of the longest prefix that exists are the candidates.
    if let Some((prefix, _)) = name.rsplit_once('.')
        && let Some(package) = library.resolve(prefix, sources)
    {
        known.extend(
            library
                .members(package)
                .iter()
                .map(|&m| library.full_name(m)),
        );
    }
    let suggestions = instantiate::suggestions(name, known.iter().map(String::as_str));
    // What went wrong while looking (a missing root, a broken package file) is the
    // cause, so it comes first.
    library_errors(library, errors);
    let kind = InstErrorKind::UnknownClass {
        name: name.to_string(),
        suggestions,
    };
    let error = InstError::new(kind, Default::default());
    errors.push(Error::Instantiate(Box::new(error)));
    None
}

/// The library's errors so far join `errors`.
fn library_errors(library: &mut Library, errors: &mut Vec<Error>) {
    errors.extend(library.take_errors().into_iter().map(Error::Library));
}

/// Stage 2 for `check`: loads one file and lists every model and block in it that is not
/// partial (nested classes included). A file that belongs to a directory package (its
/// directory holds a `package.mo`) is loaded as that package's class, through the library,
/// so that its siblings and its own directory's members are found as the library would
/// find them; any other file is loaded alone. A file that cannot be read is a
/// [`ReadError`]; one that does not load gives no models and its error.
pub fn load_models(
    sources: &mut SourceMap,
    errors: &mut Vec<Error>,
    path: &Path,
    options: &LibraryOptions,
) -> Result<(Library, Vec<ClassId>), ReadError> {
    if let Some(loaded) = load_package_member(sources, errors, path, options) {
        return Ok(loaded);
    }
    let mut library = library(options);
    let classes = match library.load_file(path, sources) {
        Ok(classes) => classes,
        Err(LibraryError::Unreadable { path, reason }) => return Err(ReadError { path, reason }),
        Err(other) => {
            errors.push(Error::Library(other));
            return Ok((library, Vec::new()));
        }
    };
    let mut models = Vec::new();
    for class in classes {
        collect_models(&library, class, &mut models);
    }
    library_errors(&mut library, errors);
    Ok((library, models))
}

/// `path` as a class of a directory package: the library gets the package's root
/// directory first on its path, and the class is found by its qualified name. `None` when
/// the file is not inside a directory package, or the library does not find it there.
fn load_package_member(
    sources: &mut SourceMap,
    errors: &mut Vec<Error>,
    path: &Path,
    options: &LibraryOptions,
) -> Option<(Library, Vec<ClassId>)> {
    let (root, qualified) = directory_package_class(path)?;
    let mut options = options.clone();
    options.lib_dirs.insert(0, root);
    let mut library = library(&options);
    let class = library.resolve(&qualified, sources)?;
    library.load_within(class, sources);
    let mut models = Vec::new();
    collect_models(&library, class, &mut models);
    library_errors(&mut library, errors);
    Some((library, models))
}

/// The root directory and the qualified name of the class a file holds, when the file is
/// part of a directory package: `R/A/B/package.mo` is `A.B` and `R/A/B/C.mo` is `A.B.C`
/// under root `R`, where every directory from `A` down holds a `package.mo`. The path stays
/// as the user wrote it (files are shown as given) unless it runs out of names (`.`).
fn directory_package_class(path: &Path) -> Option<(std::path::PathBuf, String)> {
    let mut dir = parent_dir(path)?;
    if !dir.join("package.mo").is_file() {
        return None;
    }
    let mut names = Vec::new();
    if path.file_name()? != "package.mo" {
        names.push(path.file_stem()?.to_str()?.to_string());
    }
    while dir.join("package.mo").is_file() {
        if dir.file_name().is_none() {
            dir = std::fs::canonicalize(&dir).ok()?;
        }
        names.push(dir.file_name()?.to_str()?.to_string());
        dir = parent_dir(&dir)?;
    }
    names.reverse();
    Some((dir, names.join(".")))
}

/// The directory holding `path`; `.` for a bare file name.
fn parent_dir(path: &Path) -> Option<std::path::PathBuf> {
    let parent = path.parent()?;
    Some(match parent.as_os_str().is_empty() {
        true => std::path::PathBuf::from("."),
        false => parent.to_path_buf(),
    })
}

/// The models and blocks (not partial) in a class and its nested classes.
fn collect_models(library: &Library, class: ClassId, out: &mut Vec<ClassId>) {
    use crate::syntax::ast::{ClassBody, ClassKind};
    if let Some(def) = library.def(class) {
        let long = matches!(def.body, ClassBody::Long { .. });
        if long && !def.partial && matches!(def.kind, ClassKind::Model | ClassKind::Block) {
            out.push(class);
        }
    }
    for &member in library.members(class) {
        collect_models(library, member, out);
    }
}

/// Stage 3: instantiates `class`; the library reads the classes it needs as they are asked
/// for. Problems found reading them (the causes) come before instantiation's errors.
pub fn instantiate(
    library: &mut Library,
    sources: &mut SourceMap,
    errors: &mut Vec<Error>,
    class: ClassId,
) -> Option<FlatModel> {
    library.sync_sources(sources);
    let (result, warnings) = instantiate::instantiate_warned(library, library, class);
    library.sync_sources(sources);
    library_errors(library, errors);
    // Warnings (a default `inner`, E0473) join the errors; `Error::is_warning` tells them.
    errors.extend(
        warnings
            .into_iter()
            .map(|w| Error::Instantiate(Box::new(w))),
    );
    match result {
        Ok(mut flat) => {
            // The derivatives of `smoothOrder` functions that stay calls: whether a body
            // inlines is the symbolic stage's decision, so they are added here.
            crate::symbolic::add_smooth_derivatives(&mut flat);
            Some(flat)
        }
        Err(found) => {
            errors.extend(found.into_iter().map(|e| Error::Instantiate(Box::new(e))));
            None
        }
    }
}
