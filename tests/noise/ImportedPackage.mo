// A constant of a package reached through a renaming import (spec 13.2.1) in an array
// dimension, a binding and a function body: the pattern of Modelica.Blocks.Interfaces.PartialNoise.
package ImportedPackage
  package Generators
    package Gen
      constant Integer nState = 3;
      function initialState
        input Integer seed;
        output Integer state[nState];
      algorithm
        for i in 1:nState loop
          state[i] := seed + i;
        end for;
      end initialState;
    end Gen;
  end Generators;

  partial block PartialUser
    import generator = ImportedPackage.Generators.Gen;
    Integer state[generator.nState];
    parameter Integer n = generator.nState;
    Real total;
    Real m = n;
  equation
    state = generator.initialState(10);
    total = sum(state);
  end PartialUser;

  model Use
    extends PartialUser;
  end Use;
end ImportedPackage;
