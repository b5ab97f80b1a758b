within Examples;
model Local
end Local;
