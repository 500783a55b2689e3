# scripts/cfg_to_toml.py on an old key = value config: every line kept (comments too), strings
# quoted, sizes as arrays, numbers as they were.
# cmake -DPYTHON=<python3> -DSCRIPT=<cfg_to_toml.py> -DINPUT=<old.cfg> -P cfg_to_toml_check.cmake
execute_process(COMMAND ${PYTHON} ${SCRIPT} ${INPUT} RESULT_VARIABLE status OUTPUT_VARIABLE toml ERROR_VARIABLE errors)
if(NOT status EQUAL 0)
  message(FATAL_ERROR "cfg_to_toml.py failed (${status}): ${errors}")
endif()
file(READ ${INPUT} original)
string(REGEX MATCHALL "\n" original_lines "${original}")
string(REGEX MATCHALL "\n" toml_lines "${toml}")
list(LENGTH original_lines original_count)
list(LENGTH toml_lines toml_count)
if(NOT original_count EQUAL toml_count)
  message(FATAL_ERROR "expected ${original_count} lines, got ${toml_count}:\n${toml}")
endif()
foreach(expected "\nhorizon = 16\n" "\nactor_hidden = [64, 64]\n" "\nmatmul_precision = \"f32\"\n"
                 "# --config refuses it and says how to convert it")
  string(FIND "${toml}" "${expected}" at)
  if(at EQUAL -1)
    message(FATAL_ERROR "expected '${expected}' in the conversion:\n${toml}")
  endif()
endforeach()
