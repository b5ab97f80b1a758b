// Item 6: function lookup through components and classes (spec 5.3.2).
package FunctionPaths
  model Part
    parameter Real k = 2;
    function f
      input Real x;
      output Real y;
    algorithm
      y := 3 * x;
    end f;
  protected
    function g
      input Real x;
      output Real y;
    algorithm
      y := -x;
    end g;
  end Part;
  package P
    package B
      package C
        function f
          input Real x;
          output Real y;
        algorithm
          y := x + 10;
        end f;
      end C;
    end B;
  end P;
  model Holder
    package B = P.B;
  end Holder;
  model Use
    Part a;
    Holder h;
    Real y1;
    Real y2;
    Real y3;
  equation
    y1 = a.f(time);
    y2 = P.B.C.f(time);
    y3 = h.B.C.f(2);
    assert(abs(y1 - 3 * time) < 1e-12, "a.f");
    assert(abs(y2 - (time + 10)) < 1e-12, "P.B.C.f");
    assert(abs(y3 - 12) < 1e-12, "h.B.C.f");
    annotation(experiment(StopTime = 1));
  end Use;
  model ThroughArrayElement
    Part parts[2](k = {1, 2});
    Real y = parts[2].f(4);
  equation
    assert(y == 12, "parts[2].f");
  end ThroughArrayElement;
  model ThroughWholeArray
    Part parts[2];
    Real y = parts.f(4);
  end ThroughWholeArray;
  model ProtectedFunction
    Part a;
    Real y = a.g(1);
  end ProtectedFunction;
  model ProtectedClassPath
    Real y = P2.Hidden.f(1);
  end ProtectedClassPath;
  package P2
  protected
    package Hidden
      function f
        input Real x;
        output Real y;
      algorithm
        y := x;
      end f;
    end Hidden;
  end P2;
  model NotAFunction
    Part a;
    Real y = a.k(1);
  end NotAFunction;
end FunctionPaths;
