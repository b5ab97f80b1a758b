//! Catalogue entries of reading and parsing files: the file itself (E0001) and the syntax
//! (E01xx).

use super::Explanation;

pub const ENTRIES: &[Explanation] = &[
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
];
