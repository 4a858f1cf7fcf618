# cmake -DIN=file -DOUT=file.cc -P embed_text.cmake
# Writes a C++ source defining `const char* ka::viewer::kPageHtml`: the text
# of IN, split into raw string literals of at most 8000 bytes.
file(READ "${IN}" text)
string(LENGTH "${text}" n)
set(out "// Generated from ${IN} by cmake/embed_text.cmake; do not edit.\nnamespace ka::viewer {\nextern const char* const kPageHtml;\nconst char* const kPageHtml =\n")
set(i 0)
while(i LESS n)
  string(SUBSTRING "${text}" ${i} 8000 chunk)
  string(APPEND out "R\"KA_EMBED(${chunk})KA_EMBED\"\n")
  math(EXPR i "${i} + 8000")
endwhile()
string(APPEND out ";\n}  // namespace ka::viewer\n")
file(WRITE "${OUT}.tmp" "${out}")
file(COPY_FILE "${OUT}.tmp" "${OUT}" ONLY_IF_DIFFERENT)
file(REMOVE "${OUT}.tmp")
