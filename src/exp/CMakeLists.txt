ka_module(exp DEPS sim agent track keepaway rl simspark live motion core nlohmann_json::nlohmann_json Threads::Threads)
