within;
package Examples "A library package that shadows the embedded one"
end Examples;
