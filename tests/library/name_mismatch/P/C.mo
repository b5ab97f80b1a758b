within P;
model D "In C.mo"
end D;
