penumbra_module(core SOURCES assert.cpp log.cpp)
