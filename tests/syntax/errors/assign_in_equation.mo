// expect: `:=` is an assignment of an algorithm; an equation is written with `=`
model AssignInEquation
  Real x;
equation
  x := 1;
end AssignInEquation;
