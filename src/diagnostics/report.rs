//! [`Report`]: the diagnostics of one run and the sources they point into. It runs the
//! pipeline's stages (`crate::pipeline`, plain functions with plain-data errors) for the
//! command line and the tests and words every error they return; nothing else.

use std::io::Write;
use std::path::Path;

use super::{Diagnostic, SourceMap, pipeline_diagnostic, render, run_failure_diagnostic};
use crate::flat::FlatModel;
use crate::pipeline::{self, Error, LibraryOptions, ReadError, SimulateOptions, SimulationOutcome};
use crate::structure::Analysis;
use crate::syntax::ast::StoredDefinition;

/// Diagnostics of one run, and the sources they point into.
#[derive(Default)]
pub struct Report {
    pub sources: SourceMap,
    pub diagnostics: Vec<Diagnostic>,
}

/// What `check` found in one file: the models and blocks instantiated, and how many of
/// them had at least one error.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq)]
pub struct Checked {
    pub models: usize,
    pub failed: usize,
}

impl Report {
    pub fn new() -> Report {
        Report::default()
    }

    pub fn has_errors(&self) -> bool {
        self.error_count() > 0
    }

    /// The diagnostics that are errors, not warnings.
    pub fn error_count(&self) -> usize {
        (self.diagnostics.iter())
            .filter(|d| d.severity != codespan_reporting::diagnostic::Severity::Warning)
            .count()
    }

    /// All diagnostics as text.
    pub fn render(&self) -> String {
        render(&self.sources, &self.diagnostics)
    }

    /// The pipeline's errors, worded, join the report.
    pub fn add(&mut self, errors: &[Error]) {
        self.diagnostics
            .extend(errors.iter().map(pipeline_diagnostic));
    }

    /// `Ok` as `Some`; an error joins the report.
    fn take<T>(&mut self, result: Result<T, Vec<Error>>) -> Option<T> {
        result.map_err(|errors| self.add(&errors)).ok()
    }

    /// Parses one text. Returns the AST when it parsed.
    pub fn parse_source(&mut self, name: &str, text: &str) -> Option<StoredDefinition> {
        let parsed = pipeline::parse(&mut self.sources, name, text);
        self.take(parsed)
    }

    /// Reads and parses one file; a file that cannot be read is a [`ReadError`].
    pub fn parse_file(&mut self, path: &Path) -> Result<Option<StoredDefinition>, ReadError> {
        let parsed = pipeline::parse_file(&mut self.sources, path)?;
        Ok(self.take(parsed))
    }

    /// [`pipeline::flatten`]: the model `target` (and `model`) names, instantiated.
    pub fn flatten(
        &mut self,
        target: &str,
        model: Option<&str>,
        options: &LibraryOptions,
    ) -> Option<FlatModel> {
        let mut errors = Vec::new();
        let flat = pipeline::flatten(&mut self.sources, &mut errors, target, model, options);
        self.add(&errors);
        flat
    }

    /// Checks one file: loads it and, when the report has no errors yet, instantiates every
    /// model and block in it that is not partial. Returns how many models it found and how
    /// many of them had errors.
    pub fn check_file(
        &mut self,
        path: &Path,
        options: &LibraryOptions,
    ) -> Result<Checked, ReadError> {
        let mut errors = Vec::new();
        let loaded = pipeline::load_models(&mut self.sources, &mut errors, path, options);
        self.add(&errors);
        let (mut library, models) = loaded?;
        if self.has_errors() {
            return Ok(Checked::default());
        }
        let mut failed = 0;
        for &model in &models {
            let mut errors = Vec::new();
            pipeline::instantiate(&mut library, &mut self.sources, &mut errors, model);
            failed += usize::from(errors.iter().any(|e| !e.is_warning()));
            self.add(&errors);
        }
        Ok(Checked {
            models: models.len(),
            failed,
        })
    }

    /// [`pipeline::analyse`]; its error joins the report.
    pub fn analyse(&mut self, flat: &FlatModel) -> Option<Analysis> {
        let analysis = pipeline::analyse(flat).map_err(|e| vec![e]);
        self.take(analysis)
    }

    /// [`pipeline::simulate`]: a model error joins the report (and `None`); so does the
    /// failure of a run that stopped part-way, an outcome with `failure` set.
    pub fn simulate(
        &mut self,
        flat: FlatModel,
        opts: &SimulateOptions,
        out: &mut dyn Write,
    ) -> Option<SimulationOutcome> {
        let outcome = pipeline::simulate(flat, opts, out).map_err(|e| vec![e]);
        let outcome = self.take(outcome)?;
        if let Some(f) = &outcome.failure {
            let diagnostic = run_failure_diagnostic(f, outcome.stats.end_time);
            self.diagnostics.push(diagnostic);
        }
        Some(outcome)
    }
}
