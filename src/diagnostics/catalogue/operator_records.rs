//! Catalogue entries of operator records and overloaded operators (E0475-E0477, spec 14).

use super::Explanation;

pub const ENTRIES: &[Explanation] = &[
    Explanation {
        code: "E0475",
        title: "no operator function matches",
        explanation: "An operator applied to an operator record (`a * b`, `-a`, `a == b`) is a \
                      call of one of the functions its operand records define for it (`operator \
                      '*'`, spec 14.5, 14.6): the one whose inputs the operands match, Integer and \
                      Real counting as one type. When none matches directly, an operand may be \
                      converted once through the other input's record constructor (`2 * c` is \
                      `Complex.'*'.multiply(Complex(2), c)`). A constructor call `C(...)` of an \
                      operator record with an operator `'constructor'` calls the constructor \
                      function its arguments match (spec 14.3). Here no function matches: the \
                      record defines no such operator, or none for these argument types.",
        example: "package A\n  operator record V\n    Real x;\n    Real y;\n    encapsulated operator \
                  function '+'\n      import A.V;\n      input V a;\n      input V b;\n      output V c;\n    \
                  algorithm\n      c := V(a.x + b.x, a.y + b.y);\n    end '+';\n  end V;\n  model M\n    \
                  V a = V(1, 2);\n    V d = a - a;\n  end M;\nend A;\n",
        fix: "Define the operator in the operator record (`encapsulated operator function '-'`), \
              or write the operation on the fields: `V(a.x - b.x, a.y - b.y)`.",
    },
    Explanation {
        code: "E0476",
        title: "several operator functions match",
        explanation: "The matching rules of spec 14 allow no ambiguity: exactly one function of \
                      the operator (or of the constructor) may match a call. Two constructor \
                      functions that both take one Real, or an operator function of each operand \
                      record that both fit, make the call an error.",
        example: "package A\n  operator record T\n    Real v;\n    encapsulated operator 'constructor'\n      \
                  function fromA\n        import A.T;\n        input Real a;\n        output T t(v = a);\n      \
                  algorithm\n      end fromA;\n      function fromB\n        import A.T;\n        input Real b;\n        \
                  output T t(v = 2 * b);\n      algorithm\n      end fromB;\n    end 'constructor';\n  end T;\n  \
                  model M\n    T t = T(1);\n  end M;\nend A;\n",
        fix: "Remove one of the functions, or give them inputs of different types; a direct call \
              of the function by its full name (`T.'constructor'.fromA(1)`) is never ambiguous.",
    },
    Explanation {
        code: "E0477",
        title: "a class extends an operator record",
        explanation: "It is not legal to extend from an operator record (spec 14), except as a \
                      short class definition that modifies its components' attributes (`operator \
                      record ComplexVoltage = Complex(redeclare Voltage re, redeclare Voltage \
                      im)`): the operators are defined for the record's own fields, which an \
                      extension would change.",
        example: "package A\n  operator record V\n    Real x;\n  end V;\n  record W\n    extends V;\n    \
                  Real z;\n  end W;\n  model M\n    W w(x = 1, z = 2);\n  end M;\nend A;\n",
        fix: "Make the new record hold the operator record as a component (`V v;`), or define \
              it by a short class definition.",
    },
];
