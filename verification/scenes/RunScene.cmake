# Runs a scene through the public command line and checks its output:
#   cmake -DBIN=bedshear -DCHECK=check_scene -DSCENE=file.toml -DNAME=check -DOUT=dir -P RunScene.cmake
file(REMOVE_RECURSE ${OUT})
execute_process(COMMAND ${BIN} run ${SCENE} --output ${OUT} --quiet RESULT_VARIABLE run)
if(NOT run EQUAL 0)
  message(FATAL_ERROR "bedshear run ${SCENE} failed (${run})")
endif()
execute_process(COMMAND ${CHECK} ${NAME} ${OUT} RESULT_VARIABLE check)
if(NOT check EQUAL 0)
  message(FATAL_ERROR "${SCENE}: the output does not meet its reference")
endif()
