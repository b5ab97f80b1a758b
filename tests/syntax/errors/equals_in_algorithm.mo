// expect: an algorithm assigns with `:=`; `x = 1` is an equation, not a statement
model EqualsInAlgorithm
  Real x;
algorithm
  x = 1;
end EqualsInAlgorithm;
