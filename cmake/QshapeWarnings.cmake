# Warnings for qshape's own targets (not applied to dependencies).
function(qshape_set_warnings target)
  target_compile_options(${target} PRIVATE -Wall -Wextra -Wpedantic -Wshadow -Wnon-virtual-dtor
                                           -Wno-deprecated-copy)
  # GCC 12 warns -Wrestrict inside libstdc++'s char_traits for `"text" + std::string&&` at -O2
  # (a false positive, GCC bug 105329); with precompiled headers the inlining differs and the same
  # false positive also comes as -Wstringop-overflow and -Warray-bounds, at about a dozen such
  # concatenations. ASan checks the bounds at run time.
  if(CMAKE_CXX_COMPILER_ID STREQUAL "GNU" AND CMAKE_CXX_COMPILER_VERSION VERSION_LESS 13)
    target_compile_options(${target} PRIVATE -Wno-restrict -Wno-stringop-overflow -Wno-array-bounds)
  endif()
endfunction()
