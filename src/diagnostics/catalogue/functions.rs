//! Catalogue entries of the compile-time evaluator, part two (E0318-E0340): function calls,
//! limits and algorithms run while compiling. Each example's model is its last class;
//! `hydrosim check` reports the code.

use super::Explanation;

pub const ENTRIES: &[Explanation] = &[
    Explanation {
        code: "E0318",
        title: "wrong number of arguments",
        explanation: "A function was called with more or fewer arguments than it takes. This is found while hydrosim computes a value when compiling: an array size, a for-range, a subscript or a condition, with the parameters, constants and functions it uses. The message says which of these it was.",
        example: r#"model Pipe
  parameter Integer nCells = 10;
  Real p[div(nCells)](each start = 1e5, each fixed = true);
equation
  der(p) = -p;
end Pipe;
"#,
        fix: "Give as many arguments as the function takes; the message gives both counts.",
    },
    Explanation {
        code: "E0319",
        title: "unknown argument name",
        explanation: "A named argument `f(x = ...)` names no input of the function. This is found while hydrosim computes a value when compiling: an array size, a for-range, a subscript or a condition, with the parameters, constants and functions it uses. The message says which of these it was.",
        example: r#"function cells
  input Real L "pipe length";
  input Real dx = 0.1 "cell length";
  output Integer n;
algorithm
  n := integer(L / dx);
end cells;

model Pipe
  Real p[cells(L = 1, dz = 0.25)](each start = 1e5, each fixed = true);
equation
  der(p) = -p;
end Pipe;
"#,
        fix: "Use an input's name as declared in the function.",
    },
    Explanation {
        code: "E0320",
        title: "argument given twice",
        explanation: "An input of a function is given twice: by position and by name, or by name twice. This is found while hydrosim computes a value when compiling: an array size, a for-range, a subscript or a condition, with the parameters, constants and functions it uses. The message says which of these it was.",
        example: r#"function cells
  input Real L "pipe length";
  input Real dx = 0.1 "cell length";
  output Integer n;
algorithm
  n := integer(L / dx);
end cells;

model Pipe
  Real p[cells(1, L = 2)](each start = 1e5, each fixed = true);
equation
  der(p) = -p;
end Pipe;
"#,
        fix: "Give each input once.",
    },
    Explanation {
        code: "E0321",
        title: "missing argument",
        explanation: "An input of the function has no default value and the call gives none. This is found while hydrosim computes a value when compiling: an array size, a for-range, a subscript or a condition, with the parameters, constants and functions it uses. The message says which of these it was.",
        example: r#"function cells
  input Real L "pipe length";
  input Real dx = 0.1 "cell length";
  output Integer n;
algorithm
  n := integer(L / dx);
end cells;

model Pipe
  Real p[cells(dx = 0.25)](each start = 1e5, each fixed = true);
equation
  der(p) = -p;
end Pipe;
"#,
        fix: "Give the input in the call, or a default in the function (`input Real L = 1;`).",
    },
    Explanation {
        code: "E0322",
        title: "negative size",
        explanation: "A size argument of `fill`, `zeros`, `ones` or a similar function is negative. This is found while hydrosim computes a value when compiling: an array size, a for-range, a subscript or a condition, with the parameters, constants and functions it uses. The message says which of these it was.",
        example: r#"model Pipe
  parameter Integer nCells = -2;
  Real p[size(fill(1e5, nCells), 1)](each start = 1e5, each fixed = true);
equation
  der(p) = -p;
end Pipe;
"#,
        fix: "Give sizes of 0 or more.",
    },
    Explanation {
        code: "E0323",
        title: "no such dimension",
        explanation: "`size(A, k)` or `cat(k, ...)` names a dimension `k` the array does not have. This is found while hydrosim computes a value when compiling: an array size, a for-range, a subscript or a condition, with the parameters, constants and functions it uses. The message says which of these it was.",
        example: r#"model Pipe
  parameter Real lengths[3] = {1, 2, 3};
  Real p[size(lengths, 2)](each start = 1e5, each fixed = true);
equation
  der(p) = -p;
end Pipe;
"#,
        fix: "Use a dimension from 1 to `ndims(A)`.",
    },
    Explanation {
        code: "E0324",
        title: "array too large",
        explanation: "An array has more elements than hydrosim evaluates when compiling (10 million). This is found while hydrosim computes a value when compiling: an array size, a for-range, a subscript or a condition, with the parameters, constants and functions it uses. The message says which of these it was.",
        example: r#"model Pipe
  Real p[size(zeros(100000, 1000), 1)](each start = 1e5, each fixed = true);
equation
  der(p) = -p;
end Pipe;
"#,
        fix: "Use smaller arrays; the limit guards against sizes typed by mistake.",
    },
    Explanation {
        code: "E0325",
        title: "string too long",
        explanation: "A string grows beyond what hydrosim builds when compiling (100 MB). This is found while hydrosim computes a value when compiling: an array size, a for-range, a subscript or a condition, with the parameters, constants and functions it uses. The message says which of these it was.",
        example: r#"function tagLength
  input Integer n;
  output Integer len = 1;
protected
  String tag;
algorithm
  tag := String(n, minimumLength = 200000000);
end tagLength;

model Pipe
  Real p[tagLength(3)](each start = 1e5, each fixed = true);
equation
  der(p) = -p;
end Pipe;
"#,
        fix: "Build shorter strings; the limit guards against a loop that doubles a string.",
    },
    Explanation {
        code: "E0326",
        title: "loop runs too long",
        explanation: "A loop or reduction runs more than 10 million times when compiling, usually a `while` loop whose condition never becomes false. This is found while hydrosim computes a value when compiling: an array size, a for-range, a subscript or a condition, with the parameters, constants and functions it uses. The message says which of these it was.",
        example: r#"model Pipe
  parameter Integer nCells = 100000000;
  Real p[sum(1 for i in 1:nCells)](each start = 1e5, each fixed = true);
equation
  der(p) = -p;
end Pipe;
"#,
        fix: "Check the loop's condition or the range of the reduction.",
    },
    Explanation {
        code: "E0327",
        title: "recursion too deep",
        explanation: "Function calls nest deeper than 1000, usually a recursive function without a case that ends the recursion. This is found while hydrosim computes a value when compiling: an array size, a for-range, a subscript or a condition, with the parameters, constants and functions it uses. The message says which of these it was.",
        example: r#"function cells
  input Integer n;
  output Integer m;
algorithm
  m := cells(n - 1) + 1;
end cells;

model Pipe
  Real p[cells(4)](each start = 1e5, each fixed = true);
equation
  der(p) = -p;
end Pipe;
"#,
        fix: "Give the recursion a terminating case, or write a loop.",
    },
    Explanation {
        code: "E0328",
        title: "external function",
        explanation: "The function has an `external` clause: its body is foreign code, which hydrosim does not run, so its value cannot be computed when compiling. This is found while hydrosim computes a value when compiling: an array size, a for-range, a subscript or a condition, with the parameters, constants and functions it uses. The message says which of these it was.",
        example: r#"function cells
  input Real L;
  output Integer n;
external "C" n = pipe_cells(L);
end cells;

model Pipe
  Real p[cells(2.0)](each start = 1e5, each fixed = true);
equation
  der(p) = -p;
end Pipe;
"#,
        fix: "Give the value as a parameter, or write the function in Modelica.",
    },
    Explanation {
        code: "E0329",
        title: "not a function",
        explanation: "The called name is a class that is neither a function nor a record (a model, a connector, a package). This is found while hydrosim computes a value when compiling: an array size, a for-range, a subscript or a condition, with the parameters, constants and functions it uses. The message says which of these it was.",
        example: r#"model Pipe
  model Cell
    Real p = 1e5;
  end Cell;
  Real p[Cell(3)](each start = 1e5, each fixed = true);
equation
  der(p) = -p;
end Pipe;
"#,
        fix: "Call a function; to use a model's value, give the model a parameter.",
    },
    Explanation {
        code: "E0330",
        title: "function without output",
        explanation: "A function with no output was called in an expression, so the call has no value. This is found while hydrosim computes a value when compiling: an array size, a for-range, a subscript or a condition, with the parameters, constants and functions it uses. The message says which of these it was.",
        example: r#"function check
  input Real L;
algorithm
  assert(L > 0, "length must be positive");
end check;

model Pipe
  Real p[check(2.0)](each start = 1e5, each fixed = true);
equation
  der(p) = -p;
end Pipe;
"#,
        fix: "Give the function an output, or call it as a statement in an algorithm.",
    },
    Explanation {
        code: "E0331",
        title: "too many targets",
        explanation: "`(a, b, c) := f(x)` has more targets than `f` has outputs. This is found while hydrosim computes a value when compiling: an array size, a for-range, a subscript or a condition, with the parameters, constants and functions it uses. The message says which of these it was.",
        example: r#"function geometry
  input Real L;
  output Integer n;
  output Real dx;
algorithm
  n := 4;
  dx := L / n;
end geometry;

function cells
  input Real L;
  output Integer n;
protected
  Real dx;
  Real area;
algorithm
  (n, dx, area) := geometry(L);
end cells;

model Pipe
  Real p[cells(2.0)](each start = 1e5, each fixed = true);
equation
  der(p) = -p;
end Pipe;
"#,
        fix: "Use as many targets as the function has outputs (leave one out with `(a, , c)`).",
    },
    Explanation {
        code: "E0332",
        title: "assertion failed",
        explanation: "An `assert` in a function evaluated when compiling failed (or `terminate` was called); its message says what was violated. This is found while hydrosim computes a value when compiling: an array size, a for-range, a subscript or a condition, with the parameters, constants and functions it uses. The message says which of these it was.",
        example: r#"function cells
  input Real L;
  output Integer n;
algorithm
  assert(L > 0, "the pipe length must be positive");
  n := integer(L / 0.1);
end cells;

model Pipe
  Real p[cells(-1.0)](each start = 1e5, each fixed = true);
equation
  der(p) = -p;
end Pipe;
"#,
        fix: "Give the function arguments that satisfy the assertion.",
    },
    Explanation {
        code: "E0333",
        title: "variable read before it has a value",
        explanation: "A variable of a function is read before any statement assigned it and it has no default. This is found while hydrosim computes a value when compiling: an array size, a for-range, a subscript or a condition, with the parameters, constants and functions it uses. The message says which of these it was.",
        example: r#"function cells
  input Real L;
  output Integer n;
protected
  Real dx;
algorithm
  n := integer(L / dx);
end cells;

model Pipe
  Real p[cells(2.0)](each start = 1e5, each fixed = true);
equation
  der(p) = -p;
end Pipe;
"#,
        fix: "Assign the variable first, or give it a default in its declaration.",
    },
    Explanation {
        code: "E0334",
        title: "output not assigned",
        explanation: "The function returned without assigning one of its outputs, e.g. in a branch of an `if` that does not assign it. This is found while hydrosim computes a value when compiling: an array size, a for-range, a subscript or a condition, with the parameters, constants and functions it uses. The message says which of these it was.",
        example: r#"function cells
  input Real L;
  output Integer n;
algorithm
  if L > 10 then
    n := 10;
  end if;
end cells;

model Pipe
  Real p[cells(2.0)](each start = 1e5, each fixed = true);
equation
  der(p) = -p;
end Pipe;
"#,
        fix: "Assign the output on every path, or give it a default in its declaration.",
    },
    Explanation {
        code: "E0335",
        title: "cannot assign",
        explanation: "An assignment targets something that cannot be assigned: an input of the function, the variable of a `for` loop, or a name that is not a variable of the function. This is found while hydrosim computes a value when compiling: an array size, a for-range, a subscript or a condition, with the parameters, constants and functions it uses. The message says which of these it was.",
        example: r#"function cells
  input Real L;
  output Integer n;
algorithm
  L := max(L, 0.1);
  n := integer(L / 0.1);
end cells;

model Pipe
  Real p[cells(2.0)](each start = 1e5, each fixed = true);
equation
  der(p) = -p;
end Pipe;
"#,
        fix: "Copy the input into a protected variable and assign that.",
    },
    Explanation {
        code: "E0336",
        title: "size differs from the declaration",
        explanation: "A value assigned to a function's variable (or passed as an input) has a size other than the declared one. This is found while hydrosim computes a value when compiling: an array size, a for-range, a subscript or a condition, with the parameters, constants and functions it uses. The message says which of these it was.",
        example: r#"function lengths
  input Real L;
  output Real dx[2];
algorithm
  dx := {L / 3, L / 3, L / 3};
end lengths;

model Pipe
  Real p[size(lengths(2.0), 1)](each start = 1e5, each fixed = true);
equation
  der(p) = -p;
end Pipe;
"#,
        fix: "Declare the size the value has (or `:` for any size), or assign a value of the declared size.",
    },
    Explanation {
        code: "E0337",
        title: "no such record field",
        explanation: "`r.x` names a field the record `r` does not have (or `v` in `v.x` is not a record). This is found while hydrosim computes a value when compiling: an array size, a for-range, a subscript or a condition, with the parameters, constants and functions it uses. The message says which of these it was.",
        example: r#"record Geometry
  Real L;
  Integer nCells;
end Geometry;

function cells
  input Geometry g;
  output Integer n;
algorithm
  n := g.cells;
end cells;

model Pipe
  Real p[cells(Geometry(L = 2, nCells = 4))](each start = 1e5, each fixed = true);
equation
  der(p) = -p;
end Pipe;
"#,
        fix: "Use a field as declared in the record.",
    },
    Explanation {
        code: "E0338",
        title: "`min`/`max` of no elements",
        explanation: "`min` and `max` of an empty array (or a reduction over an empty range) have no value. This is found while hydrosim computes a value when compiling: an array size, a for-range, a subscript or a condition, with the parameters, constants and functions it uses. The message says which of these it was.",
        example: r#"model Pipe
  parameter Integer nCells = 0;
  Real p[max(i for i in 1:nCells)](each start = 1e5, each fixed = true);
equation
  der(p) = -p;
end Pipe;
"#,
        fix: "Make sure the array has elements, or handle the empty case with `if`.",
    },
    Explanation {
        code: "E0339",
        title: "value depends on itself",
        explanation: "The environment found that a value needs itself to be computed. hydrosim itself reports parameter bindings that depend on each other as E0413, so this code is not produced today; it is kept for environments of the evaluator that report cycles themselves.",
        example: "",
        fix: "Give one of the values a definition that does not depend on the others.",
    },
    Explanation {
        code: "E0340",
        title: "not evaluated yet",
        explanation: "The value uses a construct that hydrosim's evaluator does not handle yet (the message names it), such as `extends` with modifications in a function. The construct is valid Modelica. This is found while hydrosim computes a value when compiling: an array size, a for-range, a subscript or a condition, with the parameters, constants and functions it uses. The message says which of these it was.",
        example: r#"function cells
  input Real L "pipe length";
  input Real dx = 0.1 "cell length";
  output Integer n;
algorithm
  n := integer(L / dx);
end cells;

function coarseCells
  extends cells(dx = 0.5);
end coarseCells;

model Pipe
  Real p[coarseCells(2.0)](each start = 1e5, each fixed = true);
equation
  der(p) = -p;
end Pipe;
"#,
        fix: "Rewrite the function without the construct for now, e.g. write the function out in full.",
    },
];
