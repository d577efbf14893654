skyleaf_layer(score PUBLIC skyleaf_trace skyleaf_weather PRIVATE nlohmann_json::nlohmann_json)
