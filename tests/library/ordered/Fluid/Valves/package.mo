within Fluid;
package Valves "A sub-package without package.order"
end Valves;
