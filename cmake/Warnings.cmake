# gf_warnings: the warning flags every target of the project links (INTERFACE only).
add_library(gf_warnings INTERFACE)
target_compile_options(gf_warnings INTERFACE $<$<COMPILE_LANGUAGE:CXX>:
  -Wall -Wextra -Wpedantic -Wshadow -Wconversion -Wno-sign-conversion -Wnon-virtual-dtor
  -Wold-style-cast -Woverloaded-virtual -Wnull-dereference -Wimplicit-fallthrough>)
# GCC 12 reports false -Wrestrict positives on `"literal" + std::string` at -O2/-O3 (GCC bug
# 105651, fixed in GCC 13); clang has no such warning.
if(CMAKE_CXX_COMPILER_ID STREQUAL "GNU")
  target_compile_options(gf_warnings INTERFACE $<$<COMPILE_LANGUAGE:CXX>:-Wno-restrict>)
endif()
if(GUIDEFLEET_WERROR)
  target_compile_options(gf_warnings INTERFACE -Werror)
endif()
