# cmake -DDIR=<folder> -DSTAMP=<file> -DREGEX=<forbidden include paths> -DALLOWED=<words>
#       -P check_layering.cmake
file(GLOB_RECURSE files "${DIR}/*.hpp" "${DIR}/*.cpp")
set(bad "")
foreach(f IN LISTS files)
  file(STRINGS "${f}" lines REGEX "^[ \t]*#[ \t]*include[ \t]*[<\"]${REGEX}")
  foreach(line IN LISTS lines)
    string(APPEND bad "\n  ${f}: ${line}")
  endforeach()
endforeach()
if(bad)
  message(FATAL_ERROR "layering: this library may include ${ALLOWED}; found:${bad}")
endif()
file(TOUCH "${STAMP}")
