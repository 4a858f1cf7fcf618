ka_module(live DEPS simspark motion agent track sim_io core)
