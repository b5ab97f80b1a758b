// Covers: Q-identifiers: with a space ('my var'), with a dot ('x.y'), with an escaped single
// quote ('a\'b'), with brackets ('p[bar]'), with a double quote after the first character
// ('q"l/min"'), spelling a keyword ('end'), and 'x' next to x (different identifiers);
// Q-identifiers as class names (with the matching `end` name), in references (also after a
// dot), in modifications and in equations.
package 'Hydraulic Tests' "A package with a quoted name"
  model 'Valve Model' "Quoted class name"
    parameter Real 'flow coefficient' = 1e-7;
    Real 'my var';
    Real 'x.y';
    Real 'a\'b';
    Real 'p[bar]';
    Real 'q"l/min"';
    Real 'end' "a keyword in quotes is an identifier";
    Real x;
    Real 'x' "x and 'x' are different identifiers";
  equation
    'my var' = 'flow coefficient'*1e5;
    'x.y' = 2*'my var';
    'a\'b' = 'x.y' + 1;
    'p[bar]' = 'a\'b'/1e5;
    'q"l/min"' = 'my var'*60000;
    'end' = 0;
    x = 1;
    'x' = 2;
  end 'Valve Model';

  model Rig
    'Valve Model' v('flow coefficient' = 2e-7);
    Real r = v.'my var';
  end Rig;
end 'Hydraulic Tests';
