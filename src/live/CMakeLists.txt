ka_module(live DEPS simspark motion agent keepaway track sim_io core)
