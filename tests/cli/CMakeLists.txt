kinema_test(cli_test SOURCES cli_test.cpp LIBS kinema_io nlohmann_json::nlohmann_json)
add_dependencies(cli_test kinema-cli)
kinema_test(three_json_cli_test SOURCES three_json_cli_test.cpp LIBS nlohmann_json::nlohmann_json)
add_dependencies(three_json_cli_test kinema-cli)
kinema_test(repair_cli_test SOURCES repair_cli_test.cpp LIBS kinema_io nlohmann_json::nlohmann_json)
add_dependencies(repair_cli_test kinema-cli)
kinema_test(graph_cli_test SOURCES graph_cli_test.cpp LIBS nlohmann_json::nlohmann_json)
add_dependencies(graph_cli_test kinema-cli)
kinema_test(import_cli_test SOURCES import_cli_test.cpp LIBS nlohmann_json::nlohmann_json)
add_dependencies(import_cli_test kinema-cli)
# kinema-cli on inputs made to be bad (docs/IMPORT.md, "Limits").
kinema_test(bad_input_cli_test SOURCES bad_input_cli_test.cpp LIBS kinema_io)
add_dependencies(bad_input_cli_test kinema-cli)
# The three.js preview's server and site over real sockets (docs/PREVIEW.md).
kinema_test(preview_server_test SOURCES preview_server_test.cpp LIBS kinema_io)
add_dependencies(preview_server_test kinema-cli)
# The progress bar in a pseudo-terminal and in a pipe (cli/progress.h).
kinema_test(progress_cli_test SOURCES progress_cli_test.cpp LIBS kinema_io)
add_dependencies(progress_cli_test kinema-cli)
# ProgressBar drawing into a file, its redraw thread started at once (cli/progress.h).
kinema_test(progress_test SOURCES progress_test.cpp ${PROJECT_SOURCE_DIR}/cli/progress.cpp)
