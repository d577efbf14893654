skyleaf_layer(score PUBLIC skyleaf_trace PRIVATE nlohmann_json::nlohmann_json)
