skyleaf_layer(scene PUBLIC skyleaf_mesh PRIVATE nlohmann_json::nlohmann_json)
