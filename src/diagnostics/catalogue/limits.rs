//! Catalogue entries of instantiation's size limits (E0430).

use super::Explanation;

pub(super) static ENTRIES: &[Explanation] = &[Explanation {
    code: "E0430",
    title: "an array or a model too large",
    explanation: "hydrosim expands arrays into scalars and components into instances. One array declaration may have at most 1,000,000 elements and a model at most 5,000,000 instances; beyond that the memory would run out before the model is flattened.",
    example: "model A \"a pipe cut into a billion segments\"\n  parameter Integer n = 1000000000;\n  Real p[n];\nequation\n  p = fill(1e5, n);\nend A;\n",
    fix: "Use fewer elements (a wave line through `delay()` instead of a fine discretisation), or split the study into smaller models.",
}];
