within;
package ComplexCircuits "Modelica's Complex (the MSL's Complex.mo) in equations and bindings"
  model Arithmetic "(1+2j)*(3-1j) = 5+5j and the other operators, by hand"
    Complex a = Complex(1, 2);
    Complex b(re = 3, im = -1);
    Complex p = a * b;
    Complex q = a / b;
    Complex s;
    Complex d;
    Complex n;
    Complex c;
    Complex k "a Real times a Complex, converted through 'constructor'";
    Complex e;
    Complex w "the library's constant j, qualified";
    Real m;
    Real r;
    Real ph;
    Boolean same;
    Boolean other;
  equation
    s = a + b;
    d = a - b;
    n = -a;
    c = Modelica.ComplexMath.conj(b);
    k = (1 + time) * a;
    e = Modelica.ComplexMath.exp(Complex(0, time));
    w = 2 * Modelica.ComplexMath.j;
    m = Modelica.ComplexMath.abs(b);
    r = Modelica.ComplexMath.real(a * Complex(time, 0));
    ph = Modelica.ComplexMath.arg(Modelica.ComplexMath.fromPolar(2, 0.5));
    same = a == Complex(1, 2);
    other = a <> b;
  end Arithmetic;

  model RCPhasor "A resistor and a capacitor in series driven by a phasor V"
    parameter Real R = 100;
    parameter Real C = 1e-5;
    parameter Real w = 2 * 3.141592653589793 * 50;
    parameter Complex V = Complex(10, 0);
    constant Complex j = Complex(0, 1);
    Complex Z = R + 1 / (j * w * C);
    Complex I;
    Real Imag;
  equation
    V = Z * I;
    Imag = Modelica.ComplexMath.abs(I);
  end RCPhasor;
end ComplexCircuits;
