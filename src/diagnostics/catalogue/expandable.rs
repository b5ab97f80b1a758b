//! Catalogue entries of the augmentation of expandable connectors (E0427, spec 9.1.3).

use super::Explanation;

pub const ENTRIES: &[Explanation] = &[Explanation {
    code: "E0427",
    title: "an element of an expandable connector that nothing adds",
    explanation: "An expandable connector (a bus) has the elements it declares and those that \
                  a `connect` adds: `connect(sensor.y, bus.speed)` gives `bus.speed`, and every \
                  bus joined to that one by `connect` has it too (spec 9.1.3). An equation \
                  that reads an element no declaration and no `connect` of its connection set \
                  gives has nothing to read.",
    example: "model A\n  expandable connector Bus\n  end Bus;\n  Bus bus;\n  Real z;\nequation\n  \
              z = bus.speed;\nend A;\n",
    fix: "Connect a signal to the element (`connect(sensor.y, bus.speed)`), declare it in the \
          bus, or correct its name.",
}];
