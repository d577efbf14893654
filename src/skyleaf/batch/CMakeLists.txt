skyleaf_layer(batch PUBLIC skyleaf_score PRIVATE nlohmann_json::nlohmann_json)
