ka_module(exp DEPS sim agent track keepaway rl simspark motion core nlohmann_json::nlohmann_json Threads::Threads)
