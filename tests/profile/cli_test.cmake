# Runs `furrow profile` (path in FURROW) on valid and invalid input; checks exit codes and JSON.
if(NOT FURROW)
  message(FATAL_ERROR "pass -DFURROW=<path to the furrow tool>")
endif()

# 1. One S: h0/a0 = 0.1, S = 0.9 gives h/h0 = 12.2 (docs/method.md#gain-and-depth-limit).
execute_process(COMMAND ${FURROW} profile --a0 1 --h0 0.1 --s 0.9 --samples 5
                RESULT_VARIABLE code OUTPUT_VARIABLE out ERROR_VARIABLE err)
if(NOT code EQUAL 0)
  message(FATAL_ERROR "valid input: exit ${code}, stderr: ${err}")
endif()
string(JSON h GET "${out}" h)
string(JSON stretched GET "${out}" stretched)
string(JSON sample_count LENGTH "${out}" samples)
string(JSON last_x GET "${out}" samples 4 0)
string(JSON reach GET "${out}" A)
if(h LESS 1.215 OR h GREATER 1.225)
  message(FATAL_ERROR "h = ${h}, expected 1.22 (h/h0 = 12.2)\n${out}")
endif()
if(NOT stretched STREQUAL "OFF" AND NOT stretched STREQUAL "false")
  message(FATAL_ERROR "stretched = ${stretched}\n${out}")
endif()
if(NOT sample_count EQUAL 5 OR NOT last_x EQUAL reach)
  message(FATAL_ERROR "samples: ${sample_count}, last x ${last_x}, A ${reach}\n${out}")
endif()

# 2. A range prints an array, one object per S; Eq. 9 method.
execute_process(COMMAND ${FURROW} profile --a0 1 --h0 0.3 --s 1:0.5:6 --method approx
                RESULT_VARIABLE code OUTPUT_VARIABLE out ERROR_VARIABLE err)
if(NOT code EQUAL 0)
  message(FATAL_ERROR "range: exit ${code}, stderr: ${err}")
endif()
string(JSON count LENGTH "${out}")
string(JSON last_s GET "${out}" 5 S)
string(JSON last_h GET "${out}" 5 h)
if(NOT count EQUAL 6 OR NOT last_s EQUAL 0.5 OR last_h LESS 0.9160 OR last_h GREATER 0.9170)
  message(FATAL_ERROR "range output wrong (expected 6 objects, S=0.5, h=sqrt(0.84)=0.9165)\n${out}")
endif()

# 3. Invalid values: exit 2 and a message naming the parameter.
foreach(case "--a0;-1;--h0;0.1;--s;0.9|a0" "--a0;1;--h0;0.1;--s;0|shrink ratio S"
             "--a0;1;--h0;0.1;--s;0.9;--reach;1.5|reach A0" "--a0;1;--h0;0.1;--s;0.9;--method;fast|--method"
             "--a0;1;--h0;0.1;--s;1:0.5:0|--s: N" "--a0;abc;--h0;0.1;--s;0.9|a0")
  string(REPLACE "|" ";" parts "${case}")
  list(POP_BACK parts expected)
  execute_process(COMMAND ${FURROW} profile ${parts}
                  RESULT_VARIABLE code OUTPUT_VARIABLE out ERROR_VARIABLE err)
  if(NOT code EQUAL 2)
    message(FATAL_ERROR "'${parts}': exit ${code}, expected 2\n${out}${err}")
  endif()
  string(FIND "${err}" "${expected}" found)
  if(found EQUAL -1)
    message(FATAL_ERROR "'${parts}': stderr does not mention '${expected}': ${err}")
  endif()
endforeach()

# 4. --help works.
execute_process(COMMAND ${FURROW} profile --help RESULT_VARIABLE code OUTPUT_VARIABLE out)
if(NOT code EQUAL 0 OR NOT out MATCHES "--depth-limit")
  message(FATAL_ERROR "--help: exit ${code}\n${out}")
endif()
message(STATUS "furrow profile CLI checks passed")
