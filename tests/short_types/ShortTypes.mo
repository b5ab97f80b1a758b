// Short type definitions with array dimensions (spec 4.5.1, 10.1): the dimensions of a
// short type follow those of the component, and those of a short type built on another
// short type come before the other's (`type B = A[3]` with `type A = Real[2]` is
// Real[3, 2]). Each model's values would be wrong if a dimension or an attribute of the
// short types were lost.
package ShortTypes
  type Vec3 = Real[3];
  type Pair = Real[2](each unit = "m");
  type Grid = Pair[3](each min = -10);
  type Scalar = Real(unit = "N");
  type Bounded = Scalar[2](max = {5, 7});
  type Sequence = Integer[3](min = {1, 1, 1}, max = {3, 3, 3});
  type Mat = Real[2, 2];
  type Axis = Icons.Realish[3](each final unit = "1");

  package Icons
    type Realish "a predefined type reached through extends, as Modelica.Icons.TypeReal"
      extends Real;
    end Realish;
  end Icons;

  package Sizes
    constant Integer n = 4;
    type Row = Real[n] "a size read where the short type is written";
  end Sizes;

  model Component "a short type with dimensions as the type of a component"
    parameter Vec3 v = {1, 2, 3};
    Vec3 x;
    Real s;
  equation
    x = 2 * v;
    s = sum(x);
  end Component;

  model Nested "a short type of a short type: dimensions concatenate"
    Grid g;
    Real total;
  equation
    for i in 1:3 loop
      for j in 1:2 loop
        g[i, j] = 10 * i + j;
      end for;
    end for;
    total = sum(g);
  end Nested;

  model ArrayOfShort "an array of components of a short type with dimensions"
    Vec3 a[2];
    Real n1;
    Real n2;
  equation
    a[1, :] = {1, 0, 0};
    a[2, :] = {0, 3, 4};
    n1 = sqrt(a[1, :] * a[1, :]);
    n2 = sqrt(a[2, :] * a[2, :]);
  end ArrayOfShort;

  model Attributes "attributes of the short types reach every element"
    Pair p(start = {1, 2}, each fixed = true);
    Bounded b;
    Sequence q = {1, 2, 3};
    Axis n = {0, -1, 0};
  equation
    der(p) = -p;
    b = {1, 2};
  end Attributes;

  model Matrix "a short type of two dimensions"
    parameter Mat m = [1, 2; 3, 4];
    Real det;
    Real[2] y;
  equation
    det = m[1, 1] * m[2, 2] - m[1, 2] * m[2, 1];
    y = m * {1, 1};
  end Matrix;

  model SizeFromPackage "the short type's size is evaluated where it is written"
    Sizes.Row r;
    Real n = size(r, 1);
  equation
    r = fill(0.5, size(r, 1));
  end SizeFromPackage;

  function cross3 "inputs and outputs of a short type with dimensions"
    input Vec3 a;
    input Axis b;
    output Vec3 c;
  algorithm
    c := {a[2] * b[3] - a[3] * b[2], a[3] * b[1] - a[1] * b[3], a[1] * b[2] - a[2] * b[1]};
  end cross3;

  model InFunction
    parameter Vec3 a = {1, 0, 0};
    parameter Axis b = {0, 1, 0};
    Vec3 c;
    constant Vec3 k = cross3({0, 1, 0}, {0, 0, 1});
    Real z;
  equation
    c = cross3(a, b);
    z = k[1];
  end InFunction;

  record Body "a record field of a short type with dimensions"
    Vec3 r = {0, 0, 0};
    Real m = 1;
  end Body;

  model InRecord
    Body body(r = {1, 2, 2}, m = 3);
    Body bodies[2](each m = 2);
    Real len;
    Real mass;
  equation
    len = sqrt(body.r * body.r);
    mass = body.m + sum(bodies.m) + sum(bodies[2].r);
  end InRecord;
  model Shape "as Modelica.Mechanics.MultiBody.Visualizers.Advanced.Shape"
    parameter Axis widthDirection = {1, 0, 0};
    parameter Real w[3] = {1, 0, 0};
  end Shape;

  model EachOfArrays "`each` on an array element of an array of components (spec 7.2.5)"
    Shape s[2](each widthDirection = {0, 1, 0}, each w = {0, 0, 1});
    Real y = s[2].widthDirection[2] + 10 * s[1].w[3] + 100 * s[1].widthDirection[1];
  end EachOfArrays;

  model Refused "a short type with dimensions of a connector type is not supported yet"
    connector Pin
      Real v;
      flow Real i;
    end Pin;
    type Pins = Pin[2];
    Pins p;
  equation
    p[1].v = 0;
    p[2].v = 0;
  end Refused;
end ShortTypes;
