model EventClock "E0405: event clocks are not supported yet"
  Integer n(start = 0);
equation
  when Clock(time > 0.5) then
    n = previous(n) + 1;
  end when;
end EventClock;
