# The Python face: `import stratagem` (pybind11 over stratagem::api; no logic of its own).
# The package is assembled in BUILD/python/stratagem (the compiled _stratagem module beside the
# package's Python files), so that the tests import it from the build tree.
find_package(Python3 3.9 REQUIRED COMPONENTS Interpreter Development.Module)
find_package(pybind11 2.6 REQUIRED CONFIG)

pybind11_add_module(_stratagem MODULE bindings.cpp)
target_link_libraries(_stratagem PRIVATE stratagem::api nlohmann_json::nlohmann_json)
stratagem_warnings(_stratagem)
set(package_dir ${PROJECT_BINARY_DIR}/python/stratagem)
set_target_properties(_stratagem PROPERTIES LIBRARY_OUTPUT_DIRECTORY ${package_dir})
set(package_files __init__.py __init__.pyi py.typed)
foreach(file ${package_files})
  configure_file(stratagem/${file} ${package_dir}/${file} COPYONLY)
endforeach()

# Where Debian's python3 finds packages of the prefix (PREFIX/lib/python3.X/dist-packages).
set(STRATAGEM_PYTHON_INSTALL_DIR
    lib/python${Python3_VERSION_MAJOR}.${Python3_VERSION_MINOR}/dist-packages/stratagem
    CACHE PATH "Where the Python package is installed, relative to the prefix")
install(TARGETS _stratagem LIBRARY DESTINATION ${STRATAGEM_PYTHON_INSTALL_DIR})
list(TRANSFORM package_files PREPEND stratagem/)
install(FILES ${package_files} DESTINATION ${STRATAGEM_PYTHON_INSTALL_DIR})

if(STRATAGEM_BUILD_TESTS)
  add_test(NAME python_tests
           COMMAND ${Python3_EXECUTABLE} -m pytest -q -p no:cacheprovider ${CMAKE_CURRENT_SOURCE_DIR}/tests
           WORKING_DIRECTORY ${PROJECT_SOURCE_DIR})
  set_tests_properties(python_tests PROPERTIES
    ENVIRONMENT "PYTHONPATH=${PROJECT_BINARY_DIR}/python;STRATAGEM_CLI=$<TARGET_FILE:stratagem>;STRATAGEM_BUILD=${PROJECT_BINARY_DIR}")
endif()

if(STRATAGEM_BUILD_TESTS)
  add_test(NAME install_test
           COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/tests/install_test.sh ${PROJECT_BINARY_DIR}
                   ${Python3_EXECUTABLE})
endif()

if(STRATAGEM_BUILD_TESTS)
  add_test(NAME python_example
           COMMAND ${Python3_EXECUTABLE} ${PROJECT_SOURCE_DIR}/examples/python/plan_pour_in.py
                   -o ${PROJECT_BINARY_DIR}/pour_in_example.png)
  set_tests_properties(python_example PROPERTIES ENVIRONMENT "PYTHONPATH=${PROJECT_BINARY_DIR}/python")
endif()
