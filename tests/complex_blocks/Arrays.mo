within;
package Arrays "Arrays of Complex (the MSL's Complex.mo) built by comprehensions and fill"
  model ConjComprehension "an array comprehension of if-expressions of records"
    parameter Boolean c[3] = {true, false, true};
    Complex u[3] = {Complex(1, 2), Complex(3, -1), Complex(time, 1)};
    Complex v[3] = {if c[k] then Modelica.ComplexMath.conj(u[k]) else u[k] for k in 1:3};
    Complex e[3];
  equation
    e = {if c[k] then u[k] else Modelica.ComplexMath.conj(u[k]) for k in 1:3};
  end ConjComprehension;

  model Filled "fill of a record constructor and of a record component"
    parameter Complex k[3] = fill(Complex(1, 0), 3);
    Complex kv[3] "k, read in an equation (parameters are not written out)";
    Complex u = Complex(2, time);
    Complex y[2];
    Complex z[2] = fill(u, 2);
  equation
    y = fill(u, 2);
    kv = k;
  end Filled;

  model Polynomial "operator-record arithmetic inside a comprehension: b(jw)"
    parameter Real b[3] = {1, 2, 3};
    Real w = 1 + time;
    Complex bw[3];
    Complex bSum;
    function powerOfJ "j^k"
      input Integer k;
      output Complex x;
    protected
      Integer m = mod(k, 4);
    algorithm
      x := if m == 0 then Complex(1) elseif m == 1 then Modelica.ComplexMath.j
        elseif m == 2 then Complex(-1) else -Modelica.ComplexMath.j;
    end powerOfJ;
  equation
    bw = {b[i]*w^(3 - i)*powerOfJ(3 - i) for i in 1:3};
    bSum = Complex(sum(bw.re), sum(bw.im));
  end Polynomial;

  model VectorProduct "a * b of two arrays of Complex: 'scalarProduct', not inlined yet"
    Complex a[2] = {Complex(1, 2), Complex(3, 4)};
    Complex b[2] = {Complex(5, 6), Complex(7, 8)};
    Complex p;
  equation
    p = a * b;
  end VectorProduct;
end Arrays;
