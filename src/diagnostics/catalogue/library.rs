//! Catalogue entries of loading libraries: package trees on disk (E02xx).

use super::Explanation;

pub const ENTRIES: &[Explanation] = &[
    Explanation {
        code: "E0201",
        title: "library root missing",
        explanation: "A directory given with `--lib` or in `MODELICAPATH` does not exist. The message says where the root came from.",
        example: "",
        fix: "Correct the path, or drop it from `MODELICAPATH`.",
    },
    Explanation {
        code: "E0202",
        title: "file or directory unreadable",
        explanation: "A file or directory of a library could not be read (permissions, a broken disk, a file removed while loading).",
        example: "",
        fix: "Check the permissions of the path in the message.",
    },
    Explanation {
        code: "E0203",
        title: "a root is itself a package",
        explanation: "A library root is a directory that holds top-level packages, each as `Name/package.mo` or `Name.mo`. This root has a `package.mo` itself, so it is a package, not a root.",
        example: "",
        fix: "Pass the directory above it: `--lib path/to/parent`.",
    },
    Explanation {
        code: "E0204",
        title: "link leaves the root",
        explanation: "A symbolic link inside a library points outside its root. Loading never follows such links, so a library cannot pull in files from elsewhere.",
        example: "",
        fix: "Copy the target into the library, or add its directory as a root of its own.",
    },
    Explanation {
        code: "E0205",
        title: "directory link loops",
        explanation: "A directory link leads back to a directory that contains it; following it would never end.",
        example: "",
        fix: "Remove the link.",
    },
    Explanation {
        code: "E0206",
        title: "wrong `within`",
        explanation: "A file in a package directory must say which package it belongs to: `within P.Q;` for a file in `P/Q/`, `within;` (or nothing) for a top-level package.",
        example: "",
        fix: "Write the `within` clause the message gives.",
    },
    Explanation {
        code: "E0207",
        title: "a file does not hold exactly one class",
        explanation: "A file `C.mo` in a package directory holds the one class `C` (and `package.mo` the package itself).",
        example: "",
        fix: "Move the extra classes into files of their own, or into `package.mo`.",
    },
    Explanation {
        code: "E0208",
        title: "class name differs from the file name",
        explanation: "The class in `C.mo` must be called `C`, so that lookup by file name finds it.",
        example: "",
        fix: "Rename the file or the class.",
    },
    Explanation {
        code: "E0209",
        title: "`package.mo` does not define a package",
        explanation: "The `package.mo` of a directory `P/` must define `package P`.",
        example: "",
        fix: "Write `package P ... end P;` in `P/package.mo`.",
    },
    Explanation {
        code: "E0210",
        title: "class stored twice",
        explanation: "A class exists both as `C.mo` and as `C/package.mo` (or is written in `package.mo` and has a file too). The message says which one is used.",
        example: "",
        fix: "Delete one of them.",
    },
    Explanation {
        code: "E0211",
        title: "`package.order` names a missing class",
        explanation: "Each line of `package.order` names a member of the package; this name has no file, directory or class.",
        example: "",
        fix: "Remove the line or add the class.",
    },
    Explanation {
        code: "E0212",
        title: "`package.order` lists a name twice",
        explanation: "Each member appears once in `package.order`.",
        example: "",
        fix: "Remove the repeated line.",
    },
];
