within P;
model A
end A;
