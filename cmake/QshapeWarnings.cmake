# Warnings for qshape's own targets (not applied to dependencies).
function(qshape_set_warnings target)
  target_compile_options(${target} PRIVATE -Wall -Wextra -Wpedantic -Wshadow -Wnon-virtual-dtor
                                           -Wno-deprecated-copy)
  # GCC 12 warns -Wrestrict, and -Wstringop-overflow when the headers are precompiled, inside
  # libstdc++'s char_traits for `"text" + std::string&&` at -O2 (a false positive, GCC bug
  # 105329); they fired at eight such concatenations.
  if(CMAKE_CXX_COMPILER_ID STREQUAL "GNU" AND CMAKE_CXX_COMPILER_VERSION VERSION_LESS 13)
    target_compile_options(${target} PRIVATE -Wno-restrict -Wno-stringop-overflow)
  endif()
endfunction()
