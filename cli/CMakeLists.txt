add_executable(kinema-cli main.cpp args.cpp progress.cpp convert.cpp graph.cpp import.cpp info.cpp load.cpp sample.cpp
  diagnose.cpp fix.cpp reduce.cpp)
target_sources(kinema-cli PRIVATE preview.cpp)
target_link_libraries(kinema-cli PRIVATE kinema_io nlohmann_json::nlohmann_json kinema_warnings)
