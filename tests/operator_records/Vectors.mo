package Vectors "A user's operator record: a 2-vector with two constructors"
  operator record Vec2
    Real x;
    Real y;
    encapsulated operator 'constructor'
      function fromXY
        import Vectors.Vec2;
        input Real x;
        input Real y;
        output Vec2 v(x = x, y = y);
      algorithm
      end fromXY;
      function fromScalar "both components the same"
        import Vectors.Vec2;
        input Real s;
        output Vec2 v;
      algorithm
        v := Vec2(s, s);
      end fromScalar;
    end 'constructor';
    encapsulated operator function '+'
      import Vectors.Vec2;
      input Vec2 a;
      input Vec2 b;
      output Vec2 c;
    algorithm
      c := Vec2(a.x + b.x, a.y + b.y);
    end '+';
    encapsulated operator '*'
      function scale
        import Vectors.Vec2;
        input Real k;
        input Vec2 a;
        output Vec2 c;
      algorithm
        c := Vec2(k * a.x, k * a.y);
      end scale;
      function dot
        import Vectors.Vec2;
        input Vec2 a;
        input Vec2 b;
        output Real d;
      algorithm
        d := a.x * b.x + a.y * b.y;
      end dot;
    end '*';
    encapsulated operator function 'String'
      import Vectors.Vec2;
      input Vec2 a;
      output String s;
    algorithm
      s := "(" + String(a.x) + ", " + String(a.y) + ")";
    end 'String';
  end Vec2;

  function clampedNorm "a function of a Vec2 with an if-statement"
    input Vec2 a;
    input Real limit = 4;
    output Real n;
  algorithm
    n := sqrt(a * a);
    if n > limit then
      n := limit;
    end if;
  end clampedNorm;

  model Use
    Vec2 a = Vec2(1, 2);
    Vec2 b = Vec2(3);
    Vec2 c = a + b;
    Vec2 e = a + 2 "2 made a Vec2 by fromScalar";
    Vec2 s = 2 * a;
    Vec2 t;
    Real dot = a * b;
    Real n;
  equation
    t = time * (a + b);
    n = clampedNorm(Vec2(time, 0), 0.5);
  end Use;

  model NoMatch "Vec2 has no operator '-'"
    Vec2 a = Vec2(1, 2);
    Vec2 d = a - a;
  end NoMatch;

  model NoConstructor "no constructor of Vec2 takes a Boolean"
    Vec2 a = Vec2(true);
  end NoConstructor;

  operator record Twice "two constructors from one Real"
    Real v;
    encapsulated operator 'constructor'
      function fromA
        import Vectors.Twice;
        input Real a;
        output Twice t(v = a);
      algorithm
      end fromA;
      function fromB
        import Vectors.Twice;
        input Real b;
        output Twice t(v = 2 * b);
      algorithm
      end fromB;
    end 'constructor';
  end Twice;

  model Ambiguous
    Twice t = Twice(1);
  end Ambiguous;

  record Extended "extends an operator record: not allowed"
    extends Vec2;
    Real z;
  end Extended;

  model UsesExtended
    Extended x(x = 1, y = 2, z = 3);
  end UsesExtended;
end Vectors;
