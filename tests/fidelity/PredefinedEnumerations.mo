// StateSelect and AssertionLevel are predefined enumerations (spec 4.9.7, 8.3.7): types of
// parameters, values of `stateSelect` and of the level of `assert`.
model Warning "a warning-level assert that fails from t = ln 2 on and does not stop the run"
  parameter StateSelect s = StateSelect.prefer;
  parameter AssertionLevel level = AssertionLevel.warning;
  Real x(start = 1, fixed = true, stateSelect = s);
equation
  der(x) = -x;
  assert(x > 0.5, "x fell below 0.5", level);
  annotation(experiment(StopTime = 1));
end Warning;

model Error "the same assert at the error level: the run stops at t = ln 2"
  Real x(start = 1, fixed = true, stateSelect = StateSelect.prefer);
equation
  der(x) = -x;
  assert(x > 0.5, "x fell below 0.5", level = AssertionLevel.error);
  annotation(experiment(StopTime = 1));
end Error;

model BadLevel "an Integer as the level"
  Real x(start = 1, fixed = true);
equation
  der(x) = -x;
  assert(x > 0.5, "x fell below 0.5", 2);
end BadLevel;

model BadStateSelect "an Integer as stateSelect"
  Real x(start = 1, fixed = true, stateSelect = 3);
equation
  der(x) = -x;
end BadStateSelect;

model UnknownLiteral "StateSelect has no literal `sometimes`"
  Real x(start = 1, fixed = true, stateSelect = StateSelect.sometimes);
equation
  der(x) = -x;
end UnknownLiteral;
