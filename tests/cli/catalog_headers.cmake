# Every block, plant and robot model defined in a family folder is in its family's catalog
# (the type lists of the umbrella headers, include/monopod/catalog.hpp), with the header it
# is defined in; and every catalog row names a header that defines its type.
#
# A definition is a namespace-level `struct NAME` or `class NAME` (at the start of a line)
# whose body declares `using outputs = ...` (a block or a plant) or, failing that,
# `static constexpr int nq = <number>` (a robot model). The catalog is `monopod blocks
# --markdown`: a row's first backquoted cell is the type (the robot table's second), the
# header is the third cell.
cmake_minimum_required(VERSION 3.20)  # IN_LIST, string(REPEAT)
# -DCLI=<monopod> -DROOT=<folder holding laws/ and robots/ to scan> -DINCLUDE=<include/monopod>
# [-DTABLE=<file>: check that Markdown instead of the CLI's (catalog_moved_header.cmake)]
if(TABLE)
  file(READ ${TABLE} table)
else()
  execute_process(COMMAND ${CLI} blocks --markdown OUTPUT_VARIABLE table RESULT_VARIABLE rc ERROR_VARIABLE err)
  if(NOT rc EQUAL 0)
    message(FATAL_ERROR "monopod blocks --markdown failed (${rc}): ${err}")
  endif()
endif()

# The catalog's rows as NAME@HEADER (NAME without template arguments).
string(REPLACE "\n" ";" lines "${table}")
set(listed "")
set(table_kind "")
foreach(line IN LISTS lines)
  if(line MATCHES "^\\| block \\|")
    set(table_kind block)
  elseif(line MATCHES "^\\| robot \\|")
    set(table_kind robot)
  elseif(line MATCHES "^\\| `([^`]*)` \\| ([^|]*) \\| `([^`]*)` \\|")
    if(table_kind STREQUAL "robot")
      string(REGEX MATCH "^\\| `[^`]*` \\| `([A-Za-z_0-9]+)" _ "${line}")
    else()
      string(REGEX MATCH "^\\| `([A-Za-z_0-9]+)" _ "${line}")
    endif()
    set(name ${CMAKE_MATCH_1})
    string(REGEX MATCH "^\\| `[^`]*` \\| [^|]* \\| `([^`]*)` \\|" _ "${line}")
    set(header ${CMAKE_MATCH_1})
    if(name STREQUAL "" OR header STREQUAL "")
      message(FATAL_ERROR "cannot read the type and header of the catalog row: ${line}")
    endif()
    list(APPEND listed "${name}@${header}")
  endif()
endforeach()
list(LENGTH listed n_listed)
if(n_listed EQUAL 0)
  message(FATAL_ERROR "monopod blocks --markdown lists no block")
endif()

# Each row's header exists and defines the type.
foreach(item IN LISTS listed)
  string(REPLACE "@" ";" parts "${item}")
  list(GET parts 0 name)
  list(GET parts 1 header)
  if(NOT EXISTS ${INCLUDE}/${header})
    message(FATAL_ERROR "the catalog lists ${name} in ${header}, which is not a header of include/monopod/")
  endif()
  file(STRINGS ${INCLUDE}/${header} defs REGEX "^(struct|class) ${name}( |$)")
  if(NOT defs)
    message(FATAL_ERROR "the catalog lists ${name} in ${header}, which does not define it: give the header it is defined in")
  endif()
endforeach()

# Every definition in ROOT's family folders is a row.
file(GLOB_RECURSE headers RELATIVE ${ROOT} ${ROOT}/laws/*.hpp ${ROOT}/robots/*.hpp)
list(SORT headers)
set(found 0)
foreach(h IN LISTS headers)
  # Only the lines that matter (a whole file as a CMake list would split at ';' and join at
  # an unbalanced '[').
  file(STRINGS ${ROOT}/${h} body REGEX "^((struct|class) [A-Za-z_]| +using outputs = | +static constexpr int nq = )")
  set(current "")
  set(kind "")
  set(defined "")
  foreach(line IN LISTS body)
    if(line MATCHES "^(struct|class) ([A-Za-z_][A-Za-z_0-9]*)[^;]*$")
      set(current ${CMAKE_MATCH_2})
    elseif(NOT current STREQUAL "" AND NOT "${current}" IN_LIST defined)
      if(line MATCHES "^ +using outputs = ")
        set(kind "block or plant")
      elseif(line MATCHES "^ +static constexpr int nq = [0-9]")
        set(kind "robot model")
      else()
        continue()
      endif()
      list(APPEND defined ${current})
      math(EXPR found "${found} + 1")
      if(NOT "${current}@${h}" IN_LIST listed)
        message(FATAL_ERROR "${h} defines ${current} (a ${kind}), which is in no family's list with that header: "
                            "add a catalog::entry to its family's umbrella header")
      endif()
    endif()
  endforeach()
endforeach()
if(found EQUAL 0)
  message(FATAL_ERROR "no block, plant or model found under ${ROOT}/laws and ${ROOT}/robots")
endif()
message(STATUS "${found} blocks, plants and models in laws/ and robots/, each in its family's list; "
               "${n_listed} catalog rows, each in the header that defines it")
