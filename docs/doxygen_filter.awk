# Doxygen INPUT_FILTER for the public headers, which are commented with plain // (they are read
# line by line in the code). The comment at the top of a header documents the file (#pragma once
# becomes \file) and is kept verbatim, maths laid out as written; a later comment line documents
# the declaration below it (///); a comment after code documents that member (///<, and so do
# comment lines aligned under it). Every line stays on its line, so Doxygen's line numbers are
# the header's.
function flush_top(    i) {
  if (ntop == 0) { print "/// \\file"; return }
  print "/*! \\file"
  top[1] = "\\verbatim " top[1]
  top[ntop] = top[ntop] " \\endverbatim */"
  for (i = 1; i <= ntop; ++i) print top[i]
  ntop = 0
}
{
  line = $0
  if (line == "#pragma once") { in_top = 1; ntop = 0; trailing = 0; next }
  if (in_top && line ~ /^\/\//) { sub(/^\/\/ ?/, "", line); top[++ntop] = line; next }
  if (in_top) { flush_top(); in_top = 0 }
  if (line ~ /NOLINT/) { print line; trailing = 0; next }
  if (line ~ /^[ \t]*\/\//) {
    p = index(line, "//")
    tag = (trailing && p == column) ? "///<" : "///"
    if (tag == "///") trailing = 0
    print substr(line, 1, p - 1) tag substr(line, p + 2)
    next
  }
  trailing = 0
  if (match(line, /[;,][ \t]*\/\/ /)) {
    column = RSTART + RLENGTH - 3
    line = substr(line, 1, column - 1) "///<" substr(line, column + 2)
    trailing = 1
  }
  print line
}
END { if (in_top) flush_top() }
