# Writes compiler_fingerprint.h: a hash of the compiler's sources and the grammar, so that
# object code cached by one build of VSL is never loaded by another (compiler/object_cache.h).
# Run at build time whenever one of those files changes: cmake -DSOURCE_DIR=... -DOUT=... -P.
file(GLOB sources "${SOURCE_DIR}/compiler/*.cc" "${SOURCE_DIR}/compiler/*.h" "${SOURCE_DIR}/grammar/*.g4")
list(SORT sources)
set(all "")
foreach(f IN LISTS sources)
  file(SHA256 "${f}" h)
  string(APPEND all "${h}")
endforeach()
string(SHA256 fingerprint "${all}")
file(WRITE "${OUT}.tmp" "// Made by compiler/fingerprint.cmake; do not edit.\n#define VSL_COMPILER_FINGERPRINT \"${fingerprint}\"\n")
file(COPY_FILE "${OUT}.tmp" "${OUT}" ONLY_IF_DIFFERENT)
