//! The library loader on the fixture trees of `tests/library/`: member order with
//! `package.order` and sub-packages, the rules of section 13.4 (rendered errors as insta
//! snapshots), loading on past broken files, the embedded trees, and root precedence.

use std::ffi::OsStr;
use std::path::{Path, PathBuf};

use hydrosim::diagnostics::{SourceMap, library_diagnostic, render};
use hydrosim::library::{ClassId, Library, LibraryError, LibraryPath, RootOrigin};
use hydrosim::syntax::ast::ClassKind;

/// A library of the fixture roots `tests/library/<name>` only (no embedded trees), loaded.
fn load(names: &[&str]) -> (Library, SourceMap) {
    let mut path = LibraryPath::empty();
    for name in names {
        path.push_dir(Path::new("tests/library").join(name), RootOrigin::Lib);
    }
    load_path(path)
}

fn load_path(path: LibraryPath) -> (Library, SourceMap) {
    let mut library = Library::new(path);
    let mut sources = SourceMap::new();
    library.load_all(&mut sources);
    (library, sources)
}

/// The errors as `hydrosim` prints them.
fn rendered(library: &Library, sources: &SourceMap) -> String {
    let diagnostics: Vec<_> = library.errors().iter().map(library_diagnostic).collect();
    render(sources, &diagnostics)
}

fn codes(library: &Library) -> Vec<&'static str> {
    library.errors().iter().map(LibraryError::code).collect()
}

fn id(library: &Library, name: &str) -> ClassId {
    library
        .find_id(name)
        .unwrap_or_else(|| panic!("`{name}` is not loaded"))
}

#[test]
fn a_package_tree_loads_in_package_order_then_the_rest() {
    let (library, sources) = load(&["ordered"]);
    assert_eq!(rendered(&library, &sources), "");
    assert_eq!(
        library.top_level_names().collect::<Vec<_>>(),
        ["Fluid", "Single"]
    );
    let fluid = id(&library, "Fluid");
    // Listed (the constant `g` is skipped), then package.mo's own classes as written,
    // then the files and directories sorted; `Resources/` has no package.mo.
    assert_eq!(
        library.member_names(fluid),
        [
            "Valves",
            "Pipe",
            "Inline",
            "Pressure",
            "Accumulator",
            "Zeta"
        ]
    );
    // A sub-package without package.order: sorted.
    assert_eq!(
        library.member_names(id(&library, "Fluid.Valves")),
        ["Check", "Relief"]
    );
    assert_eq!(library.find_id("Fluid.Stray"), None);
    assert_eq!(library.find_id("Fluid.Resources"), None);
}

#[test]
fn found_classes_carry_their_definition_file_and_parent() {
    let (library, sources) = load(&["ordered"]);
    let relief = library.find("Fluid.Valves.Relief").unwrap();
    assert_eq!(relief.def.name.name, "Relief");
    assert_eq!(relief.def.kind, ClassKind::Model);
    assert_eq!(
        sources.name(relief.file),
        "tests/library/ordered/Fluid/Valves/Relief.mo"
    );
    assert_eq!(relief.class.parent, Some(id(&library, "Fluid.Valves")));
    assert_eq!(library.full_name(relief.id), "Fluid.Valves.Relief");
    // Classes nested in a file's class and in package.mo are found too.
    let part = library.find("Fluid.Zeta.Part").unwrap();
    assert_eq!(part.def.name.name, "Part");
    let pressure = library.find("Fluid.Pressure").unwrap();
    assert_eq!(
        sources.name(pressure.file),
        "tests/library/ordered/Fluid/package.mo"
    );
    // A top-level package stored as one file.
    assert_eq!(library.member_names(id(&library, "Single")), ["Inner"]);
    assert_eq!(
        library.find_id(".Single.Inner"),
        library.find_id("Single.Inner")
    );
    assert!(library.find("Fluid.Nope").is_none());
}

#[test]
fn a_wrong_within_names_the_file_the_expected_and_the_found_package() {
    let (library, sources) = load(&["within"]);
    assert_eq!(codes(&library), ["E0206", "E0206"]);
    let text = rendered(&library, &sources);
    assert!(text.contains("tests/library/within/P/C.mo"), "{text}");
    assert!(
        text.contains("`within Q;`") && text.contains("package `P`"),
        "{text}"
    );
    insta::assert_snapshot!("within_mismatch", text);
    // The classes still load: a wrong within is reported, not fatal.
    assert!(library.find("P.C").is_some() && library.find("P.Sub.Fine").is_some());
}

#[test]
fn a_package_order_line_naming_nothing_or_repeated_is_an_error() {
    let (library, sources) = load(&["order_missing"]);
    assert_eq!(codes(&library), ["E0211", "E0212"]);
    let text = rendered(&library, &sources);
    insta::assert_snapshot!("order_entry_missing", text);
    assert_eq!(library.member_names(id(&library, "P")), ["A"]);
}

#[test]
fn a_file_defines_one_class_with_its_own_name() {
    let (library, sources) = load(&["name_mismatch"]);
    assert_eq!(codes(&library), ["E0208", "E0209", "E0207"]);
    let text = rendered(&library, &sources);
    insta::assert_snapshot!("class_name_mismatch", text);
    // A misnamed class has no definition; the model stored as a directory is still used.
    assert!(library.find_id("P.C").is_some() && library.find("P.C").is_none());
    assert!(library.find("P.D").is_none());
    assert!(library.find("P.M").is_some());
    assert_eq!(library.find("P.Two").unwrap().def.name.name, "Two");
}

#[test]
fn a_class_stored_twice_is_an_error_naming_both_paths() {
    let (library, sources) = load(&["duplicate"]);
    assert_eq!(codes(&library), ["E0210", "E0210"]);
    let text = rendered(&library, &sources);
    assert!(text.contains("tests/library/duplicate/P/C.mo"), "{text}");
    assert!(
        text.contains("tests/library/duplicate/P/C/package.mo"),
        "{text}"
    );
    insta::assert_snapshot!("duplicate_class", text);
    // The directory wins over the file, and package.mo's own class over `E.mo`.
    assert_eq!(library.find("P.C").unwrap().def.kind, ClassKind::Package);
    let e = library.find("P.E").unwrap();
    assert_eq!(sources.name(e.file), "tests/library/duplicate/P/package.mo");
    assert_eq!(library.member_names(id(&library, "P")), ["E", "C"]);
}

#[test]
fn a_syntax_error_in_one_file_does_not_stop_the_others() {
    let (library, sources) = load(&["syntax_error"]);
    let text = rendered(&library, &sources);
    assert_eq!(codes(&library), ["E0101"], "{text}");
    assert!(
        text.contains("tests/library/syntax_error/P/Bad.mo:3:"),
        "{text}"
    );
    assert!(library.find("P.Good").is_some());
    // The broken file is a member without a definition.
    assert_eq!(library.member_names(id(&library, "P")), ["Bad", "Good"]);
    assert!(library.find("P.Bad").is_none());
}

#[test]
fn the_embedded_tree_holds_the_examples_without_files_on_disk() {
    let mut library = Library::new(LibraryPath::embedded_only());
    let mut sources = SourceMap::new();
    let found = library.resolve("Examples.GasSpringMass", &mut sources);
    assert_eq!(rendered(&library, &sources), "");
    let class = library.class_ref(found.unwrap()).unwrap();
    assert_eq!(class.def.name.name, "GasSpringMass");
    assert_eq!(class.def.kind, ClassKind::Model);
    assert_eq!(
        sources.name(class.file),
        "<embedded>/models/Examples/GasSpringMass.mo"
    );
    let examples = id(&library, "Examples");
    assert_eq!(library.member_names(examples)[0], "GasSpringMass");
    assert_eq!(
        library.top_level_path("Examples").unwrap(),
        "<embedded>/models/Examples/package.mo"
    );
}

#[test]
fn a_lib_root_shadows_the_embedded_package_of_the_same_name() {
    let lib = PathBuf::from("tests/library/shadow");
    let (library, sources) = load_path(LibraryPath::new(&[lib], None));
    assert_eq!(rendered(&library, &sources), "");
    assert_eq!(
        library.top_level_path("Examples").unwrap(),
        "tests/library/shadow/Examples/package.mo"
    );
    assert!(library.find("Examples.Local").is_some());
    assert!(library.find_id("Examples.GasSpringMass").is_none());
}

#[test]
fn modelicapath_comes_after_lib_roots_and_before_the_embedded_trees() {
    let lib = PathBuf::from("tests/library/ordered");
    let modelicapath = OsStr::new("tests/library/shadow");
    let (library, _) = load_path(LibraryPath::new(&[lib], Some(modelicapath)));
    assert!(library.find("Fluid.Pipe").is_some());
    assert!(library.find("Examples.Local").is_some());
    assert!(library.find_id("Examples.GasSpringMass").is_none());
    // A root listed first wins over the same name later.
    let both = OsStr::new("tests/library/shadow");
    let first = PathBuf::from("tests/library/within");
    let (library, _) = load_path(LibraryPath::new(&[first], Some(both)));
    assert!(library.find("P.C").is_some() && library.find("Examples.Local").is_some());
}

#[test]
fn loading_is_lazy_and_once_per_top_level_name() {
    let mut library = Library::new(LibraryPath::new(&[], None));
    let mut sources = SourceMap::new();
    assert!(library.is_empty());
    assert!(
        library.find("Examples.GasSpringMass").is_none(),
        "not loaded yet"
    );
    let first = library.load_top("Examples", &mut sources);
    let size = library.len();
    assert_eq!(library.load_top("Examples", &mut sources), first);
    assert_eq!(library.len(), size);
    assert!(library.find("Examples.GasSpringMass").is_some());
    assert_eq!(library.load_top("NoSuchPackage", &mut sources), None);
}

#[test]
fn single_files_load_under_their_within_name_and_come_first() {
    let mut library = Library::new(LibraryPath::embedded_only());
    let mut sources = SourceMap::new();
    let text =
        "within Examples;\nmodel Mine\n  model Part end Part;\nend Mine;\nmodel Other end Other;";
    let ids = library.load_source("user.mo", text, &mut sources);
    assert_eq!(ids.len(), 2);
    assert_eq!(library.full_name(ids[0]), "Examples.Mine");
    assert_eq!(
        library.find_id("Examples.Mine.Part"),
        library.members(ids[0]).first().copied()
    );
    assert!(
        library
            .resolve("Examples.GasSpringMass", &mut sources)
            .is_some()
    );
    assert!(library.errors().is_empty());
}

#[test]
fn missing_roots_and_roots_that_are_packages_are_errors_with_their_path() {
    let mut path = LibraryPath::empty();
    path.push_dir("tests/library/no_such_dir".into(), RootOrigin::Lib);
    path.push_dir(
        "tests/library/ordered/Fluid".into(),
        RootOrigin::ModelicaPath,
    );
    let (library, sources) = load_path(path);
    assert_eq!(codes(&library), ["E0201", "E0203"]);
    insta::assert_snapshot!("bad_roots", rendered(&library, &sources));
}

#[test]
fn an_unreadable_single_file_is_returned_as_the_error() {
    let mut library = Library::new(LibraryPath::empty());
    let mut sources = SourceMap::new();
    let e = library
        .load_file(Path::new("tests/library/nope.mo"), &mut sources)
        .unwrap_err();
    assert_eq!(e.code(), "E0202");
    assert!(library.errors().is_empty());
}

/// A scratch directory for trees that cannot live in the repository (links, bad bytes).
struct Scratch(PathBuf);

impl Scratch {
    fn new(name: &str) -> Scratch {
        let dir =
            std::env::temp_dir().join(format!("hydrosim-library-{name}-{}", std::process::id()));
        let _ = std::fs::remove_dir_all(&dir);
        std::fs::create_dir_all(&dir).unwrap();
        Scratch(dir)
    }

    fn write(&self, rel: &str, bytes: &[u8]) {
        let path = self.0.join(rel);
        std::fs::create_dir_all(path.parent().unwrap()).unwrap();
        std::fs::write(path, bytes).unwrap();
    }
}

impl Drop for Scratch {
    fn drop(&mut self) {
        let _ = std::fs::remove_dir_all(&self.0);
    }
}

#[test]
fn a_file_that_is_not_utf8_is_located_and_the_others_load() {
    let scratch = Scratch::new("utf8");
    scratch.write("lib/P/package.mo", b"within;\npackage P end P;\n");
    scratch.write(
        "lib/P/Latin.mo",
        b"within P;\nmodel Latin \"caf\xe9\" end Latin;\n",
    );
    scratch.write("lib/P/Fine.mo", b"within P;\nmodel Fine end Fine;\n");
    let mut path = LibraryPath::empty();
    path.push_dir(scratch.0.join("lib"), RootOrigin::Lib);
    let (library, sources) = load_path(path);
    assert_eq!(codes(&library), ["E0001"]);
    let text = rendered(&library, &sources);
    assert!(text.contains("Latin.mo:2:17"), "{text}");
    assert!(library.find("P.Fine").is_some() && library.find("P.Latin").is_none());
}

#[cfg(unix)]
#[test]
fn links_leaving_the_root_or_looping_are_skipped_with_an_error() {
    use std::os::unix::fs::symlink;
    let scratch = Scratch::new("links");
    scratch.write("lib/P/package.mo", b"within;\npackage P end P;\n");
    scratch.write("lib/P/Real.mo", b"within P;\nmodel Real end Real;\n");
    scratch.write(
        "outside/Out/package.mo",
        b"within P;\npackage Out end Out;\n",
    );
    scratch.write(
        "outside/Secret.mo",
        b"within P;\nmodel Secret end Secret;\n",
    );
    let p = scratch.0.join("lib/P");
    symlink(scratch.0.join("outside/Out"), p.join("Out")).unwrap();
    symlink(scratch.0.join("outside/Secret.mo"), p.join("Secret.mo")).unwrap();
    symlink(&p, p.join("Loop")).unwrap();
    symlink(p.join("Real.mo"), p.join("Alias.mo")).unwrap();
    let mut path = LibraryPath::empty();
    path.push_dir(scratch.0.join("lib"), RootOrigin::Lib);
    let (library, sources) = load_path(path);
    let text = rendered(&library, &sources);
    // Alias.mo stays inside the root and is followed: its class is named `Real`. The loop
    // is found when P's directory is listed, before its members' files are read.
    assert_eq!(
        codes(&library),
        ["E0204", "E0204", "E0205", "E0208"],
        "{text}"
    );
    assert!(
        text.contains("lib/P/Out") && text.contains("lib/P/Secret.mo"),
        "{text}"
    );
    assert!(library.find_id("P.Out").is_none() && library.find_id("P.Secret").is_none());
    assert_eq!(library.member_names(id(&library, "P")), ["Alias", "Real"]);
}
