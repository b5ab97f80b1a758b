within P;
model Two
end Two;
model Extra
end Extra;
