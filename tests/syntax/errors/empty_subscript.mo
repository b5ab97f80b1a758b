// expect: empty array subscripts `[]`: a subscript (expression or `:`) is expected
model EmptySubscript
  Real x[];
end EmptySubscript;
