ka_module(agent DEPS sim_io track)
