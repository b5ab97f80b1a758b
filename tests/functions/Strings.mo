package Strings "Self-contained copies of the MSL's declarations of Modelica.Utilities.Strings and Streams (external C functions run natively), and models that use them"
  type Compare = enumeration(Less, Equal, Greater);

  pure function length
    input String string;
    output Integer result;
  external "C" result = ModelicaStrings_length(string);
  end length;

  pure function substring
    input String string;
    input Integer startIndex(min = 1);
    input Integer endIndex;
    output String result;
  external "C" result = ModelicaStrings_substring(string, startIndex, endIndex);
  end substring;

  pure function compare
    input String string1;
    input String string2;
    input Boolean caseSensitive = true;
    output Compare result;
  external "C" result = ModelicaStrings_compare(string1, string2, caseSensitive);
  end compare;

  function isEqual
    input String string1;
    input String string2;
    input Boolean caseSensitive = true;
    output Boolean identical;
  algorithm
    identical := compare(string1, string2, caseSensitive) == Compare.Equal;
  end isEqual;

  pure function scanReal
    input String string;
    input Integer startIndex(min = 1) = 1;
    input Boolean unsigned = false;
    output Integer nextIndex;
    output Real number;
  external "C" ModelicaStrings_scanReal(string, startIndex, unsigned, nextIndex, number);
  end scanReal;

  pure function scanInteger
    input String string;
    input Integer startIndex(min = 1) = 1;
    input Boolean unsigned = false;
    output Integer nextIndex;
    output Integer number;
  external "C" ModelicaStrings_scanInteger(string, startIndex, unsigned, nextIndex, number);
  end scanInteger;

  pure function scanString
    input String string;
    input Integer startIndex(min = 1) = 1;
    output Integer nextIndex;
    output String string2;
  external "C" ModelicaStrings_scanString(string, startIndex, nextIndex, string2);
  end scanString;

  pure function scanIdentifier
    input String string;
    input Integer startIndex(min = 1) = 1;
    output Integer nextIndex;
    output String identifier;
  external "C" ModelicaStrings_scanIdentifier(string, startIndex, nextIndex, identifier);
  end scanIdentifier;

  pure function skipWhiteSpace
    input String string;
    input Integer startIndex(min = 1) = 1;
    output Integer nextIndex;
  external "C" nextIndex = ModelicaStrings_skipWhiteSpace(string, startIndex);
  end skipWhiteSpace;

  pure function hashString
    input String string;
    output Integer hash;
  external "C" hash = ModelicaStrings_hashString(string);
  end hashString;

  impure function print
    input String string = "";
    input String fileName = "";
  external "C" ModelicaInternal_print(string, fileName);
  end print;

  impure function countLines
    input String fileName;
    output Integer numberOfLines;
  external "C" numberOfLines = ModelicaInternal_countLines(fileName);
  end countLines;

  impure function readLine
    input String fileName;
    input Integer lineNumber(min = 1);
    output String string;
    output Boolean endOfFile;
  external "C" string = ModelicaInternal_readLine(fileName, lineNumber, endOfFile);
  end readLine;

  function secondNumber "The second number of a text like '  x = 2.5e3, 7': scanned after an identifier, a '=' and a comma"
    input String text;
    output Real value;
  protected
    Integer i;
    String name;
    Real first;
  algorithm
    (i, name) := scanIdentifier(text);
    i := skipWhiteSpace(text, i) + 1;
    (i, first) := scanReal(text, i);
    i := skipWhiteSpace(text, i) + 1;
    (i, value) := scanReal(text, i);
  end secondNumber;

  model Values "Each check is the size of an array (a value needed when compiling): okN has 1 element when check N holds, 2 otherwise"
    Real ok1[if length("This is line 111") == 16 then 1 else 2] = fill(1, size(ok1, 1));
    Real ok2[if substring("This is line 111", 9, 12) == "line" then 1 else 2] = fill(1, size(ok2, 1));
    Real ok3[if substring("This is line 111", 9, 0) == "" then 1 else 2] = fill(1, size(ok3, 1));
    Real ok4[if compare("a", "b") == Compare.Less then 1 else 2] = fill(1, size(ok4, 1));
    Real ok5[if compare("ABC", "abc", false) == Compare.Equal then 1 else 2] = fill(1, size(ok5, 1));
    Real ok6[if compare("b", "a") == Compare.Greater then 1 else 2] = fill(1, size(ok6, 1));
    Real ok7[if isEqual("Pump", "pump", false) then 1 else 2] = fill(1, size(ok7, 1));
    Real ok8[if hashString("this is a test") == 1827717433 then 1 else 2] = fill(1, size(ok8, 1));
    Real ok9[if hashString("Controller.noise1") == -1025762750 then 1 else 2] = fill(1, size(ok9, 1));
    Real ok10[if secondNumber("  x = 2.5e3, -7.25") == -7.25 then 1 else 2] = fill(1, size(ok10, 1));
    Real ok11[if scanInteger("  -123abc") == 7 then 1 else 2] = fill(1, size(ok11, 1));
    Real ok12[if skipWhiteSpace("   x") == 4 then 1 else 2] = fill(1, size(ok12, 1));
    annotation(experiment(StopTime = 1));
  end Values;

  model Scans "Scans through tuple assignments in a function, and their failures (nextIndex = startIndex)"
    function scanAll
      input String s;
      output Real r[6];
    protected
      Integer i;
      Integer n;
      String t;
      Real x;
    algorithm
      (i, n) := scanInteger(s);
      r[1] := i;
      r[2] := n;
      (i, t) := scanString(s, i);
      r[3] := i;
      r[4] := if t == "a b" then 1 else 0;
      (i, x) := scanReal("12.5", 1, true);
      r[5] := x;
      (i, x) := scanReal("+1", 1, true);
      r[6] := i;
    end scanAll;
    function scansHold "42 ends before index 4, the string \"a b\" before index 10; 12.5 scanned unsigned; an unsigned scan of +1 fails at 1"
      input String s;
      output Boolean ok;
    protected
      Real r[6];
    algorithm
      r := scanAll(s);
      ok := r[1] == 4 and r[2] == 42 and r[3] == 10 and r[4] == 1 and r[5] == 12.5 and r[6] == 1;
    end scansHold;
    Real ok[if scansHold(" 42 \"a b\" rest") then 1 else 2] = {1};
    annotation(experiment(StopTime = 1));
  end Scans;

  impure function writeTwo "Prints two lines to fileName and returns how many lines the file holds"
    input String fileName;
    output Integer lines;
  algorithm
    print("first line", fileName);
    print("x = " + String(2.5), fileName);
    lines := countLines(fileName);
  end writeTwo;

  model Printing "print appends lines to the file a parameter names (a parameter binding may call an impure function); countLines reads it back"
    Real n[writeTwo("hydrosim-print-test.txt")] = {1, 1};
    annotation(experiment(StopTime = 1));
  end Printing;

  model MissingFile "readLine of a file that does not exist is an error naming it"
    Real n[countLines("no/such/dir/hydrosim-missing.txt")] = {1};
    annotation(experiment(StopTime = 1));
  end MissingFile;
end Strings;
