within Fluid.Valves;
model Relief
end Relief;
