// Covers: Unicode (German, Greek, CJK, math symbols) in description strings and annotation
// strings; descriptions concatenated with `+`; string escapes \" \\ \n \t \' \? \a \b \f \r \v;
// a string spanning two lines; string comments on the class, on components, on equations
// and on statements. (Strings outside descriptions and annotations stay ASCII, as the
// specification requires.)
model Manifold "Verteilerblock — Druck in bar, Δp ≥ 0"
  parameter Real dp_max = 5e5 "Maximaler Druckabfall Δp_max ≥ 0 (5 bar)";
  Real q "流量 (m³/s)";
  Real p(start = 1e5, fixed = true) "Druck in bar — Δp ≥ 0" annotation(Dialog(group = "Zustände — état", tab = "Ölhydraulik"));
  Real x "Line one\nline two, a tab:\there, a quote: \" and a backslash: \\";
  Real y "Written as" + " three strings" + " joined by +";
  Real z "A string
that spans two lines";
  Real w "Escapes \' \? \a \b \f \r \v";
  discrete Integer count(start = 0, fixed = true) "Zähler";
equation
  q = 1e-4 "Konstanter Zufluss — 6 l/min";
  der(p) = 1.4e9/1e-3*q "dp/dt = E/V·q";
  x = 0;
  y = 0;
  z = 0;
  w = 0;
algorithm
  when sample(0, 0.1) then
    count := pre(count) + 1 "Zähler erhöhen — count up";
  end when;
  annotation(Documentation(info = "<html><p>Grüße aus Linz — 油压系统 — ∑q = 0 ✓</p></html>"));
end Manifold;
