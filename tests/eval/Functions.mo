within;
package Functions "Functions evaluated at compile time by tests/eval.rs"
  constant Real g = 9.81 "Gravity";
  constant Integer nMax = 2 * 5;

  type Mode = enumeration(off, low, high);
  type Pressure = Real(unit = "Pa");

  record Point
    Real x;
    Real y = 0;
  end Point;

  function factorial
    input Integer n;
    output Integer f;
  algorithm
    if n <= 1 then
      f := 1;
    else
      f := n * factorial(n - 1);
    end if;
  end factorial;

  function fibonacci
    input Integer n;
    output Integer y;
  algorithm
    y := if n <= 2 then 1 else fibonacci(n - 1) + fibonacci(n - 2);
  end fibonacci;

  function smallestFactor "Smallest divisor above 1: for, if, break and return"
    input Integer n;
    output Integer d;
  algorithm
    d := n;
    for k in 2:n loop
      if k * k > n then
        break;
      end if;
      if mod(n, k) == 0 then
        d := k;
        return;
      end if;
    end for;
  end smallestFactor;

  function collatzSteps "Steps of the Collatz sequence down to 1: a while loop"
    input Integer n;
    output Integer steps = 0;
  protected
    Integer m = n;
  algorithm
    while m <> 1 loop
      m := if mod(m, 2) == 0 then div(m, 2) else 3 * m + 1;
      steps := steps + 1;
    end while;
  end collatzSteps;

  function area "Defaults that use other inputs, also one declared later"
    input Real width;
    input Real height = width;
    input Real scale = 2 * factor;
    input Real factor = 1;
    output Real a;
  algorithm
    a := width * height * scale;
  end area;

  function divmod
    input Integer a;
    input Integer b;
    output Integer q;
    output Integer r;
  algorithm
    q := div(a, b);
    r := a - q * b;
  end divmod;

  function useDivmod
    input Integer a;
    output Integer s;
  protected
    Integer q;
    Integer r;
  algorithm
    (q, r) := divmod(a, 7);
    s := 100 * q + r;
    (q, ) := divmod(a, 3);
    s := s + 10000 * q;
  end useDivmod;

  function polyval "Horner's scheme, coefficients of the highest power first"
    input Real c[:];
    input Real x;
    output Real y = 0;
  algorithm
    for i in 1:size(c, 1) loop
      y := y * x + c[i];
    end for;
  end polyval;

  function bubbleSort
    input Real x[:];
    output Real y[size(x, 1)];
  protected
    Real t;
    Boolean swapped;
  algorithm
    y := x;
    for i in 1:size(y, 1) - 1 loop
      swapped := false;
      for j in 1:size(y, 1) - i loop
        if y[j] > y[j + 1] then
          t := y[j];
          y[j] := y[j + 1];
          y[j + 1] := t;
          swapped := true;
        end if;
      end for;
      if not swapped then
        break;
      end if;
    end for;
  end bubbleSort;

  function cumsum "Element assignment into an output sized by an input"
    input Integer n;
    output Integer s[n];
  algorithm
    s[1] := 1;
    for i in 2:n loop
      s[i] := s[i - 1] + i;
    end for;
  end cumsum;

  function swapRows
    input Real A[:, :];
    input Integer i;
    input Integer j;
    output Real B[size(A, 1), size(A, 2)] = A;
  algorithm
    B[i, :] := A[j, :];
    B[j, :] := A[i, :];
  end swapRows;

  function regRoot "Anti-symmetric square root with a finite derivative at 0"
    input Real x;
    input Real delta = 0.01 "Range of significant deviation from sqrt(abs(x))";
    output Real y;
  algorithm
    y := x / (x * x + delta * delta) ^ 0.25;
  end regRoot;

  function valveFlow "Turbulent flow through an orifice, regularised at dp = 0"
    input Pressure dp;
    input Real Kv "Flow per square root of pressure";
    output Real q;
  algorithm
    q := Kv * regRoot(dp, 1e3);
  end valveFlow;

  function weight
    input Real m;
    output Real w = m * g;
  end weight;

  function norm
    input Point p;
    output Real n;
  algorithm
    n := sqrt(p.x ^ 2 + p.y ^ 2);
  end norm;

  function move
    input Point p;
    input Real dx;
    output Point q;
  algorithm
    q := p;
    q.x := q.x + dx;
  end move;

  function flowOf
    input Mode m;
    output Real q;
  algorithm
    q := if m == Mode.off then 0 elseif m == Mode.low then 1.5 else 3;
  end flowOf;

  function totalFlow
    output Real total = 0;
  algorithm
    for m in Mode loop
      total := total + flowOf(m);
    end for;
  end totalFlow;

  partial function Base
    input Real x;
    output Real y;
  end Base;

  function twice
    extends Base;
  algorithm
    y := 2 * x;
  end twice;

  function builtinSin
    input Real u;
    output Real y;
  external "builtin" y = sin(u);
  end builtinSin;

  function cFunction
    input Real u;
    output Real y;
  external "C" y = myCFunction(u);
  end cFunction;

  function checkedRoot
    input Real x;
    output Real y;
  algorithm
    assert(x >= 0, "x must not be negative, got " + String(x));
    y := sqrt(x);
  end checkedRoot;

  function rootOfDifference
    input Real a;
    input Real b;
    output Real y;
  algorithm
    y := sqrt(a - b);
  end rootOfDifference;

  function positivePart
    input Real x;
    output Real y;
  algorithm
    if x > 0 then
      y := x;
    end if;
  end positivePart;

  function forever
    input Integer n;
    output Integer y;
  algorithm
    y := forever(n + 1);
  end forever;

  function spin
    input Integer n;
    output Integer y = 0;
  algorithm
    while true loop
      y := y + n;
    end while;
  end spin;

  function pick
    input Real x[:];
    input Integer i;
    output Real y;
  algorithm
    y := x[i];
  end pick;

  function setInput
    input Real x;
    output Real y;
  algorithm
    x := 2;
    y := x;
  end setInput;

  function callsUnknown
    input Real x;
    output Real y;
  algorithm
    y := notDefinedAnywhere(x);
  end callsUnknown;
  function loops "A for loop over an array, two iterators, a while loop left by break"
    input Integer n;
    output Integer total = 0;
  protected
    Integer k = 0;
  algorithm
    for v in {3, 5} loop
      total := total + v;
    end for;
    for i in 1:n, j in i:n loop
      total := total + 1;
    end for;
    while true loop
      k := k + 1;
      if k >= 4 then
        break;
      end if;
    end while;
    total := total + 100 * k;
  end loops;

  function sliceAssign
    output Real y[5] = zeros(5);
  algorithm
    y[2:3] := {7, 8};
    y[{5, 1}] := {1, 2};
    y[end] := y[end] + 0.5;
  end sliceAssign;

  function wrongSize
    output Real y[3];
  algorithm
    y := {1, 2};
  end wrongSize;

  function takesThree
    input Real x[3];
    output Real s = sum(x);
  end takesThree;

  function readsUnassigned
    input Real x;
    output Real y;
  protected
    Real t;
  algorithm
    y := x + t;
  end readsUnassigned;

  function tooManyTargets
    output Real s;
  protected
    Integer a;
    Integer b;
    Integer c;
  algorithm
    (a, b, c) := divmod(7, 2);
    s := a;
  end tooManyTargets;

  function assignsIterator
    output Integer s = 0;
  algorithm
    for i in 1:3 loop
      i := 2;
    end for;
  end assignsIterator;
end Functions;
