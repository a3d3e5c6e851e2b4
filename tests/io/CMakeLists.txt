bedshear_test(io tests_checkpoint.cpp tests_output.cpp tests_damaged_files.cpp tests_grain_forces.cpp
  tests_xdmf.cpp tests_trajectories.cpp tests_grain_order.cpp)
target_compile_definitions(test_io PRIVATE BEDSHEAR_DOCS="${PROJECT_SOURCE_DIR}/docs")

# run.xmf read as tools read it: validated by xmllint against the XDMF 3 model, every DataItem
# resolved with h5py, and opened by ParaView's XDMF 3 reader where pvpython is installed
# (scripts/install-deps.sh installs it). Debian's Python first: it has h5py.
find_program(BEDSHEAR_H5PY_PYTHON NAMES python3 HINTS /usr/bin)
find_program(BEDSHEAR_PVPYTHON pvpython)
if(NOT BEDSHEAR_PVPYTHON)
  message(STATUS "pvpython not found: io.xdmf_readers checks run.xmf without ParaView's reader")
endif()
set(xdmf ${CMAKE_CURRENT_SOURCE_DIR}/xdmf)
add_test(NAME io.xdmf_readers
  COMMAND ${CMAKE_COMMAND} -DBIN=$<TARGET_FILE:bedshear> -DSCENE=${xdmf}/scene.toml
          -DOUT=${CMAKE_CURRENT_BINARY_DIR}/out/xdmf -DXSD=${xdmf}/xdmf3_model.xsd
          -DPYTHON=${BEDSHEAR_H5PY_PYTHON} -DCHECK=${xdmf}/check_xdmf.py
          -DPVPYTHON=${BEDSHEAR_PVPYTHON} -DOPEN=${xdmf}/open_in_paraview.py
          -P ${xdmf}/CheckXdmf.cmake)
