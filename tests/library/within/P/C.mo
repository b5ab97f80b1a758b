within Q;
model C
end C;
