# The layering rule of DESIGN.md, enforced at build time:
#   planner/  a pure library: nothing from engine/ or app/, no YAML, no GL/EGL, no assimp, no file or
#             console I/O (<fstream>, <iostream>, <cstdio>, <filesystem>);
#   engine/   media only: nothing from planner/ or app/, no YAML (task scripts are app's).
# Run as a script:  cmake -DROOT=<source root> -P cmake/check_layering.cmake
# Prints every offending include as FILE:LINE: error: ... and fails when there is one.
if(NOT DEFINED ROOT)
  message(FATAL_ERROR "check_layering: pass -DROOT=<source root>")
endif()

set(planner_forbidden
    "\"engine/" "\"app/" "<yaml-cpp/" "<GL/" "<EGL/" "<assimp/" "<fstream>" "<iostream>" "<cstdio>"
    "<stdio.h>" "<filesystem>")
set(engine_forbidden "\"planner/" "\"app/" "<yaml-cpp/")

set(violations 0)
foreach(layer planner engine)
  file(GLOB_RECURSE sources ${ROOT}/${layer}/*.cpp ${ROOT}/${layer}/*.hpp ${ROOT}/${layer}/*.h)
  foreach(source ${sources})
    file(STRINGS ${source} lines REGEX "^[ \t]*#[ \t]*include")
    file(STRINGS ${source} all_lines)
    foreach(line ${lines})
      foreach(pattern ${${layer}_forbidden})
        string(FIND "${line}" "${pattern}" at)
        if(NOT at EQUAL -1)
          list(FIND all_lines "${line}" index)
          math(EXPR line_number "${index} + 1")
          file(RELATIVE_PATH shown ${ROOT} ${source})
          message("${shown}:${line_number}: error: ${layer}/ may not include ${pattern}... "
                  "(DESIGN.md layering: ${line})")
          math(EXPR violations "${violations} + 1")
        endif()
      endforeach()
    endforeach()
  endforeach()
endforeach()
if(violations GREATER 0)
  message(FATAL_ERROR "check_layering: ${violations} include(s) break the layering rule")
endif()
