within;
package Examples "Small circuits that exercise hydrosim, each with a known analytic answer"
  annotation(Documentation(info = "<html>
<p>Every model here is checked against physics in the test suite: natural frequencies,
orifice laws, wave travel times. They are also the quickest way to see what hydrosim does.</p>
</html>"));
end Examples;
