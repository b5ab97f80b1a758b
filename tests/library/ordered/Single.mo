within;
package Single "A top-level package stored as one file"
  model Inner
  end Inner;
end Single;
