# c30lab._emu: the emulator, the mailbox host API and the experiment runner for
# Python (nanobind). Configured only with C30_PYTHON=ON, which pyproject.toml
# sets for `pip install .` (scikit-build-core); docs/python.md.
find_package(Python 3.11 COMPONENTS Interpreter Development.Module REQUIRED)
execute_process(COMMAND "${Python_EXECUTABLE}" -m nanobind --cmake_dir
                OUTPUT_STRIP_TRAILING_WHITESPACE OUTPUT_VARIABLE nanobind_ROOT COMMAND_ERROR_IS_FATAL ANY)
find_package(nanobind CONFIG REQUIRED)

nanobind_add_module(_emu NB_STATIC ext/emu_module.cpp)
target_link_libraries(_emu PRIVATE c30_lab c30_trace)
target_compile_definitions(_emu PRIVATE C30LAB_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
                                        C30LAB_VERSION="${PROJECT_VERSION}")
install(TARGETS _emu LIBRARY DESTINATION c30lab COMPONENT python)
