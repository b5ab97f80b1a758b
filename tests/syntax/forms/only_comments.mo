// Covers: a stored definition with no within clause and no class at all (only comments and
// white space), which the grammar allows: `{ [final] class-definition ";" }` may be empty.

/* Placeholder for the circuits that are generated from the rig description. */
