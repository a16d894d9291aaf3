# The Python package docksim: the pybind11 extension docksim._docksim and the pure-Python
# package around it, laid out in build/python/docksim/ so that
#   PYTHONPATH=build/python /usr/bin/python3 -c "import docksim"
# works after the normal build. `pip install .` (setup.py at the top) packages the same files.

# The extension is a shared object: the static libraries it links are compiled as
# position-independent code. -fno-semantic-interposition keeps the optimiser's view of those
# libraries the same as in the default PIE executables (no interposable functions), so the CLI's
# results stay bit-identical (tests/test_determinism.cpp's golden hashes check it).
set(docksim_pic_libraries docksim docksim_render docksim_scene docksim_sensing docksim_nn docksim_control docksim_rl)
set_target_properties(${docksim_pic_libraries} PROPERTIES POSITION_INDEPENDENT_CODE ON)
foreach(lib IN LISTS docksim_pic_libraries)
  target_compile_options(${lib} PRIVATE -fno-semantic-interposition)
endforeach()

set(DOCKSIM_PYTHON_DIR ${CMAKE_BINARY_DIR}/python/docksim)

pybind11_add_module(_docksim
  src/module.cpp
  src/convert.cpp
  src/env_binding.cpp
  src/vec_binding.cpp
  src/render_frame.cpp
  src/agents_binding.cpp
)
target_link_libraries(_docksim PRIVATE docksim docksim_scene docksim_control docksim_rl fmt::fmt)
target_compile_options(_docksim PRIVATE -fno-semantic-interposition)
target_compile_definitions(_docksim PRIVATE
  DOCKSIM_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
  DOCKSIM_CLI_PATH="$<TARGET_FILE:docksim_cli>"
  DOCKSIM_VERSION="${PROJECT_VERSION}")
set_target_properties(_docksim PROPERTIES LIBRARY_OUTPUT_DIRECTORY ${DOCKSIM_PYTHON_DIR})
# train() and evaluate() run the docksim CLI: build it with the extension.
add_dependencies(_docksim docksim_cli)

# The pure-Python files next to the extension (copied again whenever one changes).
set(docksim_python_files
  __init__.py
  _paths.py
  spaces.py
  env.py
  vector.py
  registration.py
  agents.py
  overrides.py
)
foreach(f IN LISTS docksim_python_files)
  configure_file(docksim/${f} ${DOCKSIM_PYTHON_DIR}/${f} COPYONLY)
endforeach()
