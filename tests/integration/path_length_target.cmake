# path_length_target.cmake — issue 10's length target on a fixed map: vp_plan plan with the default
# path kind must give path_kind KIND and a polyline no longer than MAX_LENGTH metres, and the path must
# pass check_path (the independent checker, against the scenario's true shapes).
# cmake -DVP_PLAN=exe -DCHECK=check_path -DSCENARIO=file -DKIND=shortest -DMAX_LENGTH=m -DOUT=file -P ...
cmake_minimum_required(VERSION 3.20)
execute_process(COMMAND ${VP_PLAN} plan ${SCENARIO} RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err)
file(WRITE "${OUT}" "${out}")
if(NOT rc EQUAL 0)
    message(FATAL_ERROR "vp_plan plan ${SCENARIO}: exit ${rc}: ${err}")
endif()
string(JSON kind GET "${out}" path_kind)
string(JSON len GET "${out}" length)
string(JSON len_exact GET "${out}" length_exact)
message(STATUS "${SCENARIO}: path_kind ${kind}, length ${len} m (polyline), length_exact ${len_exact} m; "
               "target <= ${MAX_LENGTH} m")
if(NOT kind STREQUAL KIND)
    message(FATAL_ERROR "path_kind ${kind}, expected ${KIND} (the default)")
endif()
if(NOT len LESS_EQUAL MAX_LENGTH)
    message(FATAL_ERROR "length ${len} m > ${MAX_LENGTH} m")
endif()
execute_process(COMMAND ${CHECK} path ${SCENARIO} ${OUT} RESULT_VARIABLE crc OUTPUT_VARIABLE cout ERROR_VARIABLE cerr)
if(NOT crc EQUAL 0)
    message(FATAL_ERROR "check_path: ${cout}${cerr}")
endif()
