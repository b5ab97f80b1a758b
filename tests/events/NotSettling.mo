model NotSettling "two branches that switch each other back: the event at t = 0.5 never settles"
  Boolean b(start = false, fixed = true);
equation
  when time > 0.5 and not pre(b) then
    b = true;
  elsewhen time > 0.5 and pre(b) then
    b = false;
  end when;
end NotSettling;
