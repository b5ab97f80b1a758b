// Covers: public and protected sections (several, interleaved with equation and algorithm
// sections); `initial equation`, `initial algorithm`, `equation`, `algorithm`; an empty
// equation section directly followed by another section keyword.
model ValveSpool "Spool with a first-order ramp and a switch counter"
  parameter Real t_sw = 1e-3 "Switching time in s";
  input Real command "0 closed, 1 open";
  output Real a "Metering opening";
protected
  Real s "Spool stroke";
  discrete Real s_switch "Stroke at the last switch";
public
  parameter Real overlap = 0.5 "Overlap as a fraction of the stroke";
initial equation
  s = 0;
initial algorithm
  s_switch := 0;
equation
  der(s) = (command - s)/t_sw;
algorithm
  a := max(0, (s - overlap)/(1 - overlap));
equation
protected
  discrete Integer nSwitch(start = 0, fixed = true) "Switch counter";
algorithm
  when command > 0.5 then
    nSwitch := pre(nSwitch) + 1;
    s_switch := s;
  end when;
end ValveSpool;
