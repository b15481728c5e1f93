# The frame: FrameLoop (the ECS schedule, the frame graph, the frame's
# output) and the Render-phase systems that add every GPU feature's passes.
penumbra_module(frame
  SOURCES frame_capture.cpp frame_loop.cpp render_systems.cpp
  DEPS penumbra::render penumbra::shadows penumbra::scene penumbra::anim penumbra::ecs)
