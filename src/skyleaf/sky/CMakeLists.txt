skyleaf_layer(sky PUBLIC skyleaf_report PRIVATE nlohmann_json::nlohmann_json)
