// expect: unexpected `)` after the declaration `Real x = 1` (a `;` was expected)
model StrayToken
  Real x = 1);
end StrayToken;
