//! Catalogue entries of instantiation added after the front end's (E0415 upwards).

use super::Explanation;

pub const ENTRIES: &[Explanation] = &[Explanation {
    code: "E0415",
    title: "disabled conditional component used",
    explanation: "A component declared with a condition (`Resistor r if use_r;`) does not exist \
                  when its condition is false. `connect` equations that reach it are removed with \
                  it (spec 4.4.5); any other use of it, in an equation or a binding, has nothing \
                  to refer to.",
    example: "model A\n  model R\n    Real y;\n  equation\n    y = 1;\n  end R;\n  parameter Boolean \
              b = false;\n  R r if b;\n  Real x;\nequation\n  x = r.y;\nend A;\n",
    fix: "Put the equation under the same condition (`if b then x = r.y; else x = 0; end if;`), \
          or connect to the component instead.",
}];
