# build/python/jodtune: the compiled _jodtune extension next to the package's Python files, so
# PYTHONPATH=build/python is all an interpreter needs.
set(package_dir ${PROJECT_BINARY_DIR}/python/jodtune)

# NO_EXTRAS: no LTO (linking the whole project with LTO is slow and gains nothing measurable here).
pybind11_add_module(_jodtune NO_EXTRAS jodtune_module.cpp)
target_link_libraries(_jodtune PRIVATE jodtune_cli_commands)
set_target_properties(_jodtune PROPERTIES LIBRARY_OUTPUT_DIRECTORY ${package_dir})

# Copied at build time (not configure time) so editing a .py file and rebuilding is enough.
foreach(file __init__.py fleet.py __init__.pyi fleet.pyi)
  add_custom_command(OUTPUT ${package_dir}/${file}
    COMMAND ${CMAKE_COMMAND} -E copy_if_different ${CMAKE_CURRENT_SOURCE_DIR}/jodtune/${file}
            ${package_dir}/${file}
    DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/jodtune/${file})
  list(APPEND package_files ${package_dir}/${file})
endforeach()
add_custom_target(jodtune_python_files ALL DEPENDS ${package_files})
add_dependencies(_jodtune jodtune_python_files)
