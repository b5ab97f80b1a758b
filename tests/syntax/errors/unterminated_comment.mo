// expect: the block comment opened on line 3 is never closed (a `*/` is missing)
model UnterminatedComment
  /* this comment has no end
  Real x;
end UnterminatedComment;
