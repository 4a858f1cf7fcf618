ka_module(env DEPS sim agent track keepaway core)
