within Fluid;
model Accumulator "Not listed"
end Accumulator;
