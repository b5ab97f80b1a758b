// expect: the quoted identifier 'flow rate is never closed (a `'` is missing)
model UnterminatedQIdent
  Real 'flow rate;
end UnterminatedQIdent;
