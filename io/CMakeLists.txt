# io/: .kinema documents and glTF import/export.
find_package(TinyGLTF CONFIG REQUIRED)
add_library(kinema_io STATIC
  atomic_file.cpp kinema_file.cpp gltf_import.cpp
  detail/glb.cpp detail/gltf_accessor.cpp detail/gltf_uri.cpp)
target_include_directories(kinema_io PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(kinema_io PUBLIC kinema_graph kinema_model
  PRIVATE TinyGLTF::TinyGLTF nlohmann_json::nlohmann_json kinema_warnings)
