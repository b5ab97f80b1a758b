within P;
model Good
end Good;
