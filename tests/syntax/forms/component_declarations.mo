// Covers: component declarations: array dimensions on the type (`Real[n] x`), on the name
// (`Real x[n]`) and on both; `:` dimensions in function inputs; expressions as dimensions;
// conditional components `if useHeat` (with description and annotation, and with a compound
// condition); several declarations in one clause, each with its own modification, binding
// and description; a modification and a binding on one declaration.
package Declarations "Component declarations"
  connector HeatPort
    Real T;
    flow Real Q_flow;
  end HeatPort;

  function weightedNorm "Weighted Euclidean norm of a vector of any size"
    input Real v[:];
    input Real[:, :] W "Weight matrix";
    output Real n;
  algorithm
    n := sqrt(v*W*v);
  end weightedNorm;

  model Pipe "Pipe split into segments"
    parameter Integer nSeg = 4 "Number of segments";
    parameter Boolean useHeat = false "Enable the heat ports";
    parameter Real L = 1.15, d = 3e-3 "Length and diameter in m";
    parameter Real[nSeg] dx = fill(L/nSeg, nSeg);
    Real p[nSeg + 1](each start = 1e5) "Node pressures";
    Real[nSeg] q "Segment flows";
    Real[2] A[nSeg] "Two coefficients per segment";
    HeatPort heatPort if useHeat "Optional thermal port" annotation(Placement(transformation(extent = {{-10, -110}, {10, -90}})));
    HeatPort[nSeg] wall if useHeat and nSeg > 1;
    Real Re, lambda(min = 0) "Friction factor", tau_w(start = 0, fixed = false) = 0 "Wall shear stress";
  equation
    for i in 1:nSeg loop
      p[i] - p[i + 1] = 128*1.3e-2*dx[i]/(3.14159*d^4)*q[i];
      A[i, :] = {dx[i], q[i]};
    end for;
    Re = 4*q[1]/(3.14159*d*15e-6);
    lambda = 64/max(Re, 1);
  end Pipe;
end Declarations;
