within P.Sub;
model Fine
end Fine;
