// expect: `*` cannot follow `*`: an operand (expression) is missing between them
model BadOperatorSequence
  Real x;
equation
  x = 2 * * 3;
end BadOperatorSequence;
