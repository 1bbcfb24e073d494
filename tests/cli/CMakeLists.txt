kinema_test(cli_test SOURCES cli_test.cpp LIBS kinema_io nlohmann_json::nlohmann_json)
add_dependencies(cli_test kinema-cli)
kinema_test(three_json_cli_test SOURCES three_json_cli_test.cpp LIBS nlohmann_json::nlohmann_json)
add_dependencies(three_json_cli_test kinema-cli)
