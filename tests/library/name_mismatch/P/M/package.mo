within P;
model M "A model stored as a directory"
end M;
