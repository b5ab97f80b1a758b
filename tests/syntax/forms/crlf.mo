// Covers: a file with CRLF line endings and no byte order mark: line comments ended by
// CRLF, a block comment over several CRLF lines, a string spanning a CRLF line break, and
// declarations and equations on CRLF-terminated lines.
model CrlfModel "Written on Windows"
  parameter Real k = 2; // line comment ended by CR LF
  Real x(start = 1, fixed = true);
  /* a block comment
     over two lines */
  Real y "first line
second line";
equation
  der(x) = -k*x;
  y = 2*x;
end CrlfModel;
