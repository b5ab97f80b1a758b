// expect: `equation` is a reserved keyword and cannot be used as a component name
model KeywordAsName
  parameter Real equation = 1;
end KeywordAsName;
