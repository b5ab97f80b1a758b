// expect: two errors: a `;` is missing after `Real x` in class A and after `Real y` in class B
model A
  Real x
end A;
model B
  Real y
end B;
