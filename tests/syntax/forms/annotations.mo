// Covers: annotations: on a component (Dialog, Placement with nested records and arrays of
// points), on an extends clause, on a connect equation (Line), on an ordinary equation, on a
// statement, on a short class; a function annotation with `derivative(noDerivative = k) = df`
// (a class modification followed by a binding) and `inverse(...)`; the class annotation at
// the end of the composition with Documentation (HTML info with `//` and `/*` inside the
// string, revisions), experiment (StartTime, StopTime, Interval, Tolerance), Icon
// (coordinateSystem, graphics with Line, Rectangle and Text records), a vendor annotation
// with a nested record, and a string built with `+`.
package Annotated "Graphical and tool annotations"
  connector Port
    Real p;
    flow Real q;
    annotation(Icon(graphics = {Ellipse(extent = {{-100, -100}, {100, 100}}, fillColor = {0, 127, 255}, fillPattern = FillPattern.Solid)}));
  end Port;

  function flowLaw "Linear flow law"
    input Real dp;
    input Real k;
    output Real q;
  algorithm
    q := k*dp;
    annotation(derivative(noDerivative = k) = flowLaw_der, inverse(dp = flowLaw_inv(q, k)), Inline = true, smoothOrder = 2);
  end flowLaw;

  function flowLaw_der
    input Real dp;
    input Real k;
    input Real d_dp;
    output Real d_q;
  algorithm
    d_q := k*d_dp;
  end flowLaw_der;

  function flowLaw_inv
    input Real q;
    input Real k;
    output Real dp;
  algorithm
    dp := q/k;
  end flowLaw_inv;

  model Source
    Port port;
  equation
    port.p = 1e5;
  end Source;

  model Rig "Rig with graphical annotations"
    extends Source annotation(IconMap(primitivesVisible = true));
    parameter Real p_S = 100e5 "Supply pressure" annotation(Dialog(group = "Supply", enable = true));
    parameter Real k = 1e-9 annotation(Evaluate = false);
    Port b annotation(Placement(transformation(extent = {{90, -10}, {110, 10}}), iconTransformation(extent = {{90, -10}, {110, 10}})));
    Real q;
    discrete Real qSampled(start = 0, fixed = true);
  equation
    connect(port, b) annotation(Line(points = {{-100, 0}, {0, 0}, {0, 40}, {100, 40}}, color = {0, 127, 255}, thickness = 0.5, smooth = Smooth.None));
    q = flowLaw(p_S - b.p, k) annotation(__hydrosim_tearing = false);
  algorithm
    when sample(0, 1e-3) then
      qSampled := q annotation(__hydrosim_trace = true);
    end when;
    annotation(
      Documentation(
        info = "<html><p>Supply at <b>100 bar</b>, see <a href=\"https://modelica.org/documents\">//modelica.org</a> /* not a comment */.</p></html>",
        revisions = "<html><ul><li>First version</li></ul></html>"),
      experiment(StartTime = 0, StopTime = 1, Interval = 1e-3, Tolerance = 1e-6),
      Icon(
        coordinateSystem(preserveAspectRatio = false, extent = {{-100, -100}, {100, 100}}),
        graphics = {
          Line(points = {{0, 0}, {10, 10}}),
          Rectangle(extent = {{-100, 40}, {100, -40}}, lineColor = {0, 0, 255}, fillPattern = FillPattern.Solid),
          Text(extent = {{-150, 90}, {150, 50}}, textString = "%name")}),
      __hydrosim(solver(method = "dassl", maxStep = 1e-4), note = "built " + "from two strings"));
  end Rig;
end Annotated;
