model NoLoopSolution "each branch's solution lies in the other branch: the loop's relations cycle"
  Real y;
equation
  y = if y > 0 then -1 - time else 1 + time;
end NoLoopSolution;
