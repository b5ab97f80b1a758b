// The within clause is missing.
package Sub
end Sub;
