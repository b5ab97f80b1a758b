// Item 3: the conversion functions String(...) and Integer(enumeration) (spec 3.7.1, 4.9.5).
package Conversions
  type E = enumeration(one, two, three);
  model Strings
    parameter Integer k = 4711;
    parameter Real r = 3.14159265;
    Real x = 1.5;
  equation
    assert(String(4711) == "4711", "integer");
    assert(String(k, minimumLength = 12, leftJustified = false) == "        4711", "right justified");
    assert(String(k, minimumLength = 6) == "4711  ", "left justified");
    assert(String(r, significantDigits = 4) == "3.142", "significant digits");
    assert(String(r, format = "6.2f") == "  3.14", "format");
    assert(String(E.one) == "one", "enumeration");
    assert(Integer(E.two) == 2, "ordinal");
    assert(String(true) == "true", "boolean");
    assert(String(false, minimumLength = 7, leftJustified = false) == "  false", "boolean right");
  end Strings;
  model IntegerOfEnum
    parameter E e = E.three;
    Real y;
  equation
    y = Integer(e) * time;
    annotation(experiment(StopTime = 1));
  end IntegerOfEnum;
  model WrongText
    parameter Integer k = 4711;
  equation
    assert(String(k, minimumLength = 5) == "4711", "the text is padded to five characters");
  end WrongText;
  model BadArgument
    parameter Real y = 1;
  equation
    assert(String(y, sigDigits = 3) == "1", "");
  end BadArgument;
  model NotAnEnumeration
    Real x = 2.5;
    Integer k;
  equation
    k = Integer(x);
  end NotAnEnumeration;
  model Messages
    parameter Integer n = 3;
    Real x = time;
  equation
    assert(x < 10, "x = " + String(x) + " is too large");
    assert(n == 3, "n = " + String(n));
    annotation(experiment(StopTime = 1));
  end Messages;
  model FailingMessage
    parameter Integer n = 3;
    Real x = time;
  equation
    assert(x < 0.5, "x = " + String(x, significantDigits = 3) + " for n = " + String(n));
    annotation(experiment(StopTime = 1));
  end FailingMessage;
  model NotConstant
    Real x = time;
  equation
    assert(String(x) <> "", "");
  end NotConstant;
end Conversions;
