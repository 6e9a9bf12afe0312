kw_add_library(kw_input DEPS kw_bvh nlohmann_json::nlohmann_json)
