skyleaf_layer(weather PUBLIC skyleaf_sky nlohmann_json::nlohmann_json)
