// expect: `within` must come first in the file, before any class definition
model A
end A;
within Lib;
