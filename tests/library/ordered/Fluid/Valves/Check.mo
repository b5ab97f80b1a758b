within Fluid.Valves;
model Check
end Check;
