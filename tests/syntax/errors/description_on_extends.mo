// expect: an extends clause takes no description string (only an annotation); `;` expected
model DescriptionOnExtends
  extends Base "not allowed here";
end DescriptionOnExtends;
