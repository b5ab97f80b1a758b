// Covers: ranges `1:n`, `1:2:n` and with Real bounds and a negative step; array constructors
// and nested array constructors; comprehensions with one and two indices; reductions
// sum/max/product with `for`, with two indices; matrices `[1, 2; 3, 4]`, horizontal and
// vertical concatenation, row and column matrices; `end` in subscripts (`x[end]`,
// `x[end - 1]`, `x[2:end]`, `x[2:2:end]`); slices `T[:, 1]`, `T[1, :]`, `T[end - 1:end, {1, 4}]`;
// a subscripted parenthesised expression `(f(x))[2]`; subscripts on several parts of a
// component reference.
model Arrays "Array expressions"
  record Seg
    Real p[3];
  end Seg;

  parameter Integer n = 10;
  parameter Real L = 1.15 "Pipe length in m";
  Real idx[n] = 1:n;
  Integer odd[5] = 1:2:n;
  Real down[5] = 1.0:-0.25:0.0;
  Real xs[n] = {L*(i - 1)/(n - 1) for i in 1:n};
  Real sq[10] = {i^2 for i in 1:10};
  Real T[3, 4] = {i*10 + j for i in 1:3, j in 1:4};
  Real M[2, 2] = [1, 2; 3, 4];
  Real Mh[2, 3] = [M, {5, 6}];
  Real Mv[3, 2] = [M; 5, 6];
  Real row[1, 3] = [1, 2, 3];
  Real col[3, 1] = [1; 2; 3];
  Real nested[2, 3] = {{1, 2, 3}, {4, 5, 6}};
  Real total = sum(xs[i] for i in 1:n);
  Real total2 = sum(T[i, j] for i in 1:3, j in 1:4);
  Real peak = max(sq[i] - xs[i] for i in 1:n);
  Real fact5 = product(i for i in 1:5);
  Real last = xs[end];
  Real secondLast = xs[end - 1];
  Real tail[n - 1] = xs[2:end];
  Real evens[5] = xs[2:2:end];
  Real firstCol[3] = T[:, 1];
  Real firstRow[4] = T[1, :];
  Real corner[2, 2] = T[end - 1:end, {1, 4}];
  Real m12 = (M*M)[1, 2];
  Real second = (linspace(0, 1, 5))[2];
  Seg segs[2](each p = {1e5, 2e5, 3e5});
  Real pLast = segs[2].p[end];
end Arrays;
