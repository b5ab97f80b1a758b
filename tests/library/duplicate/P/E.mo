within P;
model E "The file"
end E;
