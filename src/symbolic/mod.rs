//! Symbolic expressions: a hash-consed expression graph built from the flat model's
//! expressions, with simplification that never changes meaning, differentiation and solving
//! for a variable that appears linearly. Read by the structural analysis; compiled to a tape
//! for the numeric engine.
