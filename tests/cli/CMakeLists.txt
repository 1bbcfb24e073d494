kinema_test(cli_test SOURCES cli_test.cpp LIBS kinema_io nlohmann_json::nlohmann_json)
add_dependencies(cli_test kinema-cli)
