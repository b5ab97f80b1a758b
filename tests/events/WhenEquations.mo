model WhenEquations "the equations of one when-branch hold together, whatever their order"
  discrete Real a(start = 0, fixed = true), b(start = 0, fixed = true), c(start = 0, fixed = true);
  Real u;
equation
  u = 1 + time;
  when sample(0, 0.1) then
    c = b + a;
    b = 2*a;
    a = u;
  end when;
  annotation(experiment(StopTime = 0.3, Interval = 0.01));
end WhenEquations;
