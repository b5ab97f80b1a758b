within P;
package C "The directory"
end C;
