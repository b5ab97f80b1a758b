//! Classes loaded on demand: instantiation asks the loader for each library name once, the
//! library reads each file once and only the files of classes used, and a missing class is
//! still an unknown name with suggestions.

use std::cell::RefCell;
use std::collections::BTreeMap;

use super::{Error, instantiate, load};
use crate::instantiate::{InstErrorKind, instantiate_with};
use crate::library::{ClassId, ClassLoader, Library, LibraryPath};
use crate::syntax::SourceMap;

static FILES: &[(&str, &str)] = &[
    (
        "lib/Hydraulics/package.mo",
        "within;\npackage Hydraulics\nend Hydraulics;\n",
    ),
    (
        "lib/Hydraulics/Volume.mo",
        "within Hydraulics;\nmodel Volume\n  Real p(start = 1, fixed = true);\nequation\n  der(p) = -p;\nend Volume;\n",
    ),
    (
        "lib/Hydraulics/Pump.mo",
        "within Hydraulics;\nmodel Pump\n  Hydraulics.Volume v1;\n  Hydraulics.Volume v2;\n  Real q;\nequation\n  q = v1.p - v2.p;\nend Pump;\n",
    ),
    // Never used, and it does not even parse: reading it would be an error.
    (
        "lib/Hydraulics/Unused.mo",
        "within Hydraulics;\nmodel Unused Real x end Unused;\n",
    ),
    (
        "lib/Hydraulics/Typos.mo",
        "within Hydraulics;\nmodel Typos\n  Volme v;\n  Hydraulic.Pump p;\n  Hydraulik h;\nend Typos;\n",
    ),
    (
        "lib/Hydraulics/Valves/package.mo",
        "within Hydraulics;\npackage Valves end Valves;\n",
    ),
    (
        "lib/Hydraulics/Valves/Check.mo",
        "within Hydraulics.Valves;\nmodel Check end Check;\n",
    ),
];

const MODEL: &str = "model Circuit\n  Hydraulics.Pump pump;\n  Hydraulics.Volume tank;\n  Hydraulics.Pump spare;\nend Circuit;\n";

fn library() -> (Library, SourceMap) {
    let mut path = LibraryPath::empty();
    path.push_files(FILES, "lib");
    (Library::new(path), SourceMap::new())
}

/// A loader that counts how often each name is asked for, and asks the library.
struct Counting<'l> {
    library: &'l Library,
    asked: RefCell<BTreeMap<String, usize>>,
}

impl ClassLoader for Counting<'_> {
    fn load_class(&self, qualified: &str) -> Option<ClassId> {
        *self
            .asked
            .borrow_mut()
            .entry(qualified.to_string())
            .or_default() += 1;
        self.library.load_class(qualified)
    }
}

fn circuit(library: &mut Library, sources: &mut SourceMap) -> ClassId {
    library.load_source("circuit.mo", MODEL, sources)[0]
}

#[test]
fn each_name_is_asked_for_once_and_each_file_read_once() {
    let (mut library, mut sources) = library();
    let circuit = circuit(&mut library, &mut sources);
    let loader = Counting {
        library: &library,
        asked: RefCell::default(),
    };
    let flat = instantiate_with(&library, &loader, circuit).expect("instantiates");
    assert_eq!(flat.variables.len(), 2 * 3 + 1, "{:?}", flat.variables);
    let asked = loader.asked.into_inner();
    assert_eq!(asked.get("Hydraulics"), Some(&1), "{asked:?}");
    assert!(asked.values().all(|&n| n == 1), "{asked:?}");
    // circuit.mo, Hydraulics/package.mo, Pump.mo and Volume.mo.
    assert_eq!(library.files_read(), 4);
    let flat = instantiate_with(&library, &library, circuit).expect("instantiates again");
    assert_eq!(flat.variables.len(), 7);
    assert_eq!(library.files_read(), 4, "a second run reads nothing again");
    assert!(library.errors().is_empty(), "{:?}", library.errors());
}

#[test]
fn a_package_file_that_is_never_used_is_never_read() {
    let (mut library, mut sources) = library();
    let circuit = circuit(&mut library, &mut sources);
    let mut errors = Vec::new();
    let flat = instantiate(&mut library, &mut sources, &mut errors, circuit);
    assert!(flat.is_some() && errors.is_empty(), "{errors:?}");
    let read: Vec<&str> = (0..sources.len() as u32).map(|f| sources.name(f)).collect();
    assert_eq!(
        read,
        [
            "circuit.mo",
            "<embedded>/lib/Hydraulics/package.mo",
            "<embedded>/lib/Hydraulics/Pump.mo",
            "<embedded>/lib/Hydraulics/Volume.mo",
        ]
    );
    // Reading the whole package (as `hydrosim doc` does) finds the broken file that the
    // run never read.
    let hydraulics = library.find_id("Hydraulics").unwrap();
    library.load_within(hydraulics, &mut sources);
    let codes: Vec<&str> = library.errors().iter().map(|e| e.code()).collect();
    assert_eq!(codes, ["E0101"], "{:?}", library.errors());
}

#[test]
fn a_missing_class_is_an_unknown_name_with_suggestions_from_unread_files() {
    let (mut library, mut sources) = library();
    let mut errors = Vec::new();
    let typos = load(
        &mut library,
        &mut sources,
        &mut errors,
        "Hydraulics.Typos",
        None,
    );
    assert!(errors.is_empty(), "{errors:?}");
    assert!(instantiate(&mut library, &mut sources, &mut errors, typos.unwrap()).is_none());
    let unknown: Vec<(&str, &[String])> = errors
        .iter()
        .filter_map(|e| match e {
            Error::Instantiate(e) => match &e.kind {
                InstErrorKind::UnknownName { name, suggestions } => {
                    Some((name.as_str(), suggestions.as_slice()))
                }
                _ => None,
            },
            _ => None,
        })
        .collect();
    let volume = ["Volume".to_string()];
    let hydraulics = ["Hydraulics".to_string()];
    let expected: [(&str, &[String]); 3] = [
        ("Volme", &volume),
        ("Hydraulic.Pump", &[]),
        ("Hydraulik", &hydraulics),
    ];
    assert_eq!(unknown, expected, "{errors:?}");
    assert_eq!(errors.len(), 3, "{errors:?}");
    // The names of the package's classes come from its directory: no file of them is read.
    let read: Vec<&str> = (0..sources.len() as u32).map(|f| sources.name(f)).collect();
    let typos = "<embedded>/lib/Hydraulics/Typos.mo";
    assert_eq!(read, ["<embedded>/lib/Hydraulics/package.mo", typos]);
}

#[test]
fn a_missing_library_class_named_on_the_command_line_suggests_its_neighbours() {
    let (mut library, mut sources) = library();
    let mut errors = Vec::new();
    assert!(
        load(
            &mut library,
            &mut sources,
            &mut errors,
            "Hydraulics.Pmp",
            None
        )
        .is_none()
    );
    let [Error::Instantiate(e)] = errors.as_slice() else {
        panic!("{errors:?}");
    };
    let InstErrorKind::UnknownClass { name, suggestions } = &e.kind else {
        panic!("{e:?}");
    };
    assert_eq!(name, "Hydraulics.Pmp");
    assert_eq!(suggestions[0], "Hydraulics.Pump", "{suggestions:?}");
    let read: Vec<&str> = (0..sources.len() as u32).map(|f| sources.name(f)).collect();
    assert_eq!(read, ["<embedded>/lib/Hydraulics/package.mo"]);
}
