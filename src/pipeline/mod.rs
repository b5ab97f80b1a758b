//! The pipeline as the command line and the tests run it: read files, parse (and, as later
//! stages land, instantiate and check), and collect diagnostics.
//!
//! Reads files or texts; changes nothing on disk. Errors come back as diagnostics in a
//! [`SourceMap`], ready for `diagnostics::render`.

use codespan_reporting::diagnostic::{Diagnostic, Label};
use std::path::Path;

use crate::diagnostics::{self, SourceMap};
use crate::flat::FlatModel;
use crate::instantiate::{self, InstError, InstErrorKind};
use crate::library::{ClassId, Library, LibraryPath};
use crate::syntax::{self, ast::StoredDefinition};

/// A file could not be read at all: a usage error, not a model error.
#[derive(Debug)]
pub struct ReadError {
    pub path: String,
    pub reason: String,
}

/// Diagnostics of one run, and the sources they point into.
#[derive(Default)]
pub struct Report {
    pub sources: SourceMap,
    pub diagnostics: Vec<diagnostics::Diagnostic>,
}

impl Report {
    pub fn new() -> Report {
        Report::default()
    }

    pub fn has_errors(&self) -> bool {
        !self.diagnostics.is_empty()
    }

    /// All diagnostics as text.
    pub fn render(&self) -> String {
        diagnostics::render(&self.sources, &self.diagnostics)
    }

    /// Parses one text; its errors join the report. Returns the AST when it parsed.
    pub fn parse_source(&mut self, name: &str, text: &str) -> Option<StoredDefinition> {
        let id = self.sources.add(name, text);
        match syntax::parse(self.sources.text(id), id) {
            Ok(def) => Some(def),
            Err(errors) => {
                self.diagnostics
                    .extend(errors.iter().map(diagnostics::syntax_diagnostic));
                None
            }
        }
    }

    /// Reads and parses one file. Text that is not UTF-8 is a model error located at the
    /// first bad byte; a file that cannot be read is a [`ReadError`].
    pub fn parse_file(&mut self, path: &Path) -> Result<Option<StoredDefinition>, ReadError> {
        let bytes = std::fs::read(path).map_err(|e| ReadError {
            path: path.display().to_string(),
            reason: e.to_string(),
        })?;
        let name = path.display().to_string();
        match String::from_utf8(bytes) {
            Ok(text) => Ok(self.parse_source(&name, &text)),
            Err(e) => {
                let bad = e.utf8_error().valid_up_to();
                let text = String::from_utf8_lossy(e.as_bytes()).into_owned();
                let shown = text[..bad].len();
                let id = self.sources.add(name, text);
                self.diagnostics.push(not_utf8(id, shown));
                Ok(None)
            }
        }
    }
}

fn not_utf8(id: syntax::ast::FileId, at: usize) -> diagnostics::Diagnostic {
    Diagnostic::error()
        .with_code("E0001")
        .with_message("the file is not UTF-8 text")
        .with_labels(vec![
            Label::primary(id, at..at).with_message("first byte that is not UTF-8"),
        ])
        .with_notes(vec![
            "Modelica files are stored as UTF-8; convert the file, e.g. `iconv -f latin1 -t utf-8`"
                .into(),
        ])
}

/// Where models come from: `--lib` roots and `MODELICAPATH`, before the embedded library.
#[derive(Clone, Debug, Default)]
pub struct LibraryOptions {
    pub lib_dirs: Vec<std::path::PathBuf>,
    pub modelicapath: Option<std::ffi::OsString>,
}

/// How often instantiation is retried after loading top-level packages it found it needs.
const MAX_LOAD_ROUNDS: usize = 16;

impl Report {
    /// Loads `target` (a `.mo` file, or a class name on the library path), picks the model
    /// (`model` chooses among several classes of a file) and instantiates it.
    pub fn flatten(
        &mut self,
        target: &str,
        model: Option<&str>,
        options: &LibraryOptions,
    ) -> Option<FlatModel> {
        let mut library = Library::new(LibraryPath::new(
            &options.lib_dirs,
            options.modelicapath.as_deref(),
        ));
        let class = self.pick_model(&mut library, target, model);
        self.library_errors(&mut library);
        self.instantiate_loading(&mut library, class?)
    }

    fn pick_model(
        &mut self,
        library: &mut Library,
        target: &str,
        model: Option<&str>,
    ) -> Option<ClassId> {
        let path = Path::new(target);
        let classes = if path.extension().is_some_and(|e| e == "mo") || path.is_file() {
            match library.load_file(path, &mut self.sources) {
                Ok(classes) => classes,
                Err(e) => {
                    self.diagnostics.push(diagnostics::library_diagnostic(&e));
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
            Some(name) => self.class_named(library, &classes, name),
            None if classes.len() == 1 => Some(classes[0]),
            None => {
                let names: Vec<String> = classes.iter().map(|&c| library.full_name(c)).collect();
                let message = format!(
                    "`{target}` defines {} classes: {}; choose one with --model",
                    names.len(),
                    names.join(", ")
                );
                self.diagnostics
                    .push(Diagnostic::error().with_code("E0401").with_message(message));
                None
            }
        }
    }

    fn class_named(
        &mut self,
        library: &mut Library,
        classes: &[ClassId],
        name: &str,
    ) -> Option<ClassId> {
        let in_file = classes
            .iter()
            .copied()
            .find(|&c| library.full_name(c) == name || library.class(c).name == name);
        if let Some(c) = in_file.or_else(|| library.resolve(name, &mut self.sources)) {
            return Some(c);
        }
        let mut known: Vec<String> = classes.iter().map(|&c| library.full_name(c)).collect();
        known.extend(library.top_level_names().map(str::to_string));
        // `P.Q.Typo`: the members of the longest prefix that exists are the candidates.
        if let Some((prefix, _)) = name.rsplit_once('.')
            && let Some(package) = library.resolve(prefix, &mut self.sources)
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
        self.library_errors(library);
        let error = InstError::new(
            InstErrorKind::UnknownClass {
                name: name.to_string(),
                suggestions,
            },
            Default::default(),
        );
        self.diagnostics
            .push(diagnostics::instantiate_diagnostic(&error));
        None
    }

    /// Loads the top-level packages that unknown names start with; whether any was new.
    fn load_missing(&mut self, library: &mut Library, errors: &[InstError]) -> bool {
        let mut loaded = false;
        for e in errors {
            let InstErrorKind::UnknownName { name, .. } = &e.kind else {
                continue;
            };
            let first = name
                .trim_start_matches('.')
                .split('.')
                .next()
                .unwrap_or_default();
            let offered = library.top_level_names().any(|n| n == first);
            if offered && library.find_id(first).is_none() {
                loaded |= library.load_top(first, &mut self.sources).is_some();
            }
        }
        loaded
    }

    fn library_errors(&mut self, library: &mut Library) {
        self.diagnostics.extend(
            library
                .take_errors()
                .iter()
                .map(diagnostics::library_diagnostic),
        );
    }
}

impl Report {
    /// Checks one file: parses it and instantiates every model and block in it that is not
    /// partial (packages are searched). Returns how many models were instantiated.
    pub fn check_file(
        &mut self,
        path: &Path,
        options: &LibraryOptions,
    ) -> Result<usize, ReadError> {
        let mut library = Library::new(LibraryPath::new(
            &options.lib_dirs,
            options.modelicapath.as_deref(),
        ));
        let classes = match library.load_file(path, &mut self.sources) {
            Ok(classes) => classes,
            Err(crate::library::LibraryError::Unreadable { path, reason }) => {
                return Err(ReadError { path, reason });
            }
            Err(other) => {
                self.diagnostics
                    .push(diagnostics::library_diagnostic(&other));
                return Ok(0);
            }
        };
        let mut models = Vec::new();
        for class in classes {
            collect_models(&library, class, &mut models);
        }
        self.library_errors(&mut library);
        if self.has_errors() {
            return Ok(0);
        }
        for &model in &models {
            self.instantiate_loading(&mut library, model);
        }
        Ok(models.len())
    }

    /// Instantiates `class`, loading the top-level packages it turns out to need.
    fn instantiate_loading(&mut self, library: &mut Library, class: ClassId) -> Option<FlatModel> {
        for _ in 0..MAX_LOAD_ROUNDS {
            match instantiate::instantiate(library, class) {
                Ok(flat) => return Some(flat),
                Err(errors) if !self.load_missing(library, &errors) => {
                    self.diagnostics
                        .extend(errors.iter().map(diagnostics::instantiate_diagnostic));
                    self.library_errors(library);
                    return None;
                }
                Err(_) => {}
            }
        }
        None
    }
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

mod failure;
mod simulate;
pub use failure::RunFailure;
pub use simulate::{SimulateOptions, SimulationOutcome, method_name};
