within Rig;
package Circuits
end Circuits;
