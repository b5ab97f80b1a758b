// expect: relations cannot be chained: `0 < x < 1` must be written `0 < x and x < 1`
model RelationChain
  Real x = 0.5;
  Boolean inRange = 0 < x < 1;
end RelationChain;
