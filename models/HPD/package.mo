within;
package HPD "The hydraulic proportional drive of the paper (Sec. 4.2, Fig. 11): the comparison for the HBC030"
  annotation(Documentation(info = "<html>
<p>The same cylinder, dead load and stick-slip friction as the HBC rig
(<code>HBC030.LinearDrive</code>), driven by a zero-lapped 3/3 proportional valve
(<code>HydroSim.Valves.ProportionalValve33</code>: 10 l/min at 5 bar per edge at full stroke
(assumed), PT2 spool 30 Hz (paper), damping 0.7 (assumed), laminar leakage 0.2 l/min at
100 bar per edge (assumed)) with 50 cm3 of hose volume (assumed) and no accumulator. The
experiments in <code>Experiments</code> use the trajectories of the HBC experiments.</p>
</html>"));
end HPD;
