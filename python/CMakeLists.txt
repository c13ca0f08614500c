# python/: the `wrft` Python module (pybind11) and the Python policies of
# `wrft run --policy python:FILE.py:CLASS`. Built when Debian's python3-dev, pybind11-dev and
# python3-numpy are found (scripts/install-deps.sh installs them); skipped with a message if not.
# Debian's interpreter is preferred over one earlier on PATH (pyenv, conda): the module must load
# into the python3 the tests and users run, and numpy must import there.
if(NOT Python3_EXECUTABLE AND EXISTS /usr/bin/python3)
  set(Python3_EXECUTABLE /usr/bin/python3)
endif()
find_package(Python3 3.9 COMPONENTS Interpreter Development)
if(Python3_FOUND)
  set(PYBIND11_FINDPYTHON ON)
  find_package(pybind11 2.6 CONFIG QUIET)
endif()
set(WRFT_PYTHON_OK OFF)
if(Python3_FOUND AND pybind11_FOUND)
  execute_process(COMMAND ${Python3_EXECUTABLE} -c "import numpy" RESULT_VARIABLE _wrft_numpy_rc
                  OUTPUT_QUIET ERROR_QUIET)
  if(_wrft_numpy_rc EQUAL 0)
    set(WRFT_PYTHON_OK ON)
  endif()
endif()
if(NOT WRFT_PYTHON_OK)
  message(STATUS "wrft: Python module skipped (needs python3-dev, pybind11-dev and python3-numpy)")
  return()
endif()
message(STATUS "wrft: Python module for ${Python3_EXECUTABLE} (${Python3_VERSION})")
set(WRFT_PYTHON_EXECUTABLE ${Python3_EXECUTABLE} PARENT_SCOPE)

# The policy adapter and the episode channel use Python's C API but link no libpython: the wrft
# executable links it (embedded interpreter), the module gets it from the interpreter that loads it.
add_library(wrft_python_core STATIC python_policy.cc env_session.cc sim_thread.cc)
target_include_directories(wrft_python_core PUBLIC ${PROJECT_SOURCE_DIR})
set_target_properties(wrft_python_core PROPERTIES CXX_VISIBILITY_PRESET hidden)
target_link_libraries(wrft_python_core PUBLIC pybind11::headers Python3::Module wrft_harness_eval
                      PRIVATE wrft_scoring)

# NO_EXTRAS: no link-time optimisation (the libraries linked in are built without it, so it would
# only add a serial LTRANS step to every link) and no stripping.
pybind11_add_module(wrft_python_module NO_EXTRAS wrft_module.cc)
set_target_properties(wrft_python_module PROPERTIES OUTPUT_NAME wrft
                      LIBRARY_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR}/python)
target_link_libraries(wrft_python_module PRIVATE wrft_python_core wrft_harness_cli
                      nlohmann_json::nlohmann_json)
target_compile_definitions(wrft_python_module PRIVATE
                           WRFT_EXECUTABLE_PATH="$<TARGET_FILE:wrft>")
add_dependencies(wrft_python_module wrft)

# The executable: `--policy python:...` with an interpreter embedded per process.
target_link_libraries(wrft PRIVATE wrft_python_core pybind11::embed)
target_compile_definitions(wrft PRIVATE WRFT_HAVE_PYTHON)

execute_process(
  COMMAND ${Python3_EXECUTABLE} -c "import sysconfig; print(sysconfig.get_path('platlib', vars={'base': '', 'platbase': ''}).lstrip('/'))"
  OUTPUT_VARIABLE _wrft_python_site OUTPUT_STRIP_TRAILING_WHITESPACE)
install(TARGETS wrft_python_module LIBRARY DESTINATION ${_wrft_python_site})
