ka_module(keepaway DEPS agent rl)
