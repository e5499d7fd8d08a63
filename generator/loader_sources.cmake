# The loader and its expression parser: the sources the generator's library and the fuzzers'
# instrumented copy (fuzz/CMakeLists.txt) both build, listed once so that the two cannot drift
# (a file added to one list only linked in one build).
set(MECHGEN_LOADER_SOURCES
    load_description.cpp
    description_text.cpp
    yaml_document.cpp
    description_values.cpp
    reader_messages.cpp
    description_reader.cpp
    read_subsystem.cpp
    read_parts.cpp
    read_joining.cpp
    read_balance.cpp
    read_forces.cpp
    read_elements.cpp
    expression_parser.cpp
    expansion_bound.cpp)
