// expect: a `;` is missing at the end of line 2, after the declaration `Real p = 8e5`
model Tank Real p = 8e5
  Real V = 1e-3;
end Tank;
