add_subdirectory(io)
ka_module(sim DEPS sim_io geometry core)
