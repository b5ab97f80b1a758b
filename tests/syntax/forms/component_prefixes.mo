// Covers: type prefixes on components: flow, stream, discrete, parameter, constant, input,
// output, and the combinations `discrete output`, `discrete input`, `parameter` with a short
// input type; a stream connector used with inStream/actualStream. (Every one of the 36
// syntactic combinations of the three prefix groups is checked in tests/parse_forms.rs.)
package TypePrefixes "Variability, causality and connection prefixes"
  connector FluidPort "Port with a stream variable"
    Real p "Pressure";
    flow Real m_flow "Mass flow into the component";
    stream Real h_outflow "Specific enthalpy when flowing out";
  end FluidPort;

  connector RealInput = input Real;

  block SampleHold "Samples u every period"
    parameter Real T_P = 0.01 "Period in s";
    constant Integer nStates = 2;
    input Real u;
    discrete input Integer mode "Changes only at events";
    discrete output Real y(start = 0, fixed = true);
    discrete Integer k(start = 0, fixed = true) "Period counter";
    output Boolean active;
    parameter RealInput offset = 0 "A parameter of a short input type";
  equation
    when sample(0, T_P) then
      y = u + offset*mode;
      k = pre(k) + 1;
    end when;
    active = k > 0;
  end SampleHold;

  model MixingVolume "Ideally mixed oil volume with two ports"
    parameter Real V = 1e-4 "Volume in m3";
    constant Real rho = 870 "Density in kg/m3";
    FluidPort a;
    FluidPort b;
    Real h(start = 1e5) "Specific enthalpy in J/kg";
  equation
    a.p = b.p;
    a.m_flow + b.m_flow = 0;
    a.h_outflow = h;
    b.h_outflow = h;
    rho*V*der(h) = a.m_flow*(actualStream(a.h_outflow) - h) + b.m_flow*(inStream(b.h_outflow) - h);
  end MixingVolume;
end TypePrefixes;
