#!/bin/sh
# Builds the fuzz corpora from every .mo file in the repository (a package member's
# `within Examples;` becomes `within;` so the file stands alone). Run from fuzz/.
set -eu
for target in parse pipeline; do
  mkdir -p "corpus/$target"
  find .. -name '*.mo' -not -path './*' | while read -r f; do
    name=$(echo "$f" | sed 's|^\.\./||; s|/|_|g')
    sed 's/^within Examples;/within;/' "$f" > "corpus/$target/$name"
  done
done
echo "corpus: $(ls corpus/parse | wc -l) files per target"
