//! Catalogue entries of the compile-time evaluator, part one (E0301-E0317): names, types,
//! arrays and arithmetic in values computed while compiling (array sizes, for-ranges,
//! subscripts, conditions). Each example's model is its last class; `hydrosim check`
//! reports the code. Calls and algorithms (E0318-E0340) are in `functions.rs`.

use super::Explanation;

pub const ENTRIES: &[Explanation] = &[
    Explanation {
        code: "E0301",
        title: "unknown name in a computed value",
        explanation: "A name in an expression evaluated when compiling is neither a local variable of the function being run nor a component, parameter or constant of the model. This is found while hydrosim computes a value when compiling: an array size, a for-range, a subscript or a condition, with the parameters, constants and functions it uses. The message says which of these it was.",
        example: r#"function portCount
  input Integer nValves;
  output Integer n;
algorithm
  n := nValves * portsPerValve;
end portCount;

model Manifold
  Real p[portCount(2)](each start = 1e5, each fixed = true);
equation
  der(p) = -p;
end Manifold;
"#,
        fix: "Correct the name, or declare it in the function (as an input or a protected variable).",
    },
    Explanation {
        code: "E0302",
        title: "unknown function",
        explanation: "A called name is neither a built-in function nor a function visible from the call. This is found while hydrosim computes a value when compiling: an array size, a for-range, a subscript or a condition, with the parameters, constants and functions it uses. The message says which of these it was.",
        example: r#"function portCount
  input Integer nValves;
  output Integer n;
algorithm
  n := nValves * portsPerValve(4);
end portCount;

model Manifold
  Real p[portCount(2)](each start = 1e5, each fixed = true);
equation
  der(p) = -p;
end Manifold;
"#,
        fix: "Correct the function's name, or define the function (or make the package that defines it visible).",
    },
    Explanation {
        code: "E0303",
        title: "no value when compiling",
        explanation: "The value needs something that only exists during the simulation: a variable that is not a parameter or constant, `time`, `der`, `pre`, or a parameter without a value. This is found while hydrosim computes a value when compiling: an array size, a for-range, a subscript or a condition, with the parameters, constants and functions it uses. The message says which of these it was.",
        example: r#"model Manifold
  Integer nPorts = 3;
  Real p[nPorts](each start = 1e5, each fixed = true);
equation
  der(p) = -p;
end Manifold;
"#,
        fix: "Only literals, constants, parameters and functions of them can be evaluated when compiling; make the value a parameter.",
    },
    Explanation {
        code: "E0304",
        title: "operator applied to the wrong types",
        explanation: "A binary operator got operands of types it does not take, such as `2 + true` or `\"a\" * 2`. This is found while hydrosim computes a value when compiling: an array size, a for-range, a subscript or a condition, with the parameters, constants and functions it uses. The message says which of these it was.",
        example: r#"model Manifold
  parameter Integer nPorts = 2 + true;
  Real p[nPorts](each start = 1e5, each fixed = true);
equation
  der(p) = -p;
end Manifold;
"#,
        fix: "Convert the operand (`if b then 1 else 0` for a Boolean, `String(x)` for text) or use the operator meant.",
    },
    Explanation {
        code: "E0305",
        title: "unary operator applied to the wrong type",
        explanation: "A sign or `not` got an operand of a type it does not take: `-true`, `not 3`. This is found while hydrosim computes a value when compiling: an array size, a for-range, a subscript or a condition, with the parameters, constants and functions it uses. The message says which of these it was.",
        example: r#"model Manifold
  parameter Boolean twoStage = true;
  parameter Integer nPorts = -twoStage;
  Real p[nPorts](each start = 1e5, each fixed = true);
equation
  der(p) = -p;
end Manifold;
"#,
        fix: "Use `not` for Booleans and the sign for numbers.",
    },
    Explanation {
        code: "E0306",
        title: "value of the wrong type",
        explanation: "A place that requires one type got another: an if-condition that is an Integer, a subscript that is a Real, a `String` argument that is a number. The message names the place and both types. This is found while hydrosim computes a value when compiling: an array size, a for-range, a subscript or a condition, with the parameters, constants and functions it uses. The message says which of these it was.",
        example: r#"model Manifold
  parameter Integer stages = 2;
  parameter Integer nPorts = if stages then 4 else 2;
  Real p[nPorts](each start = 1e5, each fixed = true);
equation
  der(p) = -p;
end Manifold;
"#,
        fix: "Write a value of the required type, e.g. `stages > 1` as the condition.",
    },
    Explanation {
        code: "E0307",
        title: "array elements of different types",
        explanation: "The elements of an array (or the arrays concatenated with `cat`, `[...]`) must have one type; Integers and Reals mix, Booleans and numbers do not. This is found while hydrosim computes a value when compiling: an array size, a for-range, a subscript or a condition, with the parameters, constants and functions it uses. The message says which of these it was.",
        example: r#"model Manifold
  // ports per bank: the third entry was meant to be a number
  Real p[sum({2, 4, true})](each start = 1e5, each fixed = true);
equation
  der(p) = -p;
end Manifold;
"#,
        fix: "Make the elements one type.",
    },
    Explanation {
        code: "E0308",
        title: "array sizes do not fit",
        explanation: "An array operation got operands whose sizes do not fit: `+` of a 2-vector and a 3-vector, `*` of matrices whose inner sizes differ, an array constructor of rows of different lengths. This is found while hydrosim computes a value when compiling: an array size, a for-range, a subscript or a condition, with the parameters, constants and functions it uses. The message says which of these it was.",
        example: r#"model Manifold
  parameter Integer ports[2] = {1, 2};
  parameter Integer extra[3] = {1, 1, 1};
  Real p[sum(ports + extra)](each start = 1e5, each fixed = true);
equation
  der(p) = -p;
end Manifold;
"#,
        fix: "Make the sizes agree; the note says which element-wise operator is meant where there is one.",
    },
    Explanation {
        code: "E0309",
        title: "subscript out of range",
        explanation: "A subscript lies outside `1..size` of its dimension (Modelica arrays start at 1). This is found while hydrosim computes a value when compiling: an array size, a for-range, a subscript or a condition, with the parameters, constants and functions it uses. The message says which of these it was.",
        example: r#"model Manifold
  parameter Integer portsPerBank[3] = {2, 4, 6};
  Real p[portsPerBank[4]](each start = 1e5, each fixed = true);
equation
  der(p) = -p;
end Manifold;
"#,
        fix: "Use a subscript from 1 to the size, or make the array larger.",
    },
    Explanation {
        code: "E0310",
        title: "too many subscripts",
        explanation: "A value has more subscripts than dimensions, e.g. `n[1]` of a scalar `n`. This is found while hydrosim computes a value when compiling: an array size, a for-range, a subscript or a condition, with the parameters, constants and functions it uses. The message says which of these it was.",
        example: r#"model Manifold
  parameter Integer nPorts = 3;
  Real p[nPorts[1]](each start = 1e5, each fixed = true);
equation
  der(p) = -p;
end Manifold;
"#,
        fix: "Drop the extra subscripts, or declare the value as an array.",
    },
    Explanation {
        code: "E0311",
        title: "`end` outside subscripts",
        explanation: "`end` stands for the size of a dimension only inside the subscripts `[...]` of an array. This is found while hydrosim computes a value when compiling: an array size, a for-range, a subscript or a condition, with the parameters, constants and functions it uses. The message says which of these it was.",
        example: r#"function lastPort
  input Integer ports[:];
  output Integer n;
algorithm
  n := end;
end lastPort;

model Manifold
  Real p[lastPort({1, 2})](each start = 1e5, each fixed = true);
equation
  der(p) = -p;
end Manifold;
"#,
        fix: "Write `a[end]` for the last element, or `size(a, 1)` for the size.",
    },
    Explanation {
        code: "E0312",
        title: "division by zero",
        explanation: "A division, `div`, `mod` or `rem` by zero. This is found while hydrosim computes a value when compiling: an array size, a for-range, a subscript or a condition, with the parameters, constants and functions it uses. The message says which of these it was.",
        example: r#"model Pipe
  parameter Integer nCells = 10;
  parameter Integer cellsPerSegment = 0;
  Real p[div(nCells, cellsPerSegment)](each start = 1e5, each fixed = true);
equation
  der(p) = -p;
end Pipe;
"#,
        fix: "Check the values the message shows; give the divisor a value other than zero.",
    },
    Explanation {
        code: "E0313",
        title: "outside the function's domain",
        explanation: "A mathematical function got an argument it is not defined for: `sqrt` of a negative number, `log` of zero, `asin(2)`, a negative base to a Real power. This is found while hydrosim computes a value when compiling: an array size, a for-range, a subscript or a condition, with the parameters, constants and functions it uses. The message says which of these it was.",
        example: r#"model Pipe
  parameter Real area = -4;
  Real p[integer(sqrt(area))](each start = 1e5, each fixed = true);
equation
  der(p) = -p;
end Pipe;
"#,
        fix: "Keep the argument inside the function's domain, as the note says.",
    },
    Explanation {
        code: "E0314",
        title: "Integer overflow",
        explanation: "An Integer result lies outside the 64-bit range (about +-9.2e18). This is found while hydrosim computes a value when compiling: an array size, a for-range, a subscript or a condition, with the parameters, constants and functions it uses. The message says which of these it was.",
        example: r#"model Pipe
  parameter Integer nCells = 9223372036854775807;
  Real p[nCells + 1](each start = 1e5, each fixed = true);
equation
  der(p) = -p;
end Pipe;
"#,
        fix: "Write one operand as a Real (e.g. `2.0`) to compute in floating point, or use smaller values.",
    },
    Explanation {
        code: "E0315",
        title: "Real overflow",
        explanation: "A Real result is not finite (above about 1.8e308). This is found while hydrosim computes a value when compiling: an array size, a for-range, a subscript or a condition, with the parameters, constants and functions it uses. The message says which of these it was.",
        example: r#"model Pipe
  parameter Real L = 1e300;
  Real p[integer(L * L)](each start = 1e5, each fixed = true);
equation
  der(p) = -p;
end Pipe;
"#,
        fix: "Check the values the message shows; the computation probably uses wrong units or a wrong exponent.",
    },
    Explanation {
        code: "E0316",
        title: "number too large",
        explanation: "A literal does not fit its type: an Integer above 2^63 - 1 (9223372036854775807), a Real above 1.8e308. This is found while hydrosim computes a value when compiling: an array size, a for-range, a subscript or a condition, with the parameters, constants and functions it uses. The message says which of these it was.",
        example: r#"model Pipe
  Real p[99999999999999999999](each start = 1e5, each fixed = true);
equation
  der(p) = -p;
end Pipe;
"#,
        fix: "Write a smaller number, or a Real (`1e20`) where an Integer does not fit.",
    },
    Explanation {
        code: "E0317",
        title: "range with step zero",
        explanation: "A range `a:0:b` never reaches its end. This is found while hydrosim computes a value when compiling: an array size, a for-range, a subscript or a condition, with the parameters, constants and functions it uses. The message says which of these it was.",
        example: r#"model Pipe
  Real p[3](each start = 1e5, each fixed = true);
equation
  for i in 1:0:3 loop
    der(p[i]) = 0;
  end for;
end Pipe;
"#,
        fix: "Give the range a step other than 0, or write `a:b` for the step 1.",
    },
];
