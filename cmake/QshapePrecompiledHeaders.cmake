# Precompiled headers for qshape's own targets. Most translation units include Eigen (and the tests
# Catch2), whose parsing alone costs GCC 2-5 s per unit; a header precompiled once per target
# removes that from every unit, which roughly halves the build of the small ones. The headers are
# force-included, so a unit that forgets an include still compiles here: the fuzz build (clang,
# no precompiled headers) and consumers of the installed headers catch that.
#
# QSHAPE_PRECOMPILE_HEADERS (ON by default) turns it off, e.g. to check the includes.
option(QSHAPE_PRECOMPILE_HEADERS "Precompile the common third-party headers of each target" ON)

set(QSHAPE_COMMON_PCH_HEADERS <algorithm> <cmath> <memory> <string> <vector> <Eigen/Dense>
                              <Eigen/Sparse>)

# qshape_precompile_headers(TARGET [extra headers...]): the common headers plus the extra ones.
function(qshape_precompile_headers target)
  if(QSHAPE_PRECOMPILE_HEADERS)
    target_precompile_headers(${target} PRIVATE ${QSHAPE_COMMON_PCH_HEADERS} ${ARGN})
  endif()
endfunction()
