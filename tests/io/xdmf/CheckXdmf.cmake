# Runs the scene through the public command line and reads its run.xmf as tools do:
#   cmake -DBIN=bedshear -DSCENE=scene.toml -DOUT=dir -DXSD=xdmf3_model.xsd -DPYTHON=python3
#         -DCHECK=check_xdmf.py [-DPVPYTHON=pvpython -DOPEN=open_in_paraview.py] -P CheckXdmf.cmake
# xmllint validates it against the XDMF 3 model (and refuses a copy with a topology the model
# does not know, so the schema is seen to bite), h5py resolves every DataItem, and ParaView's
# own XDMF 3 reader opens it when pvpython is present.
file(REMOVE_RECURSE ${OUT})
execute_process(COMMAND ${BIN} run ${SCENE} --output ${OUT} --quiet RESULT_VARIABLE rc)
if(NOT rc EQUAL 0)
  message(FATAL_ERROR "bedshear run ${SCENE} failed (${rc})")
endif()
execute_process(COMMAND xmllint --noout --schema ${XSD} ${OUT}/run.xmf RESULT_VARIABLE rc)
if(NOT rc EQUAL 0)
  message(FATAL_ERROR "run.xmf does not validate against the XDMF 3 model")
endif()
file(READ ${OUT}/run.xmf xmf)
string(REPLACE "3DRectMesh" "3DRectangleMesh" bad "${xmf}")
file(WRITE ${OUT}/bad.xmf "${bad}")
execute_process(COMMAND xmllint --noout --schema ${XSD} ${OUT}/bad.xmf RESULT_VARIABLE rc
                OUTPUT_QUIET ERROR_QUIET)
if(rc EQUAL 0)
  message(FATAL_ERROR "the schema accepts a topology the XDMF 3 model does not know")
endif()
file(REMOVE ${OUT}/bad.xmf)
execute_process(COMMAND ${PYTHON} ${CHECK} ${OUT} RESULT_VARIABLE rc)
if(NOT rc EQUAL 0)
  message(FATAL_ERROR "run.xmf does not match its HDF5 files")
endif()
if(PVPYTHON)
  execute_process(COMMAND ${PVPYTHON} --force-offscreen-rendering ${OPEN} ${OUT} RESULT_VARIABLE rc)
  if(NOT rc EQUAL 0)
    message(FATAL_ERROR "ParaView's XDMF 3 reader does not read run.xmf as written")
  endif()
endif()
