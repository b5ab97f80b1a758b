package Sized "If-expressions whose branches differ in size under a parameter condition (spec 3.6.5)"
  model Picked "The Modelica.Blocks.Sources.CombiTimeTable pattern: one offset for every output, or one each"
    parameter Integer n = 2;
    parameter Real offset[:] = {3};
    parameter Real p_offset[n] = if size(offset, 1) == 1 then ones(n) * offset[1] else offset;
    Real y[n] = p_offset * time;
    annotation(experiment(StopTime = 1, Interval = 0.5));
  end Picked;

  model PickedElse
    parameter Integer n = 2;
    parameter Real offset[:] = {3, 4};
    parameter Real p_offset[n] = if size(offset, 1) == 1 then ones(n) * offset[1] else offset;
    Real y[n] = p_offset * time;
    annotation(experiment(StopTime = 1, Interval = 0.5));
  end PickedElse;

  model Kept "A condition known only at run time keeps both branches: they must fit"
    Real a[2] = {1, 2};
    Real b[1] = {3};
    Real y[2] = if time > 0.5 then a else b;
  end Kept;

  model StringBranch "A branch of Strings under a false parameter condition is not part of the model"
    parameter Boolean onFile = false;
    parameter String fileName = "NoName";
    parameter Boolean isCsv = if onFile then fileName == "a.csv" else false;
    Real y = if isCsv then 1 else 2;
    annotation(experiment(StopTime = 1, Interval = 0.5));
  end StringBranch;
end Sized;
