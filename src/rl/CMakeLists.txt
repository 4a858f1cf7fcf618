ka_module(rl DEPS core)
