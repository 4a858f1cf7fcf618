ka_module(live DEPS simspark motion core)
