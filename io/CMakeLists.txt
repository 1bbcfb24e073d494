# io/: .kinema documents (and, with the glTF issue, glTF import/export).
add_library(kinema_io STATIC atomic_file.cpp kinema_file.cpp)
target_include_directories(kinema_io PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(kinema_io PUBLIC kinema_graph kinema_model PRIVATE nlohmann_json::nlohmann_json kinema_warnings)
