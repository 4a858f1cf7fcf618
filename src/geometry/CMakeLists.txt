ka_module(geometry DEPS core)
