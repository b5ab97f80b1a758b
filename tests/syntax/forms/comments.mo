// Covers: line and block comments everywhere: before the class; between every pair of tokens
// of a declaration and of a modification; inside subscripts and array constructors; between
// an operator and its operands, also with no white space (`k/**/*x[1]`); a line comment
// that makes the rest of an equation line a comment (`k //2`); block comments spanning
// lines; `/* /* */` (block comments do not nest); `//` and `/*` inside strings and inside a
// Q-identifier (not comments); a comment right after a keyword; and a line comment at the
// very end of the file with no newline after it.
/* A block comment
   before the first class,
   spanning three lines */
model /* kind done */ Comments /* name done */ "comment test" // description done
  parameter /* prefix */ Real /* type */ k /* name */ ( /* open */ start /* attr */ = /* eq */ 1 /* value */ ) = 2 // binding
    "gain";
  Real x[ /* dim */ 3 /* close */ ];
  Real y "a string with // not a comment and /* not one either */";
  /* /* block comments do not nest: this one ends here */
  Real z; //**/ still a line comment
  Real '/*not a comment*/';
equation // after a keyword
  x[1] = { 1, /* two */ 2, 3 } * {1, 0, 0};
  x[2] = k/**/*x[1];
  x[3] = k //2 is a comment: the equation goes on in the next line
    * 3;
  y = /* unary */ - /* operand */ x[1];
  z = sum( /* args */ x[i] /* for */ for i /* in */ in 1:3);
  '/*not a comment*/' = 0;
end /* end name */ Comments /* before the semicolon */ ; // the file ends right after this comment, no newline