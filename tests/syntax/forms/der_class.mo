// Covers: the der class specifier: `function df = der(f, x)`, with several independent
// variables `der(f, x, y)` plus a description and an annotation, and with a global name.
package Derivatives "Partial derivatives of a flow law"
  function flowLaw "Smooth turbulent flow law"
    input Real dp "Pressure drop in Pa";
    input Real k "Flow coefficient";
    input Real dp_reg = 1e4 "Regularisation pressure in Pa";
    output Real q "Volume flow rate";
  algorithm
    q := k*dp*(dp^2 + dp_reg^2)^(-0.25);
  end flowLaw;

  function dq_ddp = der(flowLaw, dp) "Partial derivative by the pressure drop";
  function d2q = der(flowLaw, dp, k) "Mixed second derivative" annotation(Inline = false);
  function dq_dk = der(.Derivatives.flowLaw, k);
end Derivatives;
