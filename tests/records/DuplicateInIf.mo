model DuplicateInIf "Names declared twice, read in an if-expression with elseif (a fuzz find: it panicked)"
  parameter Real a = 2;
  parameter Real b = 3;
  parameter Real a = 2;
  parameter Real b = 3;
  parameter Real c = 4;
  Real s = if a > b then a elseif a > c then c else -b;
end DuplicateInIf;
