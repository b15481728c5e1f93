# Frame graph core: no Vulkan here, so it builds and is tested against the
# null backend. The Vulkan backend lives in engine/gpu.
penumbra_module(fg
  SOURCES
    resources.cpp
    frame_graph.cpp
    pass_builder.cpp
    compiler.cpp
    transient_assignment.cpp
    barriers.cpp
    executor.cpp
    transient_pool.cpp
    null_backend.cpp
    plan_dump.cpp
    plan_dot.cpp
    trace.cpp
  DEPS penumbra::core)
