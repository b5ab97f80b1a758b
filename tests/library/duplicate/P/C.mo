within P;
model C "The file"
end C;
