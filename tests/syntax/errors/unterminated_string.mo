// expect: the string that starts on line 3 is never closed (a `"` is missing)
model UnterminatedString
  Real x "pressure in Pa;
equation
  x = 1;
end UnterminatedString;
