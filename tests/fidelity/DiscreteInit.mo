// Discrete variables in the initialization (spec 8.6; issue 11, first item). A variable
// assigned in when-clauses keeps its pre value during the initialization; without
// `fixed = true` an initial equation or an initial algorithm determines it. The samples
// start at 0.1 s, so the rows at t = 0 show the initialization's values.
package DiscreteInit
  // The PWM of the issue: on = time - tOn < duty/f, tOn set to `time` by each sample.
  partial model PwmBase
    parameter Real f = 10;
    parameter Real duty = 0.3;
    discrete Real tOn;
    Boolean on;
    Real u;
  equation
    when sample(0.1, 1/f) then
      tOn = time;
    end when;
    on = time - tOn < duty/f;
    u = if on then 1 else 0;
  end PwmBase;

  model PwmStart "tOn from its start value, fixed"
    extends PwmBase(tOn(start = -0.08, fixed = true));
  end PwmStart;

  model PwmInitialEquation "tOn from an initial equation"
    extends PwmBase;
  initial equation
    tOn = -0.08;
  end PwmInitialEquation;

  model PwmDefault "tOn neither fixed nor determined: its start value"
    extends PwmBase(tOn(start = -0.08));
  end PwmDefault;

  model PwmOverdetermined "fixed start and an initial equation: two values for one"
    extends PwmBase(tOn(start = -0.08, fixed = true));
  initial equation
    tOn = 0;
  end PwmOverdetermined;

  // An initial algorithm sets a discrete Real, an Integer and a Boolean, as the Modelica
  // Standard Library's pulse sources do (count from the time, T_start from count).
  model InitialAlgorithm
    parameter Real period = 0.1;
    parameter Real startTime = -0.35;
    discrete Real T_start;
    discrete Integer count;
    Boolean flag;
    Real x(start = 1, fixed = true);
  initial algorithm
    count := integer((time - startTime)/period);
    T_start := startTime + count*period;
    flag := count > 2;
  equation
    when sample(0.1, 0.1) then
      count = pre(count) + 1;
      T_start = time;
      flag = not pre(flag);
    end when;
    der(x) = -x;
  end InitialAlgorithm;


  // A parameter with fixed = false is an unknown of the initialization, constant after
  // it (spec 8.6), as Modelica.Thermal.HeatTransfer.Examples.TwoMasses uses one.
  model FreeParameter
    parameter Real T_final(fixed = false, start = 1);
    Real T1(start = 373.15, fixed = true);
    Real T2(start = 273.15, fixed = true);
  initial equation
    T_final = (T1 + T2) / 2;
  equation
    der(T1) = T2 - T1;
    der(T2) = T1 - T2;
  end FreeParameter;

  model FreeParameterRead "a parameter bound to a free one cannot be computed"
    extends FreeParameter;
    parameter Real twice = 2 * T_final;
  end FreeParameterRead;
end DiscreteInit;
