ka_module(core DEPS nlohmann_json::nlohmann_json)
