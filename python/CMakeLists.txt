# The Python package docksim: the pybind11 extension docksim._docksim and the pure-Python
# package around it, laid out in build/python/docksim/ so that
#   PYTHONPATH=build/python /usr/bin/python3 -c "import docksim"
# works after the normal build. `pip install .` (setup.py at the top) packages the same files.

# The libraries it links are position-independent code (top-level CMakeLists.txt, DOCKSIM_PYTHON).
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

# cmake --install: the package in <prefix>/lib/python3/dist-packages/docksim (Debian's layout;
# PYTHONPATH=<prefix>/lib/python3/dist-packages), finding the data in <prefix>/share/docksim and
# the CLI in <prefix>/bin (_paths.py).
set(DOCKSIM_INSTALL_PYTHONDIR ${CMAKE_INSTALL_LIBDIR}/python3/dist-packages/docksim)
install(TARGETS _docksim LIBRARY DESTINATION ${DOCKSIM_INSTALL_PYTHONDIR})
list(TRANSFORM docksim_python_files PREPEND docksim/ OUTPUT_VARIABLE docksim_python_sources)
install(FILES ${docksim_python_sources} DESTINATION ${DOCKSIM_INSTALL_PYTHONDIR})
