skyleaf_layer(study PUBLIC skyleaf_score PRIVATE nlohmann_json::nlohmann_json)
