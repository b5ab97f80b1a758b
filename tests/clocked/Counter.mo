model Counter "x = previous(x) + 1 on Clock(0.1): x = k + 1 from the k-th tick at 0.1*k"
  Integer x(start = 0);
  Real r(start = 0.5) "a Real counter on a rational clock Clock(1, 10)";
equation
  when Clock(0.1) then
    x = previous(x) + 1;
  end when;
  when Clock(1, 10) then
    r = previous(r) + interval();
  end when;
  annotation(experiment(StopTime = 0.55));
end Counter;
