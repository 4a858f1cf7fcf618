ka_module(sim_io DEPS geometry)
