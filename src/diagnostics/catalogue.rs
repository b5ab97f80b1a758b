//! The error catalogue behind `hydrosim explain CODE`: for each stable code a title, an
//! explanation, a small input that produces it and the fix. The tests check that every
//! example really produces its code, so the catalogue cannot drift from the compiler.

/// One entry of the catalogue.
pub struct Explanation {
    pub code: &'static str,
    pub title: &'static str,
    pub explanation: &'static str,
    /// A file that produces exactly this error.
    pub example: &'static str,
    pub fix: &'static str,
}

pub const CATALOGUE: &[Explanation] = &[
    Explanation {
        code: "E0001",
        title: "the file is not UTF-8 text",
        explanation: "Modelica files are stored as UTF-8. A file saved in another encoding (often \
                      Latin-1 or Windows-1252 for umlauts and degree signs) cannot be read.",
        example: "",
        fix: "Convert the file, e.g. `iconv -f latin1 -t utf-8 Old.mo > New.mo`.",
    },
    Explanation {
        code: "E0101",
        title: "unexpected token",
        explanation: "The parser met a token that cannot stand at this place. The message names what \
                      could have stood there instead; a missing `;` is reported at the end of the line \
                      that lacks it.",
        example: "model Tank\n  Real p = 8e5\n  Real V = 1e-3;\nend Tank;\n",
        fix: "Add or remove the token the message names: here the `;` after `Real p = 8e5`.",
    },
    Explanation {
        code: "E0102",
        title: "class closed with another name",
        explanation: "A long class definition ends with `end` and its own name. A different name \
                      usually means a class was renamed, or an `end` belongs to another class.",
        example: "model A\nend B;\n",
        fix: "Write `end A;`.",
    },
    Explanation {
        code: "E0103",
        title: "unterminated string",
        explanation: "A string literal opened with `\"` is not closed before the end of the file. \
                      Strings may span lines, so the error shows where the string began.",
        example: "model A\n  parameter String s = \"open;\nend A;\n",
        fix: "Close the string with `\"`; write a literal quote inside a string as `\\\"`.",
    },
    Explanation {
        code: "E0104",
        title: "unterminated comment",
        explanation: "A block comment opened with `/*` has no closing `*/`. Block comments do not nest.",
        example: "model A\n  /* a comment that never ends\nend A;\n",
        fix: "Close the comment with `*/`.",
    },
    Explanation {
        code: "E0105",
        title: "`^` chained",
        explanation: "In Modelica `^` takes one primary on each side, so `a^b^c` is not an expression: \
                      the language leaves the grouping to be written.",
        example: "model A\n  Real x = 2^3^2;\nend A;\n",
        fix: "Write `(2^3)^2` or `2^(3^2)`.",
    },
    Explanation {
        code: "E0106",
        title: "relations chained",
        explanation: "A relation has one operator: `0 < x < 1` is not the mathematical double \
                      inequality and is rejected.",
        example: "model A\n  Real x = 0.5;\n  Boolean b = 0 < x < 1;\nend A;\n",
        fix: "Write `0 < x and x < 1`.",
    },
    Explanation {
        code: "E0107",
        title: "sign after an operator",
        explanation: "A sign stands only at the start of an arithmetic expression: `2*-3`, `a + -b` \
                      and `x^-2` are not Modelica, although some tools accept them.",
        example: "model A\n  Real x = 2*-3;\nend A;\n",
        fix: "Put the signed operand in parentheses: `2*(-3)`.",
    },
    Explanation {
        code: "E0108",
        title: "reserved word used as a name",
        explanation: "Keywords such as `end`, `equation`, `flow` or `in` cannot name a component or \
                      class.",
        example: "model A\n  parameter Real flow = 1;\nend A;\n",
        fix: "Choose another name, or quote it: `'flow'` is a name.",
    },
    Explanation {
        code: "E0109",
        title: "positional argument after a named one",
        explanation: "In a call, positional arguments come first and named arguments after them.",
        example: "model A\n  Real x = atan2(u1 = 1, 2);\nend A;\n",
        fix: "Write `atan2(1, u2 = 2)` or name every argument.",
    },
    Explanation {
        code: "E0110",
        title: "malformed reduction",
        explanation: "A reduction such as `sum(e for i in 1:n)` takes exactly one positional \
                      expression before `for`, not a named argument or a function.",
        example: "model A\n  Real x = sum(k = 2 for i in 1:3);\nend A;\n",
        fix: "Write `sum(f(i) for i in 1:3)`, or combine the arguments into one expression.",
    },
    Explanation {
        code: "E0111",
        title: "nesting too deep",
        explanation: "The text nests deeper than hydrosim parses (about 750 levels of parentheses). \
                      No hand-written model comes near this; generated code sometimes does.",
        example: "",
        fix: "Split the expression into intermediate variables, or the class into several.",
    },
    Explanation {
        code: "E0112",
        title: "file too large",
        explanation: "Source offsets are 32-bit; files above about 2 GB are rejected.",
        example: "",
        fix: "Split the file into a package directory, one class per file.",
    },
    Explanation {
        code: "E0113",
        title: "malformed number",
        explanation: "The exponent of a number needs digits after `e` or `E`: `1e5`, `2.5E-3`.",
        example: "model A\n  Real x = 1e;\nend A;\n",
        fix: "Write the exponent's digits, or drop the `e`.",
    },
    Explanation {
        code: "E0114",
        title: "`within` not first",
        explanation: "A `within` clause names the package a file belongs to; it must be the first \
                      thing in the file.",
        example: "model A\nend A;\nwithin P;\n",
        fix: "Move `within P;` to the top of the file.",
    },
    Explanation {
        code: "E0115",
        title: "`=` and `:=` mixed up",
        explanation: "Equations state `lhs = rhs`; statements in an algorithm assign with `:=`.",
        example: "model A\n  Real x;\nequation\n  x := 1;\nend A;\n",
        fix: "Use `=` in `equation` sections and `:=` in `algorithm` sections.",
    },
    Explanation {
        code: "E0116",
        title: "unterminated quoted name",
        explanation: "A quoted name such as `'flow rate'` must close with `'` on the same line.",
        example: "model A\n  Real 'flow rate;\nend A;\n",
        fix: "Close the name with `'`.",
    },
    Explanation {
        code: "E0117",
        title: "misplaced `not`",
        explanation: "`not` stands only at the start of a logical factor: `a < not b` and `not not a` \
                      are not Modelica.",
        example: "model A\n  Boolean b = not not true;\nend A;\n",
        fix: "Put the negated operand in parentheses: `not (not a)`, `a < (not b)`.",
    },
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
    Explanation {
        code: "E0301",
        title: "a name that is neither a local variable nor known to the environment",
        explanation: "A name that is neither a local variable nor known to the environment. It comes from evaluating an expression when compiling (a parameter, an array size, a function call), and is shown inside E0412.",
        example: "",
        fix: "Correct the name, or declare it in the function or model.",
    },
    Explanation {
        code: "E0302",
        title: "a called name that is neither a built-in nor a function the environment knows",
        explanation: "A called name that is neither a built-in nor a function the environment knows. It comes from evaluating an expression when compiling (a parameter, an array size, a function call), and is shown inside E0412.",
        example: "",
        fix: "Correct the function's name, or make the package that defines it visible.",
    },
    Explanation {
        code: "E0303",
        title: "something that has no value at compile time: `der`, `pre`, `time`, a state",
        explanation: "Something that has no value at compile time: `der`, `pre`, `time`, a state. It comes from evaluating an expression when compiling (a parameter, an array size, a function call), and is shown inside E0412.",
        example: "",
        fix: "Only literals, constants, parameters and functions of them can be evaluated when compiling; use a parameter.",
    },
    Explanation {
        code: "E0304",
        title: "a binary operator applied to operands of types it does not take",
        explanation: "A binary operator applied to operands of types it does not take. It comes from evaluating an expression when compiling (a parameter, an array size, a function call), and is shown inside E0412.",
        example: "",
        fix: "The message names the expression and the values involved; correct them.",
    },
    Explanation {
        code: "E0305",
        title: "a unary operator applied to an operand of a type it does not take",
        explanation: "A unary operator applied to an operand of a type it does not take. It comes from evaluating an expression when compiling (a parameter, an array size, a function call), and is shown inside E0412.",
        example: "",
        fix: "The message names the expression and the values involved; correct them.",
    },
    Explanation {
        code: "E0306",
        title: "a value of the wrong type where one type is required",
        explanation: "A value of the wrong type where one type is required. It comes from evaluating an expression when compiling (a parameter, an array size, a function call), and is shown inside E0412.",
        example: "",
        fix: "The message names the expression and the values involved; correct them.",
    },
    Explanation {
        code: "E0307",
        title: "array elements (or concatenated arrays) of incompatible types",
        explanation: "Array elements (or concatenated arrays) of incompatible types. It comes from evaluating an expression when compiling (a parameter, an array size, a function call), and is shown inside E0412.",
        example: "",
        fix: "The message names the expression and the values involved; correct them.",
    },
    Explanation {
        code: "E0308",
        title: "an array operation on operands of sizes that do not fit together",
        explanation: "An array operation on operands of sizes that do not fit together. It comes from evaluating an expression when compiling (a parameter, an array size, a function call), and is shown inside E0412.",
        example: "",
        fix: "The message names the expression and the values involved; correct them.",
    },
    Explanation {
        code: "E0309",
        title: "a subscript outside `1..=size`",
        explanation: "A subscript outside `1..=size`. It comes from evaluating an expression when compiling (a parameter, an array size, a function call), and is shown inside E0412.",
        example: "",
        fix: "The message names the expression and the values involved; correct them.",
    },
    Explanation {
        code: "E0310",
        title: "more subscripts than the value has dimensions",
        explanation: "More subscripts than the value has dimensions. It comes from evaluating an expression when compiling (a parameter, an array size, a function call), and is shown inside E0412.",
        example: "",
        fix: "The message names the expression and the values involved; correct them.",
    },
    Explanation {
        code: "E0311",
        title: "`end` outside the subscripts of an array",
        explanation: "`end` outside the subscripts of an array. It comes from evaluating an expression when compiling (a parameter, an array size, a function call), and is shown inside E0412.",
        example: "",
        fix: "The message names the expression and the values involved; correct them.",
    },
    Explanation {
        code: "E0312",
        title: "division (or `div`, `mod`, `rem`) by zero",
        explanation: "Division (or `div`, `mod`, `rem`) by zero. It comes from evaluating an expression when compiling (a parameter, an array size, a function call), and is shown inside E0412.",
        example: "",
        fix: "Check the values the message shows.",
    },
    Explanation {
        code: "E0313",
        title: "a function applied outside its domain, e.g",
        explanation: "A function applied outside its domain, e.g. `sqrt(-1)`. It comes from evaluating an expression when compiling (a parameter, an array size, a function call), and is shown inside E0412.",
        example: "",
        fix: "Keep the argument inside the function's domain (for `sqrt`, not negative).",
    },
    Explanation {
        code: "E0314",
        title: "an Integer result outside the 64-bit range",
        explanation: "An Integer result outside the 64-bit range. It comes from evaluating an expression when compiling (a parameter, an array size, a function call), and is shown inside E0412.",
        example: "",
        fix: "The message names the expression and the values involved; correct them.",
    },
    Explanation {
        code: "E0315",
        title: "a Real result that is not finite",
        explanation: "A Real result that is not finite. It comes from evaluating an expression when compiling (a parameter, an array size, a function call), and is shown inside E0412.",
        example: "",
        fix: "The message names the expression and the values involved; correct them.",
    },
    Explanation {
        code: "E0316",
        title: "a literal that does not fit its type (an Integer above 2^63 - 1, a Real above 1.8e308)",
        explanation: "A literal that does not fit its type (an Integer above 2^63 - 1, a Real above 1.8e308). It comes from evaluating an expression when compiling (a parameter, an array size, a function call), and is shown inside E0412.",
        example: "",
        fix: "The message names the expression and the values involved; correct them.",
    },
    Explanation {
        code: "E0317",
        title: "a range `a:0:b`",
        explanation: "A range `a:0:b`. It comes from evaluating an expression when compiling (a parameter, an array size, a function call), and is shown inside E0412.",
        example: "",
        fix: "The message names the expression and the values involved; correct them.",
    },
    Explanation {
        code: "E0318",
        title: "a wrong number of arguments",
        explanation: "A wrong number of arguments. It comes from evaluating an expression when compiling (a parameter, an array size, a function call), and is shown inside E0412.",
        example: "",
        fix: "The message names the expression and the values involved; correct them.",
    },
    Explanation {
        code: "E0319",
        title: "a named argument that is not an input of the function",
        explanation: "A named argument that is not an input of the function. It comes from evaluating an expression when compiling (a parameter, an array size, a function call), and is shown inside E0412.",
        example: "",
        fix: "The message names the expression and the values involved; correct them.",
    },
    Explanation {
        code: "E0320",
        title: "an input given twice (by position and by name, or by name twice)",
        explanation: "An input given twice (by position and by name, or by name twice). It comes from evaluating an expression when compiling (a parameter, an array size, a function call), and is shown inside E0412.",
        example: "",
        fix: "The message names the expression and the values involved; correct them.",
    },
    Explanation {
        code: "E0321",
        title: "an input with no argument and no default",
        explanation: "An input with no argument and no default. It comes from evaluating an expression when compiling (a parameter, an array size, a function call), and is shown inside E0412.",
        example: "",
        fix: "The message names the expression and the values involved; correct them.",
    },
    Explanation {
        code: "E0322",
        title: "a size argument (of `fill`, `zeros`, ...) that is negative",
        explanation: "A size argument (of `fill`, `zeros`, ...) that is negative. It comes from evaluating an expression when compiling (a parameter, an array size, a function call), and is shown inside E0412.",
        example: "",
        fix: "The message names the expression and the values involved; correct them.",
    },
    Explanation {
        code: "E0323",
        title: "`size(A, k)` or `cat(k, ...)` with a `k` that is not a dimension of `A`",
        explanation: "`size(A, k)` or `cat(k, ...)` with a `k` that is not a dimension of `A`. It comes from evaluating an expression when compiling (a parameter, an array size, a function call), and is shown inside E0412.",
        example: "",
        fix: "The message names the expression and the values involved; correct them.",
    },
    Explanation {
        code: "E0324",
        title: "an array with more elements than hydrosim evaluates",
        explanation: "An array with more elements than hydrosim evaluates.. It comes from evaluating an expression when compiling (a parameter, an array size, a function call), and is shown inside E0412.",
        example: "",
        fix: "Use smaller arrays; the limit guards against sizes typed by mistake.",
    },
    Explanation {
        code: "E0325",
        title: "a string longer than hydrosim builds",
        explanation: "A string longer than hydrosim builds. It comes from evaluating an expression when compiling (a parameter, an array size, a function call), and is shown inside E0412.",
        example: "",
        fix: "The message names the expression and the values involved; correct them.",
    },
    Explanation {
        code: "E0326",
        title: "a loop (or reduction) with more iterations than hydrosim runs",
        explanation: "A loop (or reduction) with more iterations than hydrosim runs. It comes from evaluating an expression when compiling (a parameter, an array size, a function call), and is shown inside E0412.",
        example: "",
        fix: "Check the loop's condition: it probably never becomes false.",
    },
    Explanation {
        code: "E0327",
        title: "function calls nested deeper than the limit",
        explanation: "Function calls nested deeper than the limit. It comes from evaluating an expression when compiling (a parameter, an array size, a function call), and is shown inside E0412.",
        example: "",
        fix: "Give the recursion a terminating case, or write a loop.",
    },
    Explanation {
        code: "E0328",
        title: "a function with an `external` clause",
        explanation: "A function with an `external` clause. It comes from evaluating an expression when compiling (a parameter, an array size, a function call), and is shown inside E0412.",
        example: "",
        fix: "hydrosim does not execute external code; write the function in Modelica.",
    },
    Explanation {
        code: "E0329",
        title: "a called class that is not a function or record",
        explanation: "A called class that is not a function or record. It comes from evaluating an expression when compiling (a parameter, an array size, a function call), and is shown inside E0412.",
        example: "",
        fix: "The message names the expression and the values involved; correct them.",
    },
    Explanation {
        code: "E0330",
        title: "a function without outputs used in an expression",
        explanation: "A function without outputs used in an expression. It comes from evaluating an expression when compiling (a parameter, an array size, a function call), and is shown inside E0412.",
        example: "",
        fix: "The message names the expression and the values involved; correct them.",
    },
    Explanation {
        code: "E0331",
        title: "`(a, b, c) := f(x)` with more targets than `f` has outputs",
        explanation: "`(a, b, c) := f(x)` with more targets than `f` has outputs. It comes from evaluating an expression when compiling (a parameter, an array size, a function call), and is shown inside E0412.",
        example: "",
        fix: "The message names the expression and the values involved; correct them.",
    },
    Explanation {
        code: "E0332",
        title: "a failed `assert`, or `terminate`",
        explanation: "A failed `assert`, or `terminate`. It comes from evaluating an expression when compiling (a parameter, an array size, a function call), and is shown inside E0412.",
        example: "",
        fix: "The assertion's message says what was violated.",
    },
    Explanation {
        code: "E0333",
        title: "a variable read before it was given a value",
        explanation: "A variable read before it was given a value. It comes from evaluating an expression when compiling (a parameter, an array size, a function call), and is shown inside E0412.",
        example: "",
        fix: "The message names the expression and the values involved; correct them.",
    },
    Explanation {
        code: "E0334",
        title: "a function finished without assigning one of its outputs",
        explanation: "A function finished without assigning one of its outputs. It comes from evaluating an expression when compiling (a parameter, an array size, a function call), and is shown inside E0412.",
        example: "",
        fix: "The message names the expression and the values involved; correct them.",
    },
    Explanation {
        code: "E0335",
        title: "an assignment to something that cannot be assigned",
        explanation: "An assignment to something that cannot be assigned. It comes from evaluating an expression when compiling (a parameter, an array size, a function call), and is shown inside E0412.",
        example: "",
        fix: "The message names the expression and the values involved; correct them.",
    },
    Explanation {
        code: "E0336",
        title: "a value whose size differs from its declaration",
        explanation: "A value whose size differs from its declaration. It comes from evaluating an expression when compiling (a parameter, an array size, a function call), and is shown inside E0412.",
        example: "",
        fix: "The message names the expression and the values involved; correct them.",
    },
    Explanation {
        code: "E0337",
        title: "`r.x` where the record `r` has no field `x`, or `v.x` where `v` is not a record",
        explanation: "`r.x` where the record `r` has no field `x`, or `v.x` where. It comes from evaluating an expression when compiling (a parameter, an array size, a function call), and is shown inside E0412.",
        example: "",
        fix: "The message names the expression and the values involved; correct them.",
    },
    Explanation {
        code: "E0338",
        title: "`min`/`max` of no elements",
        explanation: "`min`/`max` of no elements. It comes from evaluating an expression when compiling (a parameter, an array size, a function call), and is shown inside E0412.",
        example: "",
        fix: "The message names the expression and the values involved; correct them.",
    },
    Explanation {
        code: "E0339",
        title: "the environment found that a value depends on itself",
        explanation: "The environment found that a value depends on itself. It comes from evaluating an expression when compiling (a parameter, an array size, a function call), and is shown inside E0412.",
        example: "",
        fix: "The message names the expression and the values involved; correct them.",
    },
    Explanation {
        code: "E0340",
        title: "a construct the evaluator does not handle yet",
        explanation: "A construct the evaluator does not handle yet. It comes from evaluating an expression when compiling (a parameter, an array size, a function call), and is shown inside E0412.",
        example: "",
        fix: "The message names the expression and the values involved; correct them.",
    },
    Explanation {
        code: "E0401",
        title: "no such class",
        explanation: "The class given to `hydrosim flatten` (or `--model`) is neither in the file nor on the library path (`--lib`, `MODELICAPATH`, the built-in library).",
        example: "",
        fix: "Check the spelling and the full name (`Package.Model`); add the library's directory with `--lib`.",
    },
    Explanation {
        code: "E0402",
        title: "unknown name",
        explanation: "A name in an equation, binding, type or extends clause is not a component of the class, a constant of an enclosing package, `time`, or a class on the library path. Close names are suggested.",
        example: "model A\n  Real pressure;\nequation\n  der(presure) = 1;\nend A;\n",
        fix: "Correct the name as suggested, or declare the component.",
    },
    Explanation {
        code: "E0403",
        title: "modifier of an element that does not exist",
        explanation: "A modification `(k = 2)` names an element the class does not have (or an attribute the type does not have).",
        example: "model A\n  model Part\n    parameter Real k = 1;\n    Real y;\n  equation\n    y = k;\n  end Part;\n  Part part(kk = 2);\nend A;\n",
        fix: "Use the element's name as declared in the class, as suggested.",
    },
    Explanation {
        code: "E0404",
        title: "not a type",
        explanation: "A component is declared with a name that denotes a function or something else that is not a type.",
        example: "",
        fix: "Declare the component with a model, block, connector, record or type.",
    },
    Explanation {
        code: "E0405",
        title: "not supported yet",
        explanation: "The construct is valid Modelica that hydrosim does not handle yet (the message names it). hydrosim reports it rather than misreading the model.",
        example: "model A\n  Real x;\nalgorithm\n  x := 1;\nend A;\n",
        fix: "Rewrite the model without the construct for now.",
    },
    Explanation {
        code: "E0406",
        title: "value must be known when compiling",
        explanation: "Array sizes, for-ranges, conditions of conditional components and subscripts fix the structure of the model and must be computable from literals, parameters and constants.",
        example: "model A\n  parameter Real n = 2.5;\n  Real x[n];\nequation\n  x = {1, 2};\nend A;\n",
        fix: "Make the value an Integer parameter or constant.",
    },
    Explanation {
        code: "E0407",
        title: "shapes do not fit",
        explanation: "The two sides of an equation, the operands of an operator, or two connectors have different array sizes or structures; the message gives both.",
        example: "model A\n  Real a[3];\n  Real b[2];\nequation\n  a = b;\n  der(b) = {1, 2};\nend A;\n",
        fix: "Make the sizes agree, or equate element by element.",
    },
    Explanation {
        code: "E0408",
        title: "not a connector",
        explanation: "`connect` joins connectors (instances of `connector` classes).",
        example: "",
        fix: "Connect the component's ports, not the component.",
    },
    Explanation {
        code: "E0409",
        title: "class extends itself",
        explanation: "A class inherits from itself, directly or through other classes.",
        example: "",
        fix: "Break the cycle of `extends` clauses.",
    },
    Explanation {
        code: "E0410",
        title: "components nest too deeply",
        explanation: "Components nest more than 64 levels deep, usually because a class contains a component of its own class.",
        example: "model A\n  A a;\nend A;\n",
        fix: "Remove the component that repeats its enclosing class.",
    },
    Explanation {
        code: "E0411",
        title: "the model is not balanced",
        explanation: "A model needs as many equations as unknowns (continuous and discrete variables without a binding). The message gives both counts and the variables that appear in no equation.",
        example: "model A\n  Real x;\n  Real y;\nequation\n  der(x) = -x;\nend A;\n",
        fix: "Add the missing equations, or bind the variables that should be parameters.",
    },
    Explanation {
        code: "E0412",
        title: "evaluation failed",
        explanation: "A value needed when compiling could not be computed; the message says why (a division by zero, a wrong type, an assertion in a function...).",
        example: "model A\n  parameter Integer n = div(1, 0);\n  Real x[n];\nequation\n  x = {1};\nend A;\n",
        fix: "Correct the expression as the message says.",
    },
    Explanation {
        code: "E0413",
        title: "parameter bindings depend on each other",
        explanation: "Parameters whose values need each other can never be evaluated: `n = m + 1; m = n`.",
        example: "model A\n  parameter Integer n = m + 1;\n  parameter Integer m = n;\n  Real x[n];\nequation\n  der(x) = {1};\nend A;\n",
        fix: "Give one of them a value that does not depend on the others.",
    },
    Explanation {
        code: "E0414",
        title: "final element modified",
        explanation: "An element declared `final`, or given a value with `final` in a modification or a type definition, keeps that value; a modifier further out may not change it.",
        example: "model A\n  type Pressure = Real(final unit = \"Pa\");\n  Pressure p(unit = \"bar\");\nequation\n  p = 1e5;\nend A;\n",
        fix: "Remove the modification, or drop `final` where the element is defined.",
    },
];

/// The entry for a code such as `E0101` (case-insensitive; `0101` and `101` work too).
pub fn explain(code: &str) -> Option<&'static Explanation> {
    let digits: String = code.trim().trim_start_matches(['E', 'e']).to_string();
    let wanted = format!("E{digits:0>4}");
    CATALOGUE.iter().find(|e| e.code == wanted)
}

/// One entry as text for the terminal.
pub fn render_explanation(e: &Explanation) -> String {
    let mut out = format!("{}: {}\n\n{}\n", e.code, e.title, wrap(e.explanation));
    if !e.example.is_empty() {
        out.push_str("\nExample:\n\n");
        for line in e.example.lines() {
            out.push_str(&format!("    {line}\n"));
        }
    }
    out.push_str(&format!("\nFix: {}\n", wrap(e.fix)));
    out
}

/// The whole catalogue as a Markdown page (`hydrosim explain --all`).
pub fn catalogue_markdown() -> String {
    let mut out = String::from("# hydrosim error codes\n\n");
    for e in CATALOGUE {
        out.push_str(&format!(
            "## {} — {}\n\n{}\n\n",
            e.code, e.title, e.explanation
        ));
        if !e.example.is_empty() {
            out.push_str(&format!("```modelica\n{}```\n\n", e.example));
        }
        out.push_str(&format!("Fix: {}\n\n", e.fix));
    }
    out
}

fn wrap(text: &str) -> String {
    text.split_whitespace().collect::<Vec<_>>().join(" ")
}
