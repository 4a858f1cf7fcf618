ka_module(simspark DEPS sim_io geometry core)
