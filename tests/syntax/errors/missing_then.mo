// expect: `then` is missing after the condition of the `if` on line 5
model MissingThen
  Real x;
equation
  if time > 1
    x = 1;
  else
    x = 0;
  end if;
end MissingThen;
